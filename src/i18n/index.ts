import { en, enPage, enShare, type Messages, type PageMessages, type ShareMessages } from './en.ts';
import { ja, jaPage, jaShare } from './ja.ts';
import type { Lang } from './lang.ts';
import { enTeach, type TeachMessages } from './teach/en.ts';
import { jaTeach } from './teach/ja.ts';

export {
  en,
  enPage,
  enShare,
  type Messages,
  type PageMessages,
  type Setting,
  type ShareMessages,
} from './en.ts';
export { ERRATA_JA, type ErratumTextJa, ja, jaPage, jaShare } from './ja.ts';
export { joinSentences, type Lang, langOf, sentenceGap } from './lang.ts';
export { enTeach, type TeachMessages } from './teach/en.ts';
export { jaTeach } from './teach/ja.ts';

/** Both catalogues, by language (the i18n test walks them side by side). */
export const CATALOGUES: Readonly<Record<Lang, Messages>> = { en, ja };

/** The widget's strings in `lang`. */
export function messages(lang: Lang): Messages {
  return CATALOGUES[lang];
}

/** The share dialog's words, by language (kept apart from the widget's catalogues: page only). */
export const SHARE_CATALOGUES: Readonly<Record<Lang, ShareMessages>> = { en: enShare, ja: jaShare };

/** The teaching page's own words, by language (page only, as the share dialog's). */
export const PAGE_CATALOGUES: Readonly<Record<Lang, PageMessages>> = { en: enPage, ja: jaPage };

/** The teaching parts' words (issue 12: why, influence, decay, exercises), by language: page only. */
export const TEACH_CATALOGUES: Readonly<Record<Lang, TeachMessages>> = { en: enTeach, ja: jaTeach };
