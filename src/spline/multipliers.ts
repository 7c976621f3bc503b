import { R, rpow, SQRT3 } from './constants.ts';
import { endMultiplier } from './ends.ts';
import { assertCurve, assertCurveEnd, assertK, assertN, type Curve, type End } from './indexing.ts';

/**
 * Exact multipliers in closed form: `ΔQ_i = m_i ΔP_k` with `m = 6 A⁻¹ e_k`.
 *
 * Open curve (matrix (1)). With `r = √3 − 2`, the homogeneous solutions of the recurrence that
 * satisfy the end conditions are `u_i = r^i + r^{1−i}` (Q_0 = Q_1) and `v_i = u_{n−i}`
 * (Q_n = Q_{n−1}); their Casoratian is `(1 − r²)(r^{n−1} − r^{1−n})`. Scaled so nothing
 * overflows, this gives
 *   m_k = 6r (1 + r^{2k−1}) (1 + r^{2(n−k)−1}) / ((1 − r²)(r^{2n−2} − 1)),
 *   m_i = m_k r^{k−i} (1 + r^{2i−1}) / (1 + r^{2k−1})              for i ≤ k,
 *   m_i = m_k r^{i−k} (1 + r^{2(n−i)−1}) / (1 + r^{2(n−k)−1})      for i ≥ k.
 * For large n, m_k → √3 (1 + r^{2k−1}) = √3 − (2√3 − 3)(2 − √3)^{2(k−1)} (NOTES.md).
 *
 * Closed curve (matrix (35), N = n + 1 control points): the circulant inverse,
 *   m_i = 6r (r^d + r^{N−d}) / ((r² − 1)(1 − r^N)),  d = (i − k) mod N,
 * symmetric in d ↔ N − d, which is the paper's eq. (41).
 */

/** `1 + r^e` for an integer exponent `e ≥ −1` (e = −1 only at the open curve's doubled end). */
function onePlusPow(e: number): number {
  return e < 0 ? 1 + 1 / R : 1 + rpow(e);
}

/** m_k of the open curve with the paper's n. */
export function openCentre(n: number, k: number): number {
  return (
    (6 * R * onePlusPow(2 * k - 1) * onePlusPow(2 * (n - k) - 1)) /
    ((1 - R * R) * (rpow(2 * n - 2) - 1))
  );
}

/** Ratio m_i / m_k of the open curve (exact closed form). */
export function openRatio(n: number, k: number, i: number): number {
  if (i <= k) return rpow(k - i) * (onePlusPow(2 * i - 1) / onePlusPow(2 * k - 1));
  return rpow(i - k) * (onePlusPow(2 * (n - i) - 1) / onePlusPow(2 * (n - k) - 1));
}

/** m_i of the closed curve at cyclic distance `d` (0 ≤ d < N) from k. */
export function closedAt(count: number, d: number): number {
  return (6 * R * (rpow(d) + rpow(count - d))) / ((R * R - 1) * (1 - rpow(count)));
}

/**
 * Exact multipliers `m_i`, `i = 0 … n`, with `ΔQ_i = m_i ΔP_k` (paper indexing for k; for the open
 * curve `m_0 = m_1` and `m_n = m_{n−1}` by the paper's end conditions; `end` picks another, see
 * ends.ts). O(n), from closed forms.
 */
export function shiftMultipliers(
  n: number,
  k: number,
  curve: Curve,
  out?: Float64Array,
  end: End = 'paper',
): Float64Array {
  assertCurve(curve);
  assertCurveEnd(curve, end);
  assertN(n, curve, undefined, end);
  assertK(k, n, curve);
  const m = out ?? new Float64Array(n + 1);
  if (m.length !== n + 1)
    throw new RangeError(`out must hold ${n + 1} multipliers, not ${m.length}`);
  if (curve === 'open') {
    const mk = openCentre(n, k);
    for (let i = 0; i <= n; i++)
      m[i] = end === 'paper' ? mk * openRatio(n, k, i) : endMultiplier(n, k, i, end);
  } else {
    const count = n + 1;
    for (let i = 0; i <= n; i++) m[i] = closedAt(count, (i - k + count) % count);
  }
  return m;
}

/** The large-n limit of the open curve's m_k: `√3 − (2√3 − 3)(2 − √3)^{2(k−1)}`. */
export function openCentreLimit(k: number): number {
  return SQRT3 - (2 * SQRT3 - 3) * (2 - SQRT3) ** (2 * (k - 1));
}
