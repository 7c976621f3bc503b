import { en, type Messages } from '../../i18n/index.ts';
import { BAND_CORE, CLASSES, classNameOf, type EncodingClass, markStyle } from '../encoding.ts';
import type { Compare } from '../figure/compare.ts';
import { CROSS, PLUS } from '../marks.ts';

/**
 * The legend's paper and muted ink: tokens.css's defaults (tests/view/panels hold them to the
 * generated TOKENS). Not read from figureStyle.ts, which the element's core would then carry
 * whole (its figure rules are the export's).
 */
export const LEGEND_INK = { paper: '#ffffff', muted: '#6b6b70' } as const;

/** One shape of a swatch: its tag, its attributes in a 34 × 18 box (class, geometry), its text. */
export type LegendShape = [
  tag: 'path' | 'circle' | 'text' | 'rect',
  attrs: Readonly<Record<string, string | number>>,
  text?: string,
];

/** One key entry: a few SVG shapes drawn with the figure's own classes, and its words. */
export interface LegendSwatch {
  shapes: LegendShape[];
  label: string;
  /** The entry whose words follow the figure (the Qᵢ labels'), for the panel to rewrite. */
  id?: 'q-label';
}

/** What the figure's key says: the panel (legend.ts) and the exports (export/legendSvg.ts) draw this. */
export interface LegendData {
  swatches: LegendSwatch[];
  /** The encoding's classes (encoding.ts), each drawn as the figure draws it, and what they mean. */
  classes: { classes: readonly EncodingClass[]; label: string };
}

const NS = 'http://www.w3.org/2000/svg';

/** Draws `shapes` into `parent` (an SVG element of `doc`): the panel's and the export's one way. */
export function appendShapes(doc: Document, parent: Element, shapes: readonly LegendShape[]): void {
  for (const [tag, attrs, text] of shapes) {
    const shape = doc.createElementNS(NS, tag);
    for (const [k, v] of Object.entries(attrs)) shape.setAttribute(k, String(v));
    if (text) shape.textContent = text;
    parent.append(shape);
  }
}

/** The size of one swatch, px. */
export const SWATCH = { width: 34, height: 18 } as const;

/** A + mark drawn in class c: its class name, colour and width, as encodeMark draws the figure's. */
export function plusIn(c: EncodingClass, at: string): Record<string, string | number> {
  return {
    class: `ks-ctrl ks-ctrl-after ${classNameOf(c)}`,
    transform: at,
    d: PLUS,
    ...markStyle(c),
  };
}

/** The width of one class's cell in the encoding's key, px (its height is CELL_HEIGHT). */
export const CELL = 50;
export const CELL_HEIGHT = 52;

/**
 * One class's cell of the encoding's key, in a CELL × CELL_HEIGHT box, as the figure draws that
 * class: its + mark, its band with the band's core of paper (not for the first class: bands are
 * drawn only for D > 0.002), and its range under them. The panel and the export draw these shapes
 * (their classes style the panel; the attributes serve the export, which has no legend CSS).
 */
export function classCell(c: EncodingClass): LegendShape[] {
  const band = { x: 3, width: CELL - 6 };
  return [
    ['path', { ...plusIn(c, `translate(${CELL / 2},9)`), 'data-testid': `legend-mark-${c.index}` }],
    ...(c.index > 0
      ? ([
          [
            'rect',
            {
              ...band,
              class: `ks-band-swatch ${classNameOf(c)}`,
              'data-testid': `legend-band-${c.index}`,
              y: 26 - c.band / 2,
              height: c.band,
              fill: c.colour,
            },
          ],
          [
            'rect',
            {
              ...band,
              class: 'ks-band-swatch-core',
              y: 26 - BAND_CORE / 2,
              height: BAND_CORE,
              fill: LEGEND_INK.paper,
            },
          ],
        ] as LegendShape[])
      : []),
    [
      'text',
      {
        class: 'ks-ramp-label',
        x: CELL / 2,
        y: 47,
        'text-anchor': 'middle',
        'font-size': 10,
        fill: LEGEND_INK.muted,
      },
      c.label,
    ],
  ];
}

/** The comparison curve's two entries (before, after) when it is drawn, else none. */
export function compareSwatches(
  compare: Compare,
  strings: Messages['legend'] = en.legend,
): LegendSwatch[] {
  if (compare !== 'catmull-rom') return [];
  return (['before', 'after'] as const).map((w) => ({
    shapes: [['path', { class: `ks-cr ks-cr-${w}`, d: 'M2,9H32' }]],
    label: w === 'before' ? strings.crBefore : strings.crAfter,
  }));
}

/**
 * The figure's key in one language: line styles, the paper's marks, what × and + in one place
 * mean, the Qᵢ labels, and the encoding's classes; one source for the legend panel and the saved
 * figures. With `compare` on, the comparison curve's entries follow the B-spline's two; `same`
 * are the control points the figure draws as one (doubledEnds), named in the Qᵢ entry only then.
 */
export function legendEntries(
  strings: Messages['legend'] = en.legend,
  compare: Compare = 'none',
  same: readonly (readonly [number, number])[] = [],
): LegendData {
  const S = strings;
  const at = 'translate(17,9)';
  // The + of the middle class: the key's own entry for "control point after".
  const plus = plusIn(CLASSES[2]!, at);
  const cross = { class: 'ks-ctrl ks-ctrl-before', transform: at, d: CROSS };
  return {
    swatches: [
      { shapes: [['path', { class: 'ks-curve ks-curve-before', d: 'M2,9H32' }]], label: S.before },
      { shapes: [['path', { class: 'ks-curve ks-curve-after', d: 'M2,9H32' }]], label: S.after },
      ...compareSwatches(compare, S),
      { shapes: [['path', cross]], label: S.ctrlBefore },
      { shapes: [['path', plus]], label: S.ctrlAfter },
      {
        shapes: [
          ['path', cross],
          ['path', plus],
        ],
        label: S.coincide,
      },
      {
        shapes: [['text', { class: 'ks-q-label', x: 17, y: 13, 'text-anchor': 'middle' }, 'Qᵢ']],
        label: S.qLabel(same),
        id: 'q-label',
      },
      { shapes: [['circle', { class: 'ks-knot-dot', cx: 17, cy: 9, r: 5 }]], label: S.knot },
      { shapes: [['circle', { class: 'ks-ghost', cx: 17, cy: 9, r: 5 }]], label: S.ghost },
    ],
    classes: { classes: CLASSES, label: S.influence },
  };
}
