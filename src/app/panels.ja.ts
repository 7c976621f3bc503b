import type { STRINGS } from './panels.ts';

/** The `panels=` error sentences in Japanese: the twin of `STRINGS` in panels.ts. */
export const STRINGS_JA: typeof STRINGS = {
  none: (known) => `panels には ${known} のうち少なくとも1つを指定してください。`,
  unknown: (name, known) => `パネル「${name}」はありません（使えるパネル：${known}）。`,
};
