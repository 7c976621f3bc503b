/**
 * Numbers shared by the solver, the multipliers and the incremental update.
 *
 * The characteristic equation of `Q_{i-1} + 4 Q_i + Q_{i+1} = 0` is `z² + 4z + 1 = 0`; its root
 * inside the unit circle is `r = √3 − 2 ≈ −0.268`, the paper's `(√3 − 2)`. Every decay in the
 * paper is a power of it.
 */
export const SQRT3 = Math.sqrt(3);

/** `r = √3 − 2`, the decay ratio (with its sign) of neighbouring multipliers. */
export const R = SQRT3 - 2;

/** Powers of r beyond this are below 2⁻¹⁹⁰ of r⁰ and treated as zero. */
export const POW_TABLE_SIZE = 128;

/** `RPOW[j] = r^j` for `j < POW_TABLE_SIZE`, built by repeated multiplication (exact to an ulp or two). */
export const RPOW: Float64Array = (() => {
  const t = new Float64Array(POW_TABLE_SIZE);
  t[0] = 1;
  for (let j = 1; j < POW_TABLE_SIZE; j++) t[j] = t[j - 1]! * R;
  return t;
})();

/** `r^j` for any integer `j ≥ 0`; zero past the table (it is far below one ulp of any term it meets). */
export function rpow(j: number): number {
  return j < POW_TABLE_SIZE ? RPOW[j]! : 0;
}

/**
 * Half-width of the window of control points a single knot move updates: beyond it
 * `|m_i| ≤ √3 · (2 − √3)^33 < 1e-18`, below one ulp of the change itself.
 */
export const WINDOW = 32;
