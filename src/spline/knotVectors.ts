import type { Seam } from './degree.ts';
import type { End } from './indexing.ts';

/**
 * The knot vector of an open curve of degree d through parameters x, as scipy's
 * `make_interp_spline` builds it. Not-a-knot (its default, `_not_a_knot`; de Boor XIII(12)):
 * d + 1 copies of each end, and inside, for odd d the parameters `x[(d+1)/2 … −(d+1)/2]`, for even
 * d the mid-points of neighbouring parameters less the first and last d/2 of them. Natural
 * (`_augknt`): every parameter a knot, the ends d + 1 times.
 */
export function openKnotVector(x: ArrayLike<number>, degree: number, end: End): Float64Array {
  const n = x.length;
  const inner: number[] = [];
  if (end === 'natural') for (let i = 1; i < n - 1; i++) inner.push(x[i]!);
  else if (degree % 2 === 1) {
    const k2 = (degree + 1) / 2;
    for (let i = k2; i < n - k2; i++) inner.push(x[i]!);
  } else {
    const k2 = degree / 2;
    for (let i = k2; i < n - 1 - k2; i++) inner.push((x[i]! + x[i + 1]!) / 2);
  }
  const t = new Float64Array(2 * (degree + 1) + inner.length);
  t.fill(x[0]!, 0, degree + 1);
  t.set(inner, degree + 1);
  t.fill(x[n - 1]!, degree + 1 + inner.length);
  return t;
}

/**
 * How many knots beyond each end of a closed curve's period the extended knot vector keeps
 * (enough for any basis function that meets the period).
 */
export const cyclicMargin = (degree: number): number => degree + 2;

/**
 * The extended knot vector of a closed curve of degree d through parameters `x_0 … x_N` (x_N the
 * loop's end, period T = x_N − x_0): one period of knots τ_0 … τ_{N−1}, repeated with period T
 * from τ_{−E} to τ_{N+E} (E = cyclicMargin), entry e holding τ_{e−E}. Odd d: τ_j = x_j; even d:
 * τ_j = μ_{j−1}, the mid-point of x_{j−1} and x_j, and with `seam = 'scipy'` τ_0 = x_0 (scipy's
 * `_periodic_knots`, which keeps x_0 and drops the closing mid-point).
 */
export function cyclicKnotVector(x: ArrayLike<number>, degree: number, seam: Seam): Float64Array {
  const N = x.length - 1;
  const period = x[N]! - x[0]!;
  const tau = new Float64Array(N);
  if (degree % 2 === 1) for (let j = 0; j < N; j++) tau[j] = x[j]!;
  else {
    tau[0] = seam === 'scipy' ? x[0]! : (x[N - 1]! + x[N]!) / 2 - period;
    for (let j = 1; j < N; j++) tau[j] = (x[j - 1]! + x[j]!) / 2;
  }
  const E = cyclicMargin(degree);
  const t = new Float64Array(N + 2 * E + 1);
  for (let e = 0; e < t.length; e++) {
    const j = e - E;
    const wrap = Math.floor(j / N);
    t[e] = tau[j - wrap * N]! + wrap * period;
  }
  return t;
}

/**
 * The label (paper index of the knot it is centred on) of the closed curve's B-spline whose
 * first knot is τ_s is `s + centreOffset(d)`: (d + 1)/2 for odd d, d/2 for even d. The labels make
 * the uniform closed curve's matrix a circulant centred on the diagonal, so m_k is the moved
 * knot's own multiplier (the relabelling scripts/spline-fixtures.py applies to the dense inverse).
 */
export const centreOffset = (degree: number): number =>
  degree % 2 === 1 ? (degree + 1) / 2 : degree / 2;
