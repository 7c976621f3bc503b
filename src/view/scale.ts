import { interpolateCividis } from 'd3-scale-chromatic';

/**
 * The colour of an influence |m_i| or D_i on one log scale shared by the figure and its legend:
 * 1e-4 or less is pale, 1 or more is darkest. Cividis is built for colour-vision deficiency and
 * its lightness falls monotonically, so it also reads in black-and-white print.
 */
export const INFLUENCE_MIN = 1e-4;

/** Position 0…1 of a value on the influence scale. */
export function influenceT(v: number): number {
  const a = Math.abs(v);
  if (!(a > INFLUENCE_MIN)) return 0;
  return Math.min(1, Math.log10(a / INFLUENCE_MIN) / -Math.log10(INFLUENCE_MIN));
}

/** The colour of a value on the influence scale (pale yellow → dark blue). */
export function influenceColour(v: number): string {
  return interpolateCividis(0.95 - 0.95 * influenceT(v));
}
