import { curveDifferences, multiplierDifferences } from './degreeDifferences.ts';
import { assertKnot, circulant, splineMultipliers } from './degreeMultipliers.ts';
import { SplineError, showValue } from './errors.ts';
import { cardinalMultiplier, degreeWindow } from './eulerFrobenius.ts';
import { type DegreeSpline, interpolate, type SplineSpec } from './interpolate.ts';
import { indexRun, type MoveResult, moveKnot } from './moveKnot.ts';
import { splinePoint } from './sampleSpline.ts';

function assertDelta(name: string, v: unknown): asserts v is number {
  if (typeof v !== 'number' || !Number.isFinite(v))
    throw new SplineError(name, 'a finite number', showValue(v));
}

/**
 * The incremental update of a uniform curve when knot k (paper indexing) moves by (dx, dy): adds
 * `m_i (dx, dy)` to the control points within `degreeWindow(degree)` of k, **in place** in
 * `spline.control`, and returns which (array indices `(from + j) mod size`, j < count). O(1)
 * whatever the count: the paper's path is moveKnot itself (WINDOW = 32); a circulant closed
 * curve takes the closed form, and so does an open one 2W or more from both ends (the bi-infinite
 * row; an end's reflection changes the window by under λ^{3W}); nearer an end it solves a stretch
 * of up to 4W + 1 knots round k with the curve's own ends (a cut end 2W away changes the window
 * by under λ^{3W} too), and a window that comes within 2·degree of an end reaches it. Even-degree closed curves with scipy's
 * seam have no circulant: their column is a full solve, O(count). The caller moves its own knot.
 * A non-uniform curve's move is not linear: use respline.
 */
export function moveKnotDegree(
  spline: DegreeSpline,
  k: number,
  dx: number,
  dy: number,
): MoveResult {
  assertKnot(spline, k);
  assertDelta('dx', dx);
  assertDelta('dy', dy);
  if (spline.spacing !== 'uniform')
    throw new SplineError(
      'spline',
      'a uniform curve (with chord or centripetal spacing a move changes the parameters: use respline)',
      `${spline.spacing} spacing`,
    );
  const c = spline.control;
  const size = c.length / 2;
  if (spline.paper) return moveKnot(c, spline.curve, k, dx, dy, spline.end);
  const W = degreeWindow(spline.degree);
  const add = (i: number, m: number) => {
    c[2 * i] = c[2 * i]! + m * dx;
    c[2 * i + 1] = c[2 * i + 1]! + m * dy;
  };
  if (circulant(spline)) {
    const run = indexRun(0, size - 1, k - W, k + W, 'wrap');
    for (let j = 0; j < run.count; j++) {
      const i = (run.from + j) % size;
      add(i, cardinalMultiplier(spline.degree, size, (i - k + size) % size));
    }
    return run;
  }
  if (spline.curve === 'closed') {
    const m = splineMultipliers(spline, k);
    for (let i = 0; i < size; i++) add(i, m[i]!);
    return { from: 0, count: size };
  }
  // Open: control index of knot j (array index) is j − shift.
  const j = k - 1;
  const shift = spline.firstLabel - 1;
  let from = j - shift - W;
  let to = j - shift + W;
  if (from <= 2 * spline.degree) from = 0;
  if (to >= size - 1 - 2 * spline.degree) to = size - 1;
  if (j >= 2 * W && j <= spline.count - 1 - 2 * W) {
    // 2W or more from both ends: the bi-infinite inverse row, whose difference from the curve's
    // own column is an end's reflection, under λ^{3W} in the window. No solve.
    for (let i = from; i <= to; i++)
      add(i, cardinalMultiplier(spline.degree, Number.POSITIVE_INFINITY, Math.abs(i + shift - j)));
    return { from, count: to - from + 1 };
  }
  // Near an end: the stretch of knots a … b round k, with the curve's own ends where near.
  const a = Math.max(0, j - 2 * W);
  const b = Math.min(spline.count - 1, j + 2 * W);
  const part = a === 0 && b === spline.count - 1 ? spline : stretch(spline, b - a + 1);
  const m = splineMultipliers(part, j - a + 1);
  for (let i = from; i <= to; i++) add(i, m[i - a]!);
  return { from, count: to - from + 1 };
}

/** A uniform open curve like `spline` with `count` knots (the matrix alone matters). */
function stretch(spline: DegreeSpline, count: number): DegreeSpline {
  return interpolate({
    degree: spline.degree,
    curve: spline.curve,
    knots: new Float64Array(2 * count),
    end: spline.end,
    seam: spline.seam,
  });
}

/** What a move does to a curve whose parameters follow its knots (respline). */
export interface Respline {
  before: DegreeSpline;
  /** The curve re-solved through the moved knots, its parameters recomputed from them. */
  after: DegreeSpline;
  /** The linear response at the before-parameters, ΔQ ≈ m ΔP_k (exact when uniform). */
  multipliers: Float64Array;
  /** D_i of the re-solved curve (curveDifferences), segment i at array index i. */
  differences: Float64Array;
  /** D_i of the linear response (multiplierDifferences). */
  linearDifferences: Float64Array;
  /**
   * How far the true move departs from the linear one: `max |after(s) − linear(s)| / |ΔP|` over
   * every segment, at the same fraction s of each segment's own parameters; 0 to rounding when
   * uniform.
   */
  departure: number;
}

/**
 * Moves knot k (paper indexing) by (dx, dy) as a CAD tool does: recomputes the parameters from
 * the moved knots and re-solves, O(count); gives the after-curve, its D_i, the linear response
 * at the before-parameters and how far the two differ.
 */
export function respline(spec: SplineSpec, k: number, dx: number, dy: number): Respline {
  const before = interpolate(spec);
  assertKnot(before, k);
  assertDelta('dx', dx);
  assertDelta('dy', dy);
  const scale = Math.hypot(dx, dy);
  if (!(scale > 0)) throw new SplineError('dx, dy', 'a move of nonzero length', '(0, 0)');
  const moved = Float64Array.from(spec.knots);
  const j = before.curve === 'open' ? k - 1 : k;
  moved[2 * j]! += dx;
  moved[2 * j + 1]! += dy;
  const after = interpolate({ ...spec, knots: moved });
  const multipliers = splineMultipliers(before, k);
  const linear = Float64Array.from(before.control);
  for (let i = 0; i < multipliers.length; i++) {
    linear[2 * i]! += multipliers[i]! * dx;
    linear[2 * i + 1]! += multipliers[i]! * dy;
  }
  const p = new Float64Array(2);
  const q = new Float64Array(2);
  let departure = 0;
  for (let i = 0; i < before.params.length - 1; i++) {
    for (let s = 0; s <= 16; s++) {
      const f = s / 16;
      const x = before.params[i]! + f * (before.params[i + 1]! - before.params[i]!);
      const y = after.params[i]! + f * (after.params[i + 1]! - after.params[i]!);
      splinePoint(after, y, p);
      splinePoint(before, x, q, linear);
      departure = Math.max(departure, Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!) / scale);
    }
  }
  return {
    before,
    after,
    multipliers,
    differences: curveDifferences(before, after, scale),
    linearDifferences: multiplierDifferences(before, multipliers),
    departure,
  };
}
