import { SQRT3 } from '../../spline/constants.ts';

/**
 * The influence matrix's own colour scale, apart from the figure's single encoding
 * (src/view/encoding.ts): a signed log-magnitude scale. The sign picks the side of a diverging
 * scheme (positive blue, negative red), log₁₀|m| from 10⁻⁶ to the scale's top (the matrix's
 * largest |m|, at least √3) the distance from its pale centre. Every non-zero m keeps at least
 * GAP of that distance, so a full inverse shows as every cell tinted; only an exact zero is the
 * centre's grey.
 */

/** The scale's least magnitude: log₁₀|m| at LOG_MIN (and below) is the palest tint. */
export const LOG_MIN = -6;
/**
 * The least top of the scale, √3: an inner knot's own m_k, the largest |m| with the paper's ends;
 * natural and not-a-knot end rows go above it (to 2.27 and 5.43), so scaleTop raises the top.
 */
export const TOP_MIN = SQRT3;
/** The least distance from the centre of a non-zero value, so a tiny one is not taken for zero. */
export const GAP = 0.1;

/** The top of the scale for these cells: their largest finite |m|, at least TOP_MIN. */
export function scaleTop(values: ArrayLike<number>): number {
  let top = TOP_MIN;
  for (let j = 0; j < values.length; j++) {
    const a = Math.abs(values[j]!);
    if (a > top && Number.isFinite(a)) top = a;
  }
  return top;
}

/**
 * Position 0…1 of m on the diverging scheme whose ends are ±top: 0.5 for 0, above for positive,
 * below for negative.
 */
export function signedLogT(m: number, top: number = TOP_MIN): number {
  if (!Number.isFinite(m) || m === 0) return 0.5;
  const logMax = Math.log10(top);
  const u = Math.max(0, Math.min(1, (Math.log10(Math.abs(m)) - LOG_MIN) / (logMax - LOG_MIN)));
  return 0.5 + (Math.sign(m) * (GAP + (1 - GAP) * u)) / 2;
}

/** ColorBrewer's RdBu, 11 classes (red → blue), as d3-scale-chromatic's interpolateRdBu ramps it. */
const RDBU = [
  '67001f',
  'b2182b',
  'd6604d',
  'f4a582',
  'fddbc7',
  'f7f7f7',
  'd1e5f0',
  '92c5de',
  '4393c3',
  '2166ac',
  '053061',
];
const CHANNELS = [0, 2, 4].map((at) =>
  RDBU.map((hex) => Number.parseInt(hex.slice(at, at + 2), 16)),
);

/**
 * A uniform cubic B-spline through the values at t ∈ [0, 1] — d3-interpolate's
 * interpolateBasis, which d3-scale-chromatic's ramps use, with its doubled-end extrapolation.
 */
function basis(values: number[], t: number): number {
  const n = values.length - 1;
  const i = t <= 0 ? 0 : t >= 1 ? n - 1 : Math.floor(t * n);
  const s = Math.max(0, Math.min(1, t));
  const v1 = values[i]!;
  const v2 = values[i + 1]!;
  const v0 = i > 0 ? values[i - 1]! : 2 * v1 - v2;
  const v3 = i < n - 1 ? values[i + 2]! : 2 * v2 - v1;
  const t1 = (s - i / n) * n;
  const t2 = t1 * t1;
  const t3 = t2 * t1;
  return (
    ((1 - 3 * t1 + 3 * t2 - t3) * v0 +
      (4 - 6 * t2 + 3 * t3) * v1 +
      (1 + 3 * t1 + 3 * t2 - 3 * t3) * v2 +
      t3 * v3) /
    6
  );
}

/**
 * RdBu at t ∈ [0, 1] exactly as d3-scale-chromatic's interpolateRdBu gives it ("rgb(r, g, b)"),
 * inlined because that module's bundle brings all its schemes (12 kB gzip) for this one; the unit
 * test checks it against d3-scale-chromatic.
 */
export function rdBu(t: number): string {
  const c = (v: number) => Math.max(0, Math.min(255, Math.round(v) || 0));
  const [r, g, b] = CHANNELS.map((ch) => c(basis(ch, t)));
  return `rgb(${r}, ${g}, ${b})`;
}

/** The colour of a cell m_i on the influence matrix's scale up to `top` (scaleTop of its cells). */
export function influenceCellColour(m: number, top: number = TOP_MIN): string {
  return rdBu(signedLogT(m, top));
}
