import { classOf } from './encoding.ts';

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

/**
 * Cividis at t ∈ [0, 1] (dark blue → yellow): the closed-form fit of Nuñez, Anderton & Renslow
 * (2018) exactly as d3-scale-chromatic's interpolateCividis computes it, inlined because that
 * module's bundle brings all its colour schemes (12 kB gzip) for this one function; the unit
 * test checks it against d3-scale-chromatic.
 */
export function cividis(t: number): string {
  const u = Math.max(0, Math.min(1, t));
  const c = (v: number) => Math.max(0, Math.min(255, Math.round(v)));
  const r = c(-4.54 - u * (35.34 - u * (2381.73 - u * (6402.7 - u * (7024.72 - u * 2710.57)))));
  const g = c(32.49 + u * (170.73 + u * (52.82 - u * (131.46 - u * (176.58 - u * 67.37)))));
  const b = c(81.24 + u * (442.36 - u * (2482.43 - u * (6167.24 - u * (6614.94 - u * 2475.67)))));
  return `rgb(${r}, ${g}, ${b})`;
}

/** The colour of a value's encoding class (encoding.ts, the one the figure, legend and plots draw). */
export function influenceColour(v: number): string {
  return classOf(v).colour;
}
