// The share dialog's place for the authoring view, before its chunk loads: its heading and the
// button that loads it. Apart from en.ts and ja.ts (which the element and embed.html carry) and
// from the view's own words (in its chunk): only the teaching page's share dialog imports these.
import type { Lang } from '../lang.ts';

/** The authoring view's heading and button, and what is said if its chunk fails to load. */
export interface AuthorOpenMessages {
  heading: string;
  open: string;
  failed: string;
}

/** Those words, by language. */
export const AUTHOR_OPEN: Readonly<Record<Lang, AuthorOpenMessages>> = {
  en: {
    heading: 'Questions of your own',
    open: 'Make a question from this figure',
    failed: 'The question maker could not be loaded: reload the page and try again.',
  },
  ja: {
    heading: '自分の問題',
    open: 'この図から問題を作る',
    failed: '問題作成を読み込めませんでした。ページを再読み込みして、もう一度試してください。',
  },
};
