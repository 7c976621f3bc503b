import { R, rpow } from './constants.ts';
import { solveEnds } from './ends.ts';
import { SplineError } from './errors.ts';
import {
  assertBuffer,
  assertCurve,
  assertCurveEnd,
  assertPoints,
  type Curve,
  type End,
  fewestWhy,
  minKnots,
} from './indexing.ts';

/**
 * Inverse pivots of the open system (1): `1/a'_jj` after forward elimination, `a'_11 = 5`,
 * `a'_jj = 4 − 1/a'_{j−1,j−1}` (App. 1; the paper's b_i ratios). The recurrence reaches its
 * floating-point fixed point (≈ 1/(2+√3)) long before row PIVOTS, so rows past it share the last
 * entry and the solve is bit-for-bit the plain Thomas algorithm.
 */
const PIVOTS = 48;
const INV_PIVOT: Float64Array = (() => {
  const w = new Float64Array(PIVOTS);
  let d = 5;
  for (let j = 0; j < PIVOTS; j++) {
    w[j] = 1 / d;
    d = 4 - w[j]!;
  }
  return w;
})();
const INV_PIVOT_LIMIT = INV_PIVOT[PIVOTS - 1]!;

/**
 * Terms of the cyclic warm-up sums: `|r|^40 < 1e-22`, far below one ulp of the sum.
 * Shorter loops sum over the whole cycle instead.
 */
const WARMUP = 40;

/**
 * The inverse transform, knots → control points (Sec. 3.1 for open, 3.2 for closed curves).
 * Open: knots `P_1 … P_{n−1}` give `Q_0 … Q_n` with `Q_0 = Q_1`, `Q_n = Q_{n−1}`; closed: knots
 * `P_0 … P_n` give `Q_0 … Q_n` of the cyclic system. An open curve may take another `end`
 * (natural or not-a-knot; their rows are END_ROWS in ends.ts). O(n), no allocation when `out` is given.
 * A NaN or infinite coordinate throws a SplineError naming it; for a Float64Array input that is
 * detected after the sweep (a non-finite value never leaves the recurrences), so `out` may then
 * have been partly written.
 */
export function controlFromKnots(
  knots: ArrayLike<number>,
  curve: Curve,
  out?: Float64Array,
  end: End = 'paper',
): Float64Array {
  assertCurve(curve);
  assertCurveEnd(curve, end);
  const min = minKnots(curve, end);
  const why = fewestWhy(curve, end);
  // A Float64Array holds only numbers: check its shape now and its values by the sweep's result,
  // which saves a whole pass over the input. Other arrays are scanned first.
  // (A short one with another end is scanned, for the message naming the condition.)
  if (knots instanceof Float64Array && (end === 'paper' || knots.length >= 2 * min))
    assertBuffer(knots, 'knots', min);
  else assertPoints(knots, 'knots', min, why);
  const count = knots.length / 2;
  const size = curve === 'open' ? 2 * (count + 2) : 2 * count;
  const q = out ?? new Float64Array(size);
  if (q.length !== size) {
    throw new RangeError(
      `out must hold ${size / 2} control points (${size} numbers), not ${q.length}`,
    );
  }
  const check =
    curve === 'closed'
      ? solveClosed(knots, count, q)
      : end === 'paper'
        ? solveOpen(knots, count, q)
        : solveEnds(knots, count, q, end);
  if (check !== 0) {
    assertPoints(knots, 'knots', min, why); // names the bad coordinate
    throw new SplineError(
      'knots',
      'coordinates small enough to solve without overflow (|x| < 1e300)',
      'an overflow',
    );
  }
  return q;
}

/**
 * Thomas algorithm on the matrix of eq. (1): 4 on the diagonal, 1 off it, 5 in the two corners.
 * Returns 0, or NaN if a non-finite value entered the forward sweep.
 */
function solveOpen(p: ArrayLike<number>, m: number, q: Float64Array): number {
  // Q_j sits at q[2j], j = 1..m (m = n − 1 unknowns); forward sweep writes g_j there.
  let gx = 6 * p[0]!;
  let gy = 6 * p[1]!;
  q[2] = gx;
  q[3] = gy;
  const warm = Math.min(m - 1, PIVOTS);
  const w0 = INV_PIVOT_LIMIT; // a local, so the hot loops need no context-slot load
  let j = 2;
  for (; j <= warm; j++) {
    const w = INV_PIVOT[j - 2]!;
    gx = 6 * p[2 * j - 2]! - w * gx;
    gy = 6 * p[2 * j - 1]! - w * gy;
    q[2 * j] = gx;
    q[2 * j + 1] = gy;
  }
  for (; j < m; j++) {
    gx = 6 * p[2 * j - 2]! - w0 * gx;
    gy = 6 * p[2 * j - 1]! - w0 * gy;
    q[2 * j] = gx;
    q[2 * j + 1] = gy;
  }
  // Last row: 1 · Q_{m−1} + 5 · Q_m.
  const wPrev = invPivot(m - 1);
  const wLast = 1 / (5 - wPrev);
  let qx = (6 * p[2 * m - 2]! - wPrev * gx) * wLast;
  let qy = (6 * p[2 * m - 1]! - wPrev * gy) * wLast;
  q[2 * m] = qx;
  q[2 * m + 1] = qy;
  const check = qx * 0 + qy * 0; // NaN iff the sweep met a NaN or an infinity
  // Back substitution Q_j = (g_j − Q_{j+1}) / a'_jj.
  j = m - 1;
  for (; j > PIVOTS; j--) {
    qx = (q[2 * j]! - qx) * w0;
    qy = (q[2 * j + 1]! - qy) * w0;
    q[2 * j] = qx;
    q[2 * j + 1] = qy;
  }
  for (; j >= 1; j--) {
    const w = INV_PIVOT[j - 1]!;
    qx = (q[2 * j]! - qx) * w;
    qy = (q[2 * j + 1]! - qy) * w;
    q[2 * j] = qx;
    q[2 * j + 1] = qy;
  }
  // The paper's end rows (END_ROWS.paper in ends.ts): Q_0 = Q_1, Q_n = Q_{n−1}.
  q[0] = q[2];
  q[1] = q[3];
  q[2 * m + 2] = q[2 * m];
  q[2 * m + 3] = q[2 * m + 1];
  return check;
}

/** `1/a'_jj` for row `j` (1-based) of the open system, before its last row. */
function invPivot(j: number): number {
  return j <= PIVOTS ? INV_PIVOT[j - 1]! : INV_PIVOT_LIMIT;
}

/**
 * Exact cyclic solve of eq. (35). The matrix factors as `A = −(1/r)(I − rS)(I − rS⁻¹)` with `S`
 * the cyclic shift and `r = √3 − 2` (since `r + 1/r = −4`), so two first-order cyclic recurrences
 * solve it; each needs one starting value, a geometric sum over the cycle that converges in
 * WARMUP terms. No padding at the seam, no pivoting, both sweeps stable since |r| < 1.
 * Returns 0, or NaN if a non-finite value entered the forward sweep.
 */
function solveClosed(p: ArrayLike<number>, count: number, q: Float64Array): number {
  const r = R; // a local, so the hot loops need no module-binding load
  const c = -6 * r; // right-hand side −6r·P
  const scale = 1 / (1 - rpow(count)); // exact 1/(1 − r^N) of the geometric series around the loop
  const terms = Math.min(count, WARMUP);
  // Forward: z_i − r z_{i−1} = c P_i, cyclic. Start z_0 = Σ_j r^j c P_{−j} / (1 − r^N).
  let zx = 0;
  let zy = 0;
  for (let j = terms - 1; j >= 0; j--) {
    const i = j === 0 ? 0 : count - j;
    zx = zx * r + c * p[2 * i]!;
    zy = zy * r + c * p[2 * i + 1]!;
  }
  zx *= scale;
  zy *= scale;
  q[0] = zx;
  q[1] = zy;
  for (let i = 1; i < count; i++) {
    zx = c * p[2 * i]! + r * zx;
    zy = c * p[2 * i + 1]! + r * zy;
    q[2 * i] = zx;
    q[2 * i + 1] = zy;
  }
  const check = zx * 0 + zy * 0; // NaN iff the sweep met a NaN or an infinity
  // Backward: Q_i − r Q_{i+1} = z_i, cyclic. Start Q_{N−1} = Σ_j r^j z_{N−1+j} / (1 − r^N).
  let qx = 0;
  let qy = 0;
  for (let j = terms - 1; j >= 0; j--) {
    const i = (count - 1 + j) % count;
    qx = qx * r + q[2 * i]!;
    qy = qy * r + q[2 * i + 1]!;
  }
  qx *= scale;
  qy *= scale;
  q[2 * count - 2] = qx;
  q[2 * count - 1] = qy;
  for (let i = count - 2; i >= 0; i--) {
    qx = q[2 * i]! + r * qx;
    qy = q[2 * i + 1]! + r * qy;
    q[2 * i] = qx;
    q[2 * i + 1] = qy;
  }
  return check;
}
