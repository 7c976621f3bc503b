import { en, type Messages } from '../../i18n/index.ts';
import { influenceColour } from '../influence.ts';
import { CROSS, PLUS } from '../marks.ts';

/** One key entry: a single SVG shape drawn with the figure's own classes, and its words. */
export interface LegendSwatch {
  tag: 'path' | 'circle';
  /** The shape's attributes in a 34 × 16 box (class, geometry). */
  attrs: Readonly<Record<string, string | number>>;
  label: string;
}

/** One stop of the influence ramp: its value, its printed label and its colour. */
export interface LegendStop {
  value: number;
  label: string;
  colour: string;
}

/** What the figure's key says: the panel (legend.ts) and the exports (export/legendSvg.ts) draw this. */
export interface LegendData {
  swatches: LegendSwatch[];
  ramp: { stops: LegendStop[]; label: string };
}

/** The size of one swatch, px. */
export const SWATCH = { width: 34, height: 16 } as const;

/** The figure's key in one language: one source for the legend panel and the saved figures. */
export function legendEntries(strings: Messages['legend'] = en.legend): LegendData {
  const S = strings;
  const mark = (cls: string, d: string) => ({ class: cls, transform: 'translate(17,8)', d });
  const stops: [number, string][] = [
    [1e-4, '10⁻⁴'],
    [1e-3, '10⁻³'],
    [1e-2, '0.01'],
    [1e-1, '0.1'],
    [1, '≥ 1'],
  ];
  return {
    swatches: [
      { tag: 'path', attrs: { class: 'ks-curve ks-curve-before', d: 'M2,8H32' }, label: S.before },
      { tag: 'path', attrs: { class: 'ks-curve ks-curve-after', d: 'M2,8H32' }, label: S.after },
      { tag: 'path', attrs: mark('ks-ctrl ks-ctrl-before', CROSS), label: S.ctrlBefore },
      { tag: 'path', attrs: mark('ks-ctrl ks-ctrl-after', PLUS), label: S.ctrlAfter },
      { tag: 'circle', attrs: { class: 'ks-knot-dot', cx: 17, cy: 8, r: 5 }, label: S.knot },
      { tag: 'circle', attrs: { class: 'ks-ghost', cx: 17, cy: 8, r: 5 }, label: S.ghost },
    ],
    ramp: {
      stops: stops.map(([value, label]) => ({ value, label, colour: influenceColour(value) })),
      label: S.influence,
    },
  };
}
