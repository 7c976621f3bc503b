/**
 * The uniform cubic B-spline basis of Sec. 2 and its power-basis coefficients.
 * `x0(t) = (1−t)³/6`, `x1(t) = (3t³ − 6t² + 4)/6`, `x2(t) = (−3t³ + 3t² + 3t + 1)/6`, `x3(t) = t³/6`.
 */

/** Coefficients `[c0, c1, c2, c3]` of `a·x0 + b·x1 + c·x2 + d·x3 = c0 + c1 t + c2 t² + c3 t³`. */
export function powerCoefficients(
  a: number,
  b: number,
  c: number,
  d: number,
): [number, number, number, number] {
  return [(a + 4 * b + c) / 6, (c - a) / 2, (a - 2 * b + c) / 2, (-a + 3 * b - 3 * c + d) / 6];
}

/** The four basis weights at `t`, written into `w`. */
export function basisWeights(t: number, w: Float64Array | number[]): void {
  const s = 1 - t;
  const t2 = t * t;
  const t3 = t2 * t;
  w[0] = (s * s * s) / 6;
  w[1] = (3 * t3 - 6 * t2 + 4) / 6;
  w[2] = (-3 * t3 + 3 * t2 + 3 * t + 1) / 6;
  w[3] = t3 / 6;
}
