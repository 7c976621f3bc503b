import { rpow, SQRT3 } from './constants.ts';
import type { End } from './indexing.ts';

/**
 * The open curve's other end conditions, beside the paper's Q_0 = Q_1: natural, `Q_0 − 2Q_1 + Q_2 = 0` (zero second
 * derivative at P_1; mirrored at P_{n−1}), and not-a-knot, `Q_0 − 4Q_1 + 6Q_2 − 4Q_3 + Q_4 = 0`
 * (third derivative continuous at P_2; mirrored at P_{n−2}). With rows 1…n−1 of
 * `Q_{i−1} + 4Q_i + Q_{i+1} = 6P_i` each pins one control point:
 * - natural: row 1 minus the end row gives `6Q_1 = 6P_1`, so `Q_1 = P_1`, `Q_{n−1} = P_{n−1}`;
 * - not-a-knot: rows 1 and 3 minus the end row, with row 2, give `Q_2 = (8P_2 − P_1 − P_3)/6`
 *   and `Q_{n−2} = (8P_{n−2} − P_{n−1} − P_{n−3})/6`.
 * Between the pinned indices a and b = n − a (a = 1 natural, 2 not-a-knot) is a Dirichlet problem
 * of the 4/1 matrix; the rest follows from the end rows (natural) or rows 2 and 1 (not-a-knot).
 *
 * Its closed forms, with r = √3 − 2 and ℓ_i = 1 − r^{2(i−a)}, u_i = 1 − r^{2(b−i)},
 * W = 1 − r^{2(b−a)} (every exponent ≥ 0, so nothing overflows at any n): the response to a unit
 * value at a is `r^{i−a} u_i / W`, at b `r^{b−i} ℓ_i / W`, and the Green's function of
 * `6 e_k` (a < k < b) is `√3 r^{|i−k|} ℓ_{min(i,k)} u_{max(i,k)} / W` (Casoratian 2√3 = r − 1/r).
 *
 * For k = 1 (the paper's end gives m_1 → 3 − √3 ≈ 1.268):
 * - natural: m_1 = 1 exactly, m_0 = 2 − r (1 − r^{2(n−3)}) / (1 − r^{2(n−2)}) → 4 − √3 ≈ 2.268;
 * - not-a-knot: m_1 = 2/3 + (r/6)(1 − r^{2(n−5)}) / (1 − r^{2(n−4)}), 2/3 at n = 5 and
 *   → (2 + √3)/6 ≈ 0.622008; m_0 = 6 − 4m_1 + 1/6 → (29 − 4√3)/6 ≈ 3.678.
 */

/**
 * Each end condition's row as the outer control point it gives from the ones inside:
 * `Q_0 = Σ_j END_ROWS[end][j] · Q_{1+j}`, mirrored at the far end (Q_n from Q_{n−1}, Q_{n−2}, …).
 * The paper's `Q_0 = Q_1`; natural `Q_0 − 2Q_1 + Q_2 = 0`; not-a-knot
 * `Q_0 − 4Q_1 + 6Q_2 − 4Q_3 + Q_4 = 0`. The one place the rows are written.
 */
export const END_ROWS: Readonly<Record<End, readonly number[]>> = {
  paper: [1],
  natural: [2, -1],
  'not-a-knot': [4, -6, 4, -1],
};

/** The outer value an end row gives from the inner ones, `inner(1)`, `inner(2)`, …. */
function endRow(end: End, inner: (i: number) => number): number {
  const w = END_ROWS[end];
  let v = 0;
  for (let j = 0; j < w.length; j++) v += w[j]! * inner(1 + j);
  return v;
}

/**
 * Sets Q_0 and Q_n of an open curve from its other control points by the end rows, in place:
 * `q` holds one number per control point (0…n), e.g. a move ΔQ_i. Returns `q`.
 */
export function applyEndRows(q: Float64Array, end: End): Float64Array {
  const n = q.length - 1;
  q[0] = endRow(end, (i) => q[i] ?? 0);
  q[n] = endRow(end, (i) => q[n - i] ?? 0);
  return q;
}

/** The first pinned index a (the last is n − a). */
const inset = (end: End): number => (end === 'natural' ? 1 : 2);

/** ΔQ_j of a pinned index j for a unit move of knot k. */
function pinned(end: End, j: number, k: number): number {
  if (end === 'natural') return k === j ? 1 : 0;
  return k === j ? 4 / 3 : k === j - 1 || k === j + 1 ? -1 / 6 : 0;
}

/**
 * The exact m_i of a column the end condition pins (natural Q_1 = P_1, not-a-knot
 * Q_2 = (8P_2 − P_1 − P_3)/6, and their mirrors Q_{n−1}, Q_{n−2}) for a unit move of knot k, or
 * null when column i is not pinned. Outside the pin's own knots it is exactly 0: not a value too
 * small to represent but a zero of the end condition (the influence matrix's caption counts them).
 */
export function pinnedMultiplier(n: number, k: number, i: number, end: End): number | null {
  if (end === 'paper') return null;
  const a = inset(end);
  if (i === a) return pinned(end, a, k);
  if (i === n - a) return pinned(end, n - a, k);
  return null;
}

/** m_i for a ≤ i ≤ b, from the closed forms above. */
function inside(end: End, a: number, b: number, k: number, i: number): number {
  const w = 1 - rpow(2 * (b - a));
  const lo = Math.min(i, k);
  const hi = Math.max(i, k);
  let v =
    (pinned(end, a, k) * rpow(i - a) * (1 - rpow(2 * (b - i))) +
      pinned(end, b, k) * rpow(b - i) * (1 - rpow(2 * (i - a)))) /
    w;
  if (k > a && k < b) {
    v += (SQRT3 * rpow(hi - lo) * (1 - rpow(2 * (lo - a))) * (1 - rpow(2 * (b - hi)))) / w;
  }
  return v;
}

/**
 * Exact m_i (`ΔQ_i = m_i ΔP_k`) of an open curve with natural or not-a-knot ends, O(1) for any
 * i = 0 … n: the closed forms inside, the end rows outside (by the curve's mirror symmetry
 * i → n − i, k → n − k at the far end).
 */
export function endMultiplier(n: number, k: number, i: number, end: End): number {
  const a = inset(end);
  const b = n - a;
  if (i > b) return endMultiplier(n, n - k, n - i, end);
  if (i >= a) return inside(end, a, b, k, i);
  const m2 = inside(end, a, b, k, 2);
  if (end === 'natural') return endRow(end, (j) => (j === 2 ? m2 : inside(end, a, b, k, j)));
  const m1 = (k === 2 ? 6 : 0) - 4 * m2 - inside(end, a, b, k, 3); // row 2
  return i === 1 ? m1 : (k === 1 ? 6 : 0) - 4 * m1 - m2; // row 1
}

/**
 * Inverse pivots `1/d_t` of the 4/1 tridiagonal matrix, `d_0 = 4`, `d_t = 4 − 1/d_{t−1}`;
 * past PIVOTS rows they sit at their floating-point fixed point 1/(2 + √3).
 */
const PIVOTS = 48;
const INV_PIVOT: Float64Array = (() => {
  const w = new Float64Array(PIVOTS);
  let d = 4;
  for (let t = 0; t < PIVOTS; t++) {
    w[t] = 1 / d;
    d = 4 - w[t]!;
  }
  return w;
})();
const INV_PIVOT_LIMIT = INV_PIVOT[PIVOTS - 1]!;

/**
 * The end rows, at both ends (the far one mirrored, i → n − i): `pin` sets Q_a (natural
 * `Q_1 = P_1`, not-a-knot `Q_2 = (8P_2 − P_1 − P_3)/6`); otherwise the outer control points follow
 * (natural `Q_0 = 2Q_1 − Q_2`; not-a-knot rows 2 and 1 give Q_1, then Q_0).
 */
function endRows(p: ArrayLike<number>, q: Float64Array, n: number, end: End, pin: boolean): void {
  for (let s = 0; s < 4; s++) {
    const at = (i: number) => 2 * (s > 1 ? n - i : i) + (s & 1); // Q_i, or Q_{n−i}, coordinate s & 1
    const P = (j: number) => p[at(j) - 2]!;
    const Q = (i: number) => q[at(i)]!;
    if (pin) q[at(inset(end))] = end === 'natural' ? P(1) : (8 * P(2) - P(1) - P(3)) / 6;
    else if (end === 'natural') q[at(0)] = endRow(end, Q);
    else {
      q[at(1)] = 6 * P(2) - 4 * Q(2) - Q(3);
      q[at(0)] = 6 * P(1) - 4 * Q(1) - Q(2);
    }
  }
}

/**
 * Knots → control points with natural or not-a-knot ends (`count` = n − 1 knots `P_1 … P_{n−1}`
 * at `p`, `Q_0 … Q_n` into `q`): the pinned points, a Thomas sweep between them, then the ends.
 * O(n). Returns 0, or NaN if a non-finite value entered (Q_0 and Q_n depend on every knot).
 */
export function solveEnds(p: ArrayLike<number>, count: number, q: Float64Array, end: End): number {
  const n = count + 1;
  const a = inset(end);
  const b = n - a;
  endRows(p, q, n, end, true);
  // Rows a+1 … b−1 with Q_a, Q_b known (Thomas): g_t = 6P − w_{t−1} g_{t−1} into q, where the
  // first row's "w g" is 1 · Q_a; then x_t = (g_t − x_{t+1}) w_t, the last row less Q_b.
  let gx = q[2 * a]!;
  let gy = q[2 * a + 1]!;
  let w = 1;
  for (let j = a + 1, t = 0; j < b; j++, t++) {
    gx = 6 * p[2 * j - 2]! - w * gx;
    gy = 6 * p[2 * j - 1]! - w * gy;
    q[2 * j] = gx;
    q[2 * j + 1] = gy;
    w = t < PIVOTS ? INV_PIVOT[t]! : INV_PIVOT_LIMIT;
  }
  if (b - 1 > a) {
    let x = (gx - q[2 * b]!) * w;
    let y = (gy - q[2 * b + 1]!) * w;
    q[2 * b - 2] = x;
    q[2 * b - 1] = y;
    for (let j = b - 2, t = b - a - 3; j > a; j--, t--) {
      w = t < PIVOTS ? INV_PIVOT[t]! : INV_PIVOT_LIMIT;
      x = (q[2 * j]! - x) * w;
      y = (q[2 * j + 1]! - y) * w;
      q[2 * j] = x;
      q[2 * j + 1] = y;
    }
  }
  endRows(p, q, n, end, false);
  return q[0]! * 0 + q[1]! * 0 + q[2 * n]! * 0 + q[2 * n + 1]! * 0;
}
