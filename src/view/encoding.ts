/**
 * The one encoding of "how far it moved per unit ΔP" (|mᵢ| for a control point, Dᵢ for a
 * segment) shared by the figure's + marks and bands, the legend and both plots: five classes, one
 * per decade, each drawn in one colour and one width.
 *
 * The colours are cividis (Nuñez, Anderton & Renslow 2018, "Optimizing colormaps with
 * consideration for color vision deficiency", PLOS ONE 13(7)) sampled at t = 0.8, 0.6, 0.4, 0.2,
 * 0 (d3-scale-chromatic's interpolateCividis; the unit test checks every one against it): built
 * for colour-vision deficiency, its lightness falls monotonically (CIE L* 75.6 → 12.8, ≥ 15 apart
 * here), so the classes keep their order in greyscale print. Its pale yellow end (t > 0.8) is
 * left out: too faint on paper for a mark. The widths repeat the class for black-and-white print.
 */

/** One class of the encoding: what it holds, its colour, its widths, its legend label. */
export interface EncodingClass {
  /** 0 (barely moved) … 4 (moved at least as far as the knot). */
  index: number;
  /** The lower bound of |v| (inclusive); the upper is the next class's. 0 for the first class. */
  from: number;
  /** The fill or stroke of everything drawn in this class (hex). */
  colour: string;
  /** The stroke width of a + mark in px. */
  mark: number;
  /** The stroke width of a band in px (its paper core, BAND_CORE, in the middle). */
  band: number;
  /** Its range as the legend prints it. */
  label: string;
}

/** The classes, lowest first: < 10⁻³, 10⁻³–0.01, 0.01–0.1, 0.1–1, ≥ 1. */
export const CLASSES: readonly EncodingClass[] = [
  { index: 0, from: 0, colour: '#caba6a', mark: 1.2, band: 6, label: '< 10⁻³' },
  { index: 1, from: 1e-3, colour: '#948f78', mark: 1.6, band: 8, label: '10⁻³–0.01' },
  { index: 2, from: 1e-2, colour: '#696970', mark: 2, band: 10, label: '0.01–0.1' },
  { index: 3, from: 1e-1, colour: '#2b446e', mark: 2.4, band: 12, label: '0.1–1' },
  { index: 4, from: 1, colour: '#002051', mark: 2.8, band: 14, label: '≥ 1' },
];

/** The width of a band's core of paper in px, which keeps the dashed after-curve on it legible. */
export const BAND_CORE = 4;

/** The cividis parameter t of each class's colour (for the test against d3-scale-chromatic). */
export const CLASS_T: readonly number[] = [0.8, 0.6, 0.4, 0.2, 0];

/**
 * The class of a value |v| (sign ignored; NaN and 0 are class 0). A value within 1e-9 (relative)
 * under a break counts as on it: a D of exactly 1 solved as 0.9999999999999998 is still ≥ 1.
 */
export function classOf(v: number): EncodingClass {
  const a = Math.abs(v) * (1 + 1e-9);
  for (let c = CLASSES.length - 1; c > 0; c--) if (a >= CLASSES[c]!.from) return CLASSES[c]!;
  return CLASSES[0]!;
}

/** The class name that marks an element as drawn in class c (`ks-enc-0` … `ks-enc-4`). */
export function classNameOf(c: EncodingClass): string {
  return `ks-enc-${c.index}`;
}

/**
 * Draws a + mark in encoding class c: its class name (`ks-enc-i`, the hook tests and print read),
 * colour and width, as presentation attributes (figure.css leaves both to them), so the mark, the
 * legend's swatch and the exported SVG show the same.
 */
export function encodeMark(el: Element, c: EncodingClass): void {
  for (const k of CLASSES) el.classList.toggle(classNameOf(k), k === c);
  for (const [k, v] of Object.entries(markStyle(c))) el.setAttribute(k, String(v));
}

/** A + mark's presentation attributes in class c: its colour and width. */
export function markStyle(c: EncodingClass): { stroke: string; 'stroke-width': number } {
  return { stroke: c.colour, 'stroke-width': c.mark };
}
