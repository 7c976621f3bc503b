import { band, factorBand, setEntry, solveBand } from './bandSolve.ts';
import { basisDerivatives, basisValues, findSpan } from './bsplineBasis.ts';
import { cyclicSolver } from './cyclicSolve.ts';
import { assertDegree, type Degree, SEAMS, type Seam } from './degree.ts';
import { SplineError, showValue } from './errors.ts';
import {
  assertCurve,
  assertEnd,
  assertPoints,
  type Curve,
  type End,
  minKnots,
} from './indexing.ts';
import { centreOffset, cyclicKnotVector, cyclicMargin, openKnotVector } from './knotVectors.ts';
import { controlFromKnots } from './solve.ts';
import { assertSpacing, knotParameters, type Spacing } from './spacing.ts';

/** What interpolate() builds a curve from (the page's model needs no more). */
export interface SplineSpec {
  degree: Degree;
  curve: Curve;
  /** Interleaved knots: open P_1 … P_count, closed P_0 … P_{count−1}. */
  knots: ArrayLike<number>;
  /** Default `uniform`. */
  spacing?: Spacing;
  /**
   * An open curve's end condition: `paper` (degree 3, uniform only; its default), `not-a-knot`
   * (every other curve's default), `natural` (odd degree). A closed curve has none.
   */
  end?: End;
  /** A closed curve of even degree: where its knots go (degree.ts). Default `mid`. */
  seam?: Seam;
}

/**
 * A B-spline through the knots, of any degree and spacing: coefficients `control` (interleaved)
 * over the knot vector `t`. Open: B-spline j has knots `t[j … j+degree+1]`, the curve runs over
 * `t[degree] … t[control count]`, and control point j is the paper's Q_{j+firstLabel} (centred on
 * knot P_{j+firstLabel} when uniform). Closed: `t` is cyclicKnotVector's extended vector, control
 * point ℓ (the paper's Q_ℓ, centred on P_ℓ) has knots `t[ℓ+tOffset … ℓ+tOffset+degree+1]` taken
 * round the loop.
 */
export interface DegreeSpline {
  readonly degree: Degree;
  readonly curve: Curve;
  readonly spacing: Spacing;
  readonly end: End;
  readonly seam: Seam;
  /** How many knots. */
  readonly count: number;
  /** The knots' parameters x_0 … x_{count−1}, and x_count (back at P_0) when closed. */
  readonly params: Float64Array;
  readonly t: Float64Array;
  readonly control: Float64Array;
  /** The paper's index of control[0]: 0 for the paper's and natural cubic ends, 1 for not-a-knot. */
  readonly firstLabel: number;
  /** Closed: where control point ℓ's knots start in t, less ℓ. Open: 0. */
  readonly tOffset: number;
  /** True when this is the paper's own code path (degree 3, uniform): controlFromKnots. */
  readonly paper: boolean;
}

/** The derivative orders a natural end of odd degree d sets to zero: (d+1)/2 … d−1. */
export function naturalOrders(degree: number): number[] {
  return Array.from({ length: (degree - 1) / 2 }, (_, j) => (degree + 1) / 2 + j);
}

/** The solver of each curve's own system (open: collocation rows with end rows), for its multipliers. */
const SOLVERS = new WeakMap<DegreeSpline, (rhs: Float64Array, cols: number) => Float64Array>();

/** The end a spec resolves to, checked against its degree and spacing. */
export function resolveEnd(degree: Degree, curve: Curve, spacing: Spacing, end?: End): End {
  if (curve === 'closed') {
    if (end !== undefined && end !== 'paper')
      throw new SplineError('end', 'none for a closed curve (its ends meet)', showValue(end));
    return 'paper';
  }
  const paperPath = degree === 3 && spacing === 'uniform';
  const e = end ?? (paperPath ? 'paper' : 'not-a-knot');
  assertEnd(e);
  if (e === 'paper' && !paperPath)
    throw new SplineError(
      'end',
      `"not-a-knot"${degree % 2 === 1 ? ' or "natural"' : ''} for degree ${degree} with ${spacing} spacing (the paper's end is for the uniform cubic)`,
      showValue(e),
    );
  if (e === 'natural' && degree % 2 === 0)
    throw new SplineError(
      'end',
      `"not-a-knot" for degree ${degree} (natural ends need an odd degree)`,
      showValue(e),
    );
  return e;
}

/** The fewest knots for a curve of this degree and end. */
export function minKnotsDegree(degree: Degree, curve: Curve, end: End): number {
  if (degree === 3 && end === 'paper') return minKnots(curve, 'paper');
  if (curve === 'closed') return 3;
  return end === 'natural' ? 2 : degree + 1;
}

/**
 * The B-spline of the given degree and spacing through the knots (see SplineSpec), O(count).
 * Degree 3 with uniform spacing is the paper's curve, computed by controlFromKnots bit for bit
 * (any of its ends); every other curve solves its collocation system as scipy's
 * `make_interp_spline` does, banded (open) or cyclic banded (closed).
 */
export function interpolate(spec: SplineSpec): DegreeSpline {
  const { degree, curve, knots } = spec;
  assertDegree(degree);
  assertCurve(curve);
  const spacing = spec.spacing ?? 'uniform';
  assertSpacing(spacing);
  const seam = spec.seam ?? 'mid';
  if (!SEAMS.includes(seam)) throw new SplineError('seam', '"mid" or "scipy"', showValue(seam));
  const end = resolveEnd(degree, curve, spacing, spec.end);
  const min = minKnotsDegree(degree, curve, end);
  assertPoints(
    knots,
    'knots',
    min,
    `the fewest for ${curve === 'open' ? `an open curve of degree ${degree} with ${end} ends` : `a closed curve of degree ${degree}`}`,
  );
  const count = knots.length / 2;
  const params = knotParameters(knots, curve, spacing);
  if (degree === 3 && spacing === 'uniform') {
    const control = controlFromKnots(knots, curve, undefined, end);
    if (curve === 'open') {
      const t = Float64Array.from({ length: count + 6 }, (_, j) => j - 3);
      return {
        degree,
        curve,
        spacing,
        end,
        seam,
        count,
        params,
        t,
        control,
        firstLabel: 0,
        tOffset: 0,
        paper: true,
      };
    }
    const t = cyclicKnotVector(params, 3, 'mid');
    const tOffset = cyclicMargin(3) - centreOffset(3);
    return {
      degree,
      curve,
      spacing,
      end,
      seam,
      count,
      params,
      t,
      control,
      firstLabel: 0,
      tOffset,
      paper: true,
    };
  }
  const built =
    curve === 'open' ? buildOpen(params, degree, end) : buildClosed(params, degree, seam);
  const rhs = curve === 'open' ? new Float64Array(2 * built.size) : Float64Array.from(knots);
  if (curve === 'open') rhs.set(knots, 2 * built.rowOffset);
  const control = built.solve(rhs, 2);
  const spline: DegreeSpline = {
    degree,
    curve,
    spacing,
    end,
    seam,
    count,
    params,
    t: built.t,
    control,
    firstLabel: built.firstLabel,
    tOffset: built.tOffset,
    paper: false,
  };
  SOLVERS.set(spline, built.solve);
  return spline;
}

/** The curve's own system solver (its rows as in interpolate), for multipliers; null on the paper's path. */
export function systemSolver(
  spline: DegreeSpline,
): ((rhs: Float64Array, cols: number) => Float64Array) | null {
  return SOLVERS.get(spline) ?? null;
}

/** The row of knot data index j in the open system: after the left end's derivative rows. */
export function dataRow(spline: DegreeSpline, j: number): number {
  return spline.curve === 'open' && spline.end === 'natural'
    ? j + naturalOrders(spline.degree).length
    : j;
}

interface Built {
  t: Float64Array;
  size: number;
  rowOffset: number;
  firstLabel: number;
  tOffset: number;
  solve: (rhs: Float64Array, cols: number) => Float64Array;
}

function singular(): never {
  throw new SplineError(
    'knots',
    'points whose collocation matrix is not singular',
    'a singular one',
  );
}

function buildOpen(x: Float64Array, degree: Degree, end: End): Built {
  const t = openKnotVector(x, degree, end);
  const size = t.length - degree - 1;
  const orders = end === 'natural' ? naturalOrders(degree) : [];
  const a = band(size, degree, degree);
  const w = new Float64Array(degree + 1);
  const row = (r: number, at: number, nu: number) => {
    const span = findSpan(t, degree, size, at);
    if (nu === 0) basisValues(t, degree, span, at, w);
    else basisDerivatives(t, degree, span, at, nu, w);
    for (let j = 0; j <= degree; j++) if (w[j] !== 0) setEntry(a, r, span - degree + j, w[j]!);
  };
  for (let r = 0; r < orders.length; r++) row(r, x[0]!, orders[r]!);
  for (let i = 0; i < x.length; i++) row(orders.length + i, x[i]!, 0);
  for (let r = 0; r < orders.length; r++)
    row(size - orders.length + r, x[x.length - 1]!, orders[r]!);
  if (!factorBand(a)) singular();
  return {
    t,
    size,
    rowOffset: orders.length,
    firstLabel: 1 - orders.length,
    tOffset: 0,
    solve: (rhs, cols) => solveBand(a, rhs, cols),
  };
}

function buildClosed(x: Float64Array, degree: Degree, seam: Seam): Built {
  const N = x.length - 1;
  const t = cyclicKnotVector(x, degree, seam);
  const E = cyclicMargin(degree);
  const tOffset = E - centreOffset(degree);
  const width = degree + 1;
  const start = new Int32Array(N);
  const values = new Float64Array(N * width);
  const w = new Float64Array(width);
  for (let i = 0; i < N; i++) {
    const span = findSpan(t, E, E + N, x[i]!);
    basisValues(t, degree, span, x[i]!, w);
    start[i] = span - degree - tOffset;
    values.set(w, i * width);
  }
  const solve = cyclicSolver({ size: N, width, start, values });
  if (!solve) singular();
  return { t, size: N, rowOffset: 0, firstLabel: 0, tOffset, solve };
}
