import { en, type Messages } from './en.ts';
import { ja } from './ja.ts';
import type { Lang } from './lang.ts';

export { en, type Messages, type Setting } from './en.ts';
export { ERRATA_JA, type ErratumTextJa, ja } from './ja.ts';
export { joinSentences, type Lang, langOf, sentenceGap } from './lang.ts';

/** Both catalogues, by language (the i18n test walks them side by side). */
export const CATALOGUES: Readonly<Record<Lang, Messages>> = { en, ja };

/** The widget's strings in `lang`. */
export function messages(lang: Lang): Messages {
  return CATALOGUES[lang];
}
