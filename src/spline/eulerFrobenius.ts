import { DEGREES, type Degree } from './degree.ts';

/**
 * The uniform B-spline of degree d (knots 0 … d+1) at x, by its explicit sum
 * `Σ_i (−1)^i C(d+1, i) (x − i)_+^d / d!`. Only used at a few points, where it is exact to an ulp
 * or two for d ≤ 5.
 */
export function cardinalBSpline(degree: number, x: number): number {
  let sum = 0;
  let binom = 1;
  let fact = 1;
  for (let j = 2; j <= degree; j++) fact *= j;
  for (let i = 0; i <= degree + 1; i++) {
    if (x > i) sum += (i % 2 === 0 ? 1 : -1) * binom * (x - i) ** degree;
    binom = (binom * (degree + 1 - i)) / (i + 1);
  }
  return Math.max(0, sum / fact);
}

/**
 * The interpolation row of the uniform B-spline of degree d at its centre: `a_j = B(centre + j)`,
 * j = −⌊d/2⌋ … ⌊d/2⌋ — (1, 6, 1)/8, (1, 4, 1)/6, (1, 76, 230, 76, 1)/384, (1, 26, 66, 26, 1)/120.
 * A knot moved by ΔP moves the coefficients by the inverse of this (bi-infinite or circulant) row.
 */
export function centreRow(degree: Degree): Float64Array {
  const half = Math.floor(degree / 2);
  const centre = (degree + 1) / 2;
  return Float64Array.from({ length: 2 * half + 1 }, (_, j) =>
    cardinalBSpline(degree, centre + j - half),
  );
}

/**
 * The roots of modulus < 1 of the Euler–Frobenius polynomial `Σ_j a_j z^{j+⌊d/2⌋}` (its other
 * roots are their reciprocals), largest modulus first: the decay ratios of a move's multipliers.
 * The row is palindromic, so `w = z + 1/z` turns it into a polynomial of degree ⌊d/2⌋ ≤ 2 in w,
 * solved in closed form; then `z = 2 / (w − √(w² − 4))`, free of cancellation for w < −2.
 */
export function eulerFrobeniusRoots(degree: Degree): Float64Array {
  const a = centreRow(degree);
  const half = (a.length - 1) / 2;
  const c = (j: number) => a[half + j]!;
  const ws: number[] = [];
  if (half === 1) ws.push(-c(0) / c(1));
  else {
    // c2 (w² − 2) + c1 w + c0 = 0, by the stable quadratic formula.
    const A = c(2);
    const B = c(1);
    const C = c(0) - 2 * c(2);
    const q = -0.5 * (B + Math.sign(B) * Math.sqrt(B * B - 4 * A * C));
    ws.push(q / A, C / q);
  }
  const roots = ws.map((w) => 2 / (w - Math.sqrt(w * w - 4)));
  return Float64Array.from(roots.sort((x, y) => Math.abs(y) - Math.abs(x)));
}

/** Each degree's decay ratios (eulerFrobeniusRoots), computed when the module loads. */
export const DECAY_RATIOS: Readonly<Record<Degree, Float64Array>> = Object.fromEntries(
  DEGREES.map((d) => [d, eulerFrobeniusRoots(d)]),
) as Record<Degree, Float64Array>;

/**
 * The partial-fraction weights of the inverse row: with `a(z) = Σ a_j z^j`, its bi-infinite inverse
 * is `c_j = Σ_λ w_λ λ^{|j|}` over the ratios λ, `w_λ = −λ / a′(1/λ)` (the residues at the roots
 * 1/λ outside the unit circle); the circulant of N points has
 * `c_j = Σ_λ w_λ (λ^j + λ^{N−j}) / (1 − λ^N)` (cubic: the paper's eq. (41), 6r/(r² − 1)).
 */
export function inverseWeights(degree: Degree): Float64Array {
  const a = centreRow(degree);
  const half = (a.length - 1) / 2;
  return Float64Array.from(DECAY_RATIOS[degree], (lambda) => {
    const z = 1 / lambda;
    let slope = 0;
    for (let j = -half; j <= half; j++) if (j !== 0) slope += j * a[half + j]! * z ** (j - 1);
    return -lambda / slope;
  });
}

const WEIGHTS: Readonly<Record<Degree, Float64Array>> = Object.fromEntries(
  DEGREES.map((d) => [d, inverseWeights(d)]),
) as Record<Degree, Float64Array>;

/** Entry j (cyclic distance, 0 ≤ j < N; any j ≥ 0 when N is Infinity) of the inverse row. */
export function cardinalMultiplier(degree: Degree, count: number, j: number): number {
  const ratios = DECAY_RATIOS[degree];
  const weights = WEIGHTS[degree];
  let m = 0;
  for (let r = 0; r < ratios.length; r++) {
    const l = ratios[r]!;
    m +=
      count === Number.POSITIVE_INFINITY
        ? weights[r]! * l ** j
        : (weights[r]! * (l ** j + l ** (count - j))) / (1 - l ** count);
  }
  return m;
}

/**
 * The half-width W of the window of control points a move of one knot changes by 1e-16 |ΔP| or
 * more, far from an open curve's ends: the largest j with `|c_j| ≥ 1e-16` (bi-infinite inverse
 * row). Computed, 21 / 28 / 37 / 45 for degree 2 / 3 / 4 / 5 (the paper's path keeps WINDOW = 32,
 * for 1e-18).
 */
export function degreeWindow(degree: Degree): number {
  let last = 0;
  for (let j = 0; j < 400; j++)
    if (Math.abs(cardinalMultiplier(degree, Number.POSITIVE_INFINITY, j)) >= 1e-16) last = j;
  return last;
}
