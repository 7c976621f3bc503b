/**
 * B-spline basis functions on any knot vector `t` (de Boor–Cox; Piegl & Tiller, The NURBS Book,
 * A2.2 and A2.3): the degree + 1 functions nonzero on `[t[span], t[span+1])`, and derivatives.
 */

/**
 * The span `s` with `t[s] ≤ x < t[s+1]` among `t[lo] … t[hi]` (x = t[hi] gives hi − 1, so the
 * right end of the domain belongs to its last interval), by bisection.
 */
export function findSpan(t: ArrayLike<number>, lo: number, hi: number, x: number): number {
  if (x >= t[hi]!) {
    let s = hi - 1;
    while (s > lo && t[s]! === t[hi]!) s--;
    return s;
  }
  if (x <= t[lo]!) return lo;
  let a = lo;
  let b = hi;
  while (b - a > 1) {
    const m = (a + b) >> 1;
    if (x < t[m]!) b = m;
    else a = m;
  }
  return a;
}

/** Scratch for basisValues (degree ≤ 5): no allocation per point. */
const LEFT = new Float64Array(8);
const RIGHT = new Float64Array(8);

/**
 * The values of the degree + 1 basis functions `B_{span−degree} … B_span` at x, written into
 * `out[0 … degree]` (A2.2): the hot path of sampling and collocation, allocation-free.
 */
export function basisValues(
  t: ArrayLike<number>,
  degree: number,
  span: number,
  x: number,
  out: Float64Array,
): Float64Array {
  out[0] = 1;
  for (let j = 1; j <= degree; j++) {
    LEFT[j] = x - t[span + 1 - j]!;
    RIGHT[j] = t[span + j]! - x;
    let saved = 0;
    for (let r = 0; r < j; r++) {
      const temp = out[r]! / (RIGHT[r + 1]! + LEFT[j - r]!);
      out[r] = saved + RIGHT[r + 1]! * temp;
      saved = LEFT[j - r]! * temp;
    }
    out[j] = saved;
  }
  return out;
}

/**
 * The nu-th derivatives (nu = 0: the values) of the degree + 1 basis functions
 * `B_{span−degree} … B_span` at x, written into `out[0 … degree]`.
 */
export function basisDerivatives(
  t: ArrayLike<number>,
  degree: number,
  span: number,
  x: number,
  nu: number,
  out: Float64Array,
): Float64Array {
  const p = degree;
  // ndu[j][r]: values of degree j (upper triangle) and knot differences (lower), A2.3.
  const ndu: number[][] = Array.from({ length: p + 1 }, () => new Array<number>(p + 1).fill(0));
  const left = new Array<number>(p + 1).fill(0);
  const right = new Array<number>(p + 1).fill(0);
  ndu[0]![0] = 1;
  for (let j = 1; j <= p; j++) {
    left[j] = x - t[span + 1 - j]!;
    right[j] = t[span + j]! - x;
    let saved = 0;
    for (let r = 0; r < j; r++) {
      ndu[j]![r] = right[r + 1]! + left[j - r]!;
      const temp = ndu[r]![j - 1]! / ndu[j]![r]!;
      ndu[r]![j] = saved + right[r + 1]! * temp;
      saved = left[j - r]! * temp;
    }
    ndu[j]![j] = saved;
  }
  if (nu === 0) {
    for (let j = 0; j <= p; j++) out[j] = ndu[j]![p]!;
    return out;
  }
  if (nu > p) {
    out.fill(0, 0, p + 1);
    return out;
  }
  const a = [new Array<number>(p + 1).fill(0), new Array<number>(p + 1).fill(0)];
  for (let r = 0; r <= p; r++) {
    let s1 = 0;
    let s2 = 1;
    a[0]![0] = 1;
    let ders: number[] = [];
    for (let k = 1; k <= nu; k++) {
      let d = 0;
      const rk = r - k;
      const pk = p - k;
      if (r >= k) {
        a[s2]![0] = a[s1]![0]! / ndu[pk + 1]![rk]!;
        d = a[s2]![0]! * ndu[rk]![pk]!;
      }
      const j1 = rk >= -1 ? 1 : -rk;
      const j2 = r - 1 <= pk ? k - 1 : p - r;
      for (let j = j1; j <= j2; j++) {
        a[s2]![j] = (a[s1]![j]! - a[s1]![j - 1]!) / ndu[pk + 1]![rk + j]!;
        d += a[s2]![j]! * ndu[rk + j]![pk]!;
      }
      if (r <= pk) {
        a[s2]![k] = -a[s1]![k - 1]! / ndu[pk + 1]![r]!;
        d += a[s2]![k]! * ndu[r]![pk]!;
      }
      ders = [d];
      const tmp = s1;
      s1 = s2;
      s2 = tmp;
    }
    let f = 1;
    for (let k = p; k > p - nu; k--) f *= k;
    out[r] = ders[0]! * f;
  }
  return out;
}
