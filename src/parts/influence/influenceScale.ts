/**
 * The influence matrix's own colour scale, apart from the figure's single encoding
 * (src/view/encoding.ts): the sign is the hue (positive blue, negative red-orange), the size the
 * depth — CIE L* falls linearly in log₁₀|m| from LOG_MIN (the palest tint) to the scale's top (the
 * largest |m| shown), and never below L_DEEP, so the diagonal's 1.732 and its neighbour's −0.464
 * are not both near-black: each step of the band (×(√3 − 2), 0.57 decades) is about 9 L* lighter.
 * Every non-zero m keeps at least GAP of the distance from the centre (a full inverse shows every
 * cell tinted); an exact zero is the centre's neutral grey, darker than the palest tint.
 */

/** The scale's least magnitude: log₁₀|m| at LOG_MIN (and below) is the palest tint. */
export const LOG_MIN = -4;
/**
 * The top of a scale with nothing to show (every cell 0), and signedLogT's default: √3, an inner
 * knot's own m_k on a long curve. A matrix's top is its own largest |m| (scaleTop): 1.732049 for
 * Fig. 2, natural ends 2.27 (→ 4 − √3), not-a-knot 5.43 (n = 12), a closed curve with an even
 * number of control points above √3 (n = 3: 7/4).
 */
export const TOP_MIN = Math.sqrt(3);
/** The least distance from the centre of a non-zero value, so a tiny one is not taken for zero. */
export const GAP = 0.1;

/** CIE L* of the palest tint (log₁₀|m| ≤ LOG_MIN) and of the top; a zero's grey. */
export const L_PALE = 96;
export const L_DEEP = 30;
export const L_ZERO = 84;
/** CIE LCh chroma at the palest tint and at the top, and the two hues (degrees). */
const C_PALE = 8;
const C_DEEP = 46;
const HUE_POSITIVE = 268;
const HUE_NEGATIVE = 38;

/** The top of the scale for these cells: their largest finite |m| (TOP_MIN when all are 0). */
export function scaleTop(values: ArrayLike<number>): number {
  let top = 0;
  for (let j = 0; j < values.length; j++) {
    const a = Math.abs(values[j]!);
    if (a > top && Number.isFinite(a)) top = a;
  }
  return top > 0 ? top : TOP_MIN;
}

/** The depth 0…1 of a non-zero m: linear in log₁₀|m| from LOG_MIN (0) to log₁₀ top (1), clamped. */
export function depthOf(m: number, top: number = TOP_MIN): number {
  const u = (Math.log10(Math.abs(m)) - LOG_MIN) / (Math.log10(top) - LOG_MIN);
  return Math.max(0, Math.min(1, u));
}

/**
 * Position 0…1 of m on the bar whose ends are ±top: 0.5 for 0, above for positive, below for
 * negative, its distance from 0.5 GAP/2 … 1/2 by its depth.
 */
export function signedLogT(m: number, top: number = TOP_MIN): number {
  if (!Number.isFinite(m) || m === 0) return 0.5;
  return 0.5 + (Math.sign(m) * (GAP + (1 - GAP) * depthOf(m, top))) / 2;
}

/** sRGB's transfer function and an 8-bit channel. */
function channel(linear: number): number {
  const c = linear <= 0.0031308 ? 12.92 * linear : 1.055 * linear ** (1 / 2.4) - 0.055;
  return Math.max(0, Math.min(255, Math.round(c * 255)));
}

/** CIE L*a*b* (D65) as "rgb(r, g, b)", clipped to sRGB. */
export function labRgb(L: number, a: number, b: number): string {
  const f = (t: number) => (t > 6 / 29 ? t ** 3 : 3 * (6 / 29) ** 2 * (t - 4 / 29));
  const fy = (L + 16) / 116;
  const x = 0.95047 * f(fy + a / 500);
  const y = f(fy);
  const z = 1.08883 * f(fy - b / 200);
  const r = channel(3.2404542 * x - 1.5371385 * y - 0.4985314 * z);
  const g = channel(-0.969266 * x + 1.8760108 * y + 0.041556 * z);
  const bl = channel(0.0556434 * x - 0.2040259 * y + 1.0572252 * z);
  return `rgb(${r}, ${g}, ${bl})`;
}

/** The neutral grey of an exact zero. */
export const ZERO_COLOUR = labRgb(L_ZERO, 0, 0);

/** The colour of a sign (±1) at depth u ∈ [0, 1]: lower L*, more chroma, the deeper. */
function depthColour(sign: number, u: number): string {
  const L = L_PALE - (L_PALE - L_DEEP) * u;
  const C = C_PALE + (C_DEEP - C_PALE) * u;
  const h = ((sign > 0 ? HUE_POSITIVE : HUE_NEGATIVE) * Math.PI) / 180;
  return labRgb(L, C * Math.cos(h), C * Math.sin(h));
}

/** The bar's colour at t ∈ [0, 1]: the zero grey within GAP/2 of the centre, else the sign's hue. */
export function rampColour(t: number): string {
  const d = Math.abs(t - 0.5) * 2;
  if (!(d >= GAP)) return ZERO_COLOUR;
  return depthColour(t - 0.5, Math.min(1, (d - GAP) / (1 - GAP)));
}

/** The colour of a cell m_i on the influence matrix's scale up to `top` (scaleTop of its cells). */
export function influenceCellColour(m: number, top: number = TOP_MIN): string {
  if (!Number.isFinite(m) || m === 0) return ZERO_COLOUR;
  return depthColour(m, depthOf(m, top));
}
