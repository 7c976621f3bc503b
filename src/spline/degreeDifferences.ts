import type { DegreeSpline } from './interpolate.ts';
import { splinePoint } from './sampleSpline.ts';

/** Samples per segment before the golden-section refinement of the best one. */
const SAMPLES = 24;
const GOLDEN = (Math.sqrt(5) - 1) / 2;

/**
 * `max_{0≤s≤1} f(s)` of a continuous function with a few local maxima: the best of SAMPLES + 1
 * equally spaced values, then golden-section search in the two steps around it (to ~1e-12 in
 * s, so the maximum is exact to rounding where it is smooth). The cubic path's maxAbsCubic is
 * exact; this serves the other degrees, and the non-linear moves.
 */
export function maxOnUnit(f: (s: number) => number): number {
  let best = -1;
  let at = 0;
  for (let j = 0; j <= SAMPLES; j++) {
    const v = f(j / SAMPLES);
    if (v > best) {
      best = v;
      at = j;
    }
  }
  let a = Math.max(0, (at - 1) / SAMPLES);
  let b = Math.min(1, (at + 1) / SAMPLES);
  let c = b - GOLDEN * (b - a);
  let d = a + GOLDEN * (b - a);
  let fc = f(c);
  let fd = f(d);
  for (let i = 0; i < 60 && b - a > 1e-13; i++) {
    if (fc > fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - GOLDEN * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + GOLDEN * (b - a);
      fd = f(d);
    }
  }
  return Math.max(best, fc, fd);
}

/** How many segments a curve has: count − 1 open (P_j to P_{j+1}), count closed (the last closes it). */
export function segmentTotal(spline: DegreeSpline): number {
  return spline.curve === 'open' ? spline.count - 1 : spline.count;
}

/**
 * `D_i = max_s |Σ_j m_j B_j(x)| ` on each segment i (x from x_i to x_{i+1} as s goes from 0 to 1):
 * the segment differences of a linear move with multipliers m (as from splineMultipliers).
 * Array index i is the segment from knot i to i + 1 (array indices of the knots).
 */
export function multiplierDifferences(spline: DegreeSpline, m: ArrayLike<number>): Float64Array {
  const x = spline.params;
  const out = new Float64Array(segmentTotal(spline));
  const v = new Float64Array(1);
  for (let i = 0; i < out.length; i++) {
    const a = x[i]!;
    const h = x[i + 1]! - a;
    out[i] = maxOnUnit((s) => Math.abs(splinePoint(spline, a + s * h, v, m, 1)[0]!));
  }
  return out;
}

/**
 * One segment's difference of a move that re-solves the curve: `max_s |after(s) − before(s)| /
 * scale` on segment i (array index: from knot i to i + 1), at the same fraction s of each one's
 * own parameter interval (before's and after's parameters differ when the spacing is not
 * uniform). O(degree²) per evaluation: what a sentence about one segment needs.
 */
export function curveDifference(
  before: DegreeSpline,
  after: DegreeSpline,
  scale: number,
  i: number,
  p: Float64Array = new Float64Array(2),
  q: Float64Array = new Float64Array(2),
): number {
  const a = before.params[i]!;
  const h = before.params[i + 1]! - a;
  const a2 = after.params[i]!;
  const h2 = after.params[i + 1]! - a2;
  return maxOnUnit((s) => {
    splinePoint(before, a + s * h, p);
    splinePoint(after, a2 + s * h2, q);
    return Math.hypot(q[0]! - p[0]!, q[1]! - p[1]!) / scale;
  });
}

/** Every segment's curveDifference, array index i the segment from knot i to i + 1. */
export function curveDifferences(
  before: DegreeSpline,
  after: DegreeSpline,
  scale: number,
): Float64Array {
  const out = new Float64Array(segmentTotal(before));
  const p = new Float64Array(2);
  const q = new Float64Array(2);
  for (let i = 0; i < out.length; i++) out[i] = curveDifference(before, after, scale, i, p, q);
  return out;
}
