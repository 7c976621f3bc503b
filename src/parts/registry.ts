import {
  type Lang,
  loadParts,
  loadTeach,
  type PartMessages,
  stringsHere,
  type TeachMessages,
} from '../i18n/index.ts';
import { createFigurePart } from './figure/part.ts';
import { andThen, lazy } from './lazy.ts';
import type { PartDef, PartFactory } from './part.ts';
import { createToolbarPart, loadExportMenu } from './toolbar/part.ts';

/**
 * A part in a chunk of its own, built in the widget's language: its code and its strings
 * (`strings`: the widget parts' or the teaching parts' catalogue) are fetched together, once.
 */
const withStrings = <S>(
  kind: 'parts' | 'teach',
  strings: (lang: Lang) => S | Promise<S>,
  fetch: () => Promise<(strings: S) => PartFactory>,
): Pick<PartDef, 'load' | 'here'> => {
  const get = lazy(fetch);
  return {
    load: (lang: Lang) => {
      const make = get();
      const words = strings(lang);
      return andThen(make, (m) => andThen(words, m));
    },
    here: (lang: Lang) => get.here() && stringsHere(kind, lang),
  };
};
const widgetPart = (fetch: () => Promise<(P: PartMessages) => PartFactory>) =>
  withStrings('parts', loadParts, fetch);
const teaching = (fetch: () => Promise<(T: TeachMessages) => PartFactory>) =>
  withStrings('teach', loadTeach, fetch);

/**
 * Every part of the widget, in the order they are built, rendered and drawn into the figure.
 * The figure comes first (the others may draw in it), its toolbar next. Adding a part is its
 * folder and one line here.
 */
export const PARTS: readonly PartDef[] = [
  {
    id: 'figure',
    panels: ['figure'],
    byDefault: true,
    firstScreen: true,
    load: () => createFigurePart,
  },
  {
    id: 'toolbar',
    panels: [],
    needsFigure: true,
    firstScreen: true,
    load: () => createToolbarPart,
  },
  {
    id: 'tables',
    panels: ['table1', 'table2'],
    byDefault: true,
    ...widgetPart(() => import('./tables/part.ts').then((m) => m.createTablesPart)),
  },
  {
    id: 'decay',
    panels: ['decay'],
    byDefault: true,
    ...widgetPart(() => import('./decay/part.ts').then((m) => m.createDecayPart)),
  },
  {
    id: 'differences',
    panels: ['differences'],
    byDefault: true,
    ...widgetPart(() => import('./differences/part.ts').then((m) => m.createDifferencesPart)),
  },
  {
    id: 'findings',
    panels: ['findings'],
    byDefault: true,
    ...widgetPart(() => import('./findings/part.ts').then((m) => m.createFindingsPart)),
  },
  {
    id: 'errata',
    panels: ['errata'],
    byDefault: true,
    ...widgetPart(() => import('./errata/part.ts').then((m) => m.createErrataPart)),
  },
  // The exercises first of the teaching parts: nearest the figure they are answered on.
  {
    id: 'exercise',
    panels: ['exercise'],
    later: true,
    ...teaching(() => import('./exercise/index.ts').then((m) => m.make)),
  },
  {
    id: 'why',
    panels: ['why'],
    later: true,
    ...teaching(() => import('./why/index.ts').then((m) => m.make)),
  },
  {
    id: 'influence',
    panels: ['influence'],
    later: true,
    ...teaching(() => import('./influence/index.ts').then((m) => m.make)),
  },
  // Beyond the paper (issue 27): its own chunk, with knotshift/spline/degrees inside.
  {
    id: 'degrees',
    panels: ['degrees'],
    later: true,
    ...teaching(() => import('./degrees/index.ts').then((m) => m.make)),
  },
  {
    id: 'magnify',
    panels: ['magnify'],
    needsFigure: true,
    later: true,
    ...teaching(() => import('./magnify/index.ts').then((m) => m.make)),
  },
];

/** Every id a host may name in `panels=`, in the list's order. */
export const PANEL_IDS: readonly string[] = PARTS.flatMap((p) => p.panels);

/** The panels shown when a host names none: the figure, the tables, the plots, findings, errata. */
export const DEFAULT_PANELS: readonly string[] = PARTS.filter((p) => p.byDefault).flatMap(
  (p) => p.panels,
);

/** Fetches every part's chunk and strings in `lang` now, so later mountings build at once. */
export function preloadParts(lang: Lang): Promise<unknown> {
  return Promise.all([...PARTS.map((p) => p.load(lang)), loadExportMenu()]);
}
