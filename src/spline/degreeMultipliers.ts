import { assertDegree, type Degree, type Seam } from './degree.ts';
import { SplineError, showValue } from './errors.ts';
import { cardinalMultiplier } from './eulerFrobenius.ts';
import { type Curve, type End, nFromKnotCount } from './indexing.ts';
import { type DegreeSpline, dataRow, interpolate, systemSolver } from './interpolate.ts';
import { shiftMultipliers } from './multipliers.ts';

/** The paper's index range of a curve's knots: open P_1 … P_count, closed P_0 … P_{count−1}. */
export function knotLabels(spline: DegreeSpline): [number, number] {
  return spline.curve === 'open' ? [1, spline.count] : [0, spline.count - 1];
}

/** Throws unless k is one of the curve's knots (paper indexing). */
export function assertKnot(spline: DegreeSpline, k: unknown): asserts k is number {
  const [lo, hi] = knotLabels(spline);
  if (typeof k !== 'number' || !Number.isInteger(k) || k < lo || k > hi)
    throw new SplineError(
      'k',
      `an integer from ${lo} to ${hi} for this ${spline.curve} curve of ${spline.count} knots`,
      showValue(k),
    );
}

/**
 * The linear response of the coefficients to a move of knot k (paper indexing), `ΔQ = m ΔP_k`,
 * at the curve's own parameters: array index j is control point j (the paper's Q_{j+firstLabel}).
 * The paper's path (degree 3, uniform) is shiftMultipliers itself; a uniform closed curve of
 * another degree (mid-point knots) has the circulant's closed form, O(1) a value
 * (cardinalMultiplier); every other curve solves its own system for the column, O(count).
 */
export function splineMultipliers(
  spline: DegreeSpline,
  k: number,
  out?: Float64Array,
): Float64Array {
  assertKnot(spline, k);
  const size = spline.control.length / 2;
  const m = out ?? new Float64Array(size);
  if (m.length !== size) throw new RangeError(`out must hold ${size} multipliers, not ${m.length}`);
  if (spline.paper)
    return shiftMultipliers(
      nFromKnotCount(spline.count, spline.curve),
      k,
      spline.curve,
      m,
      spline.end,
    );
  if (circulant(spline)) {
    for (let i = 0; i < size; i++)
      m[i] = cardinalMultiplier(spline.degree, size, (i - k + size) % size);
    return m;
  }
  const solve = systemSolver(spline)!;
  const e = new Float64Array(size);
  e[spline.curve === 'open' ? dataRow(spline, k - 1) : k] = 1;
  m.set(solve(e, 1));
  return m;
}

/** True for a closed curve whose matrix is a circulant: uniform, and mid-point knots if even. */
export function circulant(spline: DegreeSpline): boolean {
  return (
    spline.curve === 'closed' &&
    spline.spacing === 'uniform' &&
    (spline.degree % 2 === 1 || spline.seam === 'mid')
  );
}

/**
 * The multipliers of a uniform curve of `count` knots (no knots needed: the matrix depends on
 * the parameters alone), as splineMultipliers gives them; with the spline whose control points
 * they index.
 */
export function uniformMultipliers(
  degree: Degree,
  curve: Curve,
  count: number,
  k: number,
  end?: End,
  seam?: Seam,
): { spline: DegreeSpline; m: Float64Array } {
  assertDegree(degree);
  const spline = interpolate({
    degree,
    curve,
    knots: new Float64Array(2 * count),
    ...(end === undefined ? {} : { end }),
    ...(seam === undefined ? {} : { seam }),
  });
  return { spline, m: splineMultipliers(spline, k) };
}
