import { en, type Messages } from './en.ts';
import type { Lang } from './lang.ts';
import type { PartMessages } from './parts/en.ts';
import type { TeachMessages } from './teach/en.ts';

export {
  en,
  enPage,
  enShare,
  type Messages,
  type PageMessages,
  type Setting,
  type ShareMessages,
} from './en.ts';
export type { ErratumTextJa } from './ja.ts';
export { joinSentences, type Lang, langOf, sentenceGap } from './lang.ts';
export type { PartMessages } from './parts/en.ts';
export type { TeachMessages } from './teach/en.ts';

// English is in every bundle; Japanese is a chunk of its own, fetched the first time a widget
// speaks it (loadLang). The strings of the parts in chunks come with the first such part a
// widget shows (loadParts, loadTeach), in either language. A bundle that carries them all (the teaching page)
// hands them over with provideLang, and nothing is fetched.
const widget: Partial<Record<Lang, Messages>> = { en };
const teach: Partial<Record<Lang, TeachMessages>> = {};
const parts: Partial<Record<Lang, PartMessages>> = {};
const pending: Partial<Record<string, Promise<unknown>>> = {};

/** Fetches once; a failed fetch is forgotten, so a later mount tries again. */
function once<T>(key: string, fetch: () => Promise<T>): Promise<T> {
  const p = (pending[key] as Promise<T> | undefined) ?? fetch();
  pending[key] = p;
  p.catch(() => delete pending[key]);
  return p;
}

/** The widget's strings in `lang`: English until that language has loaded (loadLang). */
export function messages(lang: Lang): Messages {
  return widget[lang] ?? en;
}

/** Hands over catalogues that a bundle already carries. */
export function provideLang(
  lang: Lang,
  messages: Messages,
  more?: { teach: TeachMessages; parts: PartMessages },
): void {
  widget[lang] = messages;
  if (more) {
    teach[lang] = more.teach;
    parts[lang] = more.parts;
  }
}

/** Fetches `lang`'s widget strings once: null when messages(lang) speaks it already. */
export function loadLang(lang: Lang): Promise<void> | null {
  if (widget[lang]) return null;
  return once(`widget-${lang}`, () => import('./ja.ts')).then((m) => {
    widget[lang] = m.ja;
  });
}

/** Whether `lang`'s strings of `kind` are here (loadTeach or loadParts returns them at once); fetches nothing. */
export function stringsHere(kind: 'teach' | 'parts', lang: Lang): boolean {
  return (kind === 'teach' ? teach : parts)[lang] !== undefined;
}

/** The teaching parts' strings in `lang`: at once when here, else fetched once. */
export function loadTeach(lang: Lang): TeachMessages | Promise<TeachMessages> {
  const here = teach[lang];
  if (here) return here;
  return once(`teach-${lang}`, () =>
    lang === 'ja'
      ? import('./teach/ja.ts').then((m) => m.jaTeach)
      : import('./teach/en.ts').then((m) => m.enTeach),
  ).then((t) => {
    teach[lang] = t;
    return t;
  });
}

/** The strings of the parts in chunks (tables, plots, panels, export) in `lang`: at once when here, else fetched once. */
export function loadParts(lang: Lang): PartMessages | Promise<PartMessages> {
  const here = parts[lang];
  if (here) return here;
  return once(`parts-${lang}`, () =>
    lang === 'ja'
      ? import('./parts/ja.ts').then((m) => m.jaParts)
      : import('./parts/en.ts').then((m) => m.enParts),
  ).then((p) => {
    parts[lang] = p;
    return p;
  });
}
