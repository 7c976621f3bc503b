import type { STRINGS } from './findingsPanel.ts';

/** The findings panel's words in Japanese: the twin of `STRINGS` in findingsPanel.ts. */
export const STRINGS_JA: typeof STRINGS = {
  heading: '論文の結論（この曲線の数値で）',
  prompt: '節点をドラッグすると、論文の四つの結論をこの曲線の数値で示します。',
  // Lists of numbers keep the comma: numbers look the same in both languages.
  listSeparator: ', ',
  emptyList: '—',
  erratumLink: '正誤表を参照してください。',
};
