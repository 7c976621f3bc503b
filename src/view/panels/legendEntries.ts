import { en, type Messages } from '../../i18n/index.ts';
import { CLASSES, classNameOf, type EncodingClass } from '../encoding.ts';
import { CROSS, PLUS } from '../marks.ts';

/** One shape of a swatch: its tag, its attributes in a 34 × 18 box (class, geometry), its text. */
export type LegendShape = [
  tag: 'path' | 'circle' | 'text',
  attrs: Readonly<Record<string, string | number>>,
  text?: string,
];

/** One key entry: a few SVG shapes drawn with the figure's own classes, and its words. */
export interface LegendSwatch {
  shapes: LegendShape[];
  label: string;
}

/** What the figure's key says: the panel (legend.ts) and the exports (export/legendSvg.ts) draw this. */
export interface LegendData {
  swatches: LegendSwatch[];
  /** The encoding's classes (encoding.ts), each drawn as the figure draws it, and what they mean. */
  classes: { classes: readonly EncodingClass[]; label: string };
}

/** The size of one swatch, px. */
export const SWATCH = { width: 34, height: 18 } as const;

/** A + mark drawn in class c: its class name, colour and width, as encodeMark draws the figure's. */
export function plusIn(c: EncodingClass, at: string): Record<string, string | number> {
  return {
    class: `ks-ctrl ks-ctrl-after ${classNameOf(c)}`,
    transform: at,
    d: PLUS,
    stroke: c.colour,
    'stroke-width': c.mark,
  };
}

/**
 * The figure's key in one language: line styles, the paper's marks, what × and + in one place
 * mean, the Qᵢ labels, and the encoding's classes; one source for the legend panel and the saved
 * figures.
 */
export function legendEntries(strings: Messages['legend'] = en.legend): LegendData {
  const S = strings;
  const at = 'translate(17,9)';
  // The + of the middle class: the key's own entry for "control point after".
  const plus = plusIn(CLASSES[2]!, at);
  const cross = { class: 'ks-ctrl ks-ctrl-before', transform: at, d: CROSS };
  return {
    swatches: [
      { shapes: [['path', { class: 'ks-curve ks-curve-before', d: 'M2,9H32' }]], label: S.before },
      { shapes: [['path', { class: 'ks-curve ks-curve-after', d: 'M2,9H32' }]], label: S.after },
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
        label: S.qLabel,
      },
      { shapes: [['circle', { class: 'ks-knot-dot', cx: 17, cy: 9, r: 5 }]], label: S.knot },
      { shapes: [['circle', { class: 'ks-ghost', cx: 17, cy: 9, r: 5 }]], label: S.ghost },
    ],
    classes: { classes: CLASSES, label: S.influence },
  };
}
