import type { STRINGS } from './app.ts';

/** The widget's own messages in Japanese: the twin of `STRINGS` in app.ts. */
export const STRINGS_JA: typeof STRINGS = {
  copied: 'リンクをコピーしました。',
  copyThis: (href) => `このリンクをコピーしてください：${href}`,
};
