import { en, enPage, enShare, type Messages, type PageMessages, type ShareMessages } from './en.ts';
import { provideLang } from './index.ts';
import { ja, jaPage, jaShare } from './ja.ts';
import type { Lang } from './lang.ts';
import { enParts } from './parts/en.ts';
import { jaParts } from './parts/ja.ts';
import { enTeach, type TeachMessages } from './teach/en.ts';
import { jaTeach } from './teach/ja.ts';

// Every language at once, for what ships them together: the teaching page, the CLI, the tests.
// The element imports index.ts alone and fetches Japanese when a widget asks for it.
export * from './index.ts';
export { ERRATA_JA, ja, jaPage, jaShare } from './ja.ts';
export { enParts } from './parts/en.ts';
export { jaParts } from './parts/ja.ts';
export { enTeach } from './teach/en.ts';
export { jaTeach } from './teach/ja.ts';

/** Both catalogues, by language (the i18n test walks them side by side). */
export const CATALOGUES: Readonly<Record<Lang, Messages>> = { en, ja };

/** The share dialog's words, by language (kept apart from the widget's catalogues: page only). */
export const SHARE_CATALOGUES: Readonly<Record<Lang, ShareMessages>> = { en: enShare, ja: jaShare };

/** The teaching page's own words, by language (page only, as the share dialog's). */
export const PAGE_CATALOGUES: Readonly<Record<Lang, PageMessages>> = { en: enPage, ja: jaPage };

/** The teaching parts' words (why, influence, decay, exercises), by language. */
export const TEACH_CATALOGUES: Readonly<Record<Lang, TeachMessages>> = { en: enTeach, ja: jaTeach };

/** Makes every language of this bundle speak at once (messages(lang) without loadLang). */
export function provideAllLangs(): void {
  provideLang('en', en, { teach: enTeach, parts: enParts });
  provideLang('ja', ja, { teach: jaTeach, parts: jaParts });
}
