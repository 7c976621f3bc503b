import type { LinkStrings } from './hash.ts';

const curveName = (curve: 'open' | 'closed') => (curve === 'open' ? '開曲線' : '閉曲線');

/** The link's error sentences in Japanese: the twin of `STRINGS` in hash.ts (keys stay as typed). */
export const STRINGS_JA: LinkStrings = {
  tooLong: (length, max) => `リンクが長すぎます（${length} 文字。上限は ${max} 文字です）。`,
  badEscape: (part) => `リンクの「${part}」に不正な %-エスケープがあります。`,
  unknownKey: (key, known) => `リンクに不明なキー「${key}」があります（使えるキー：${known}）。`,
  twice: (key) => `リンクにキー「${key}」が2回出てきます。`,
  presetAndKnots:
    'リンクには preset= か、curve= と knots= の組か、どちらか一方だけを書いてください。',
  unknownPreset: (name, known) => `例題「${name}」はありません（使える例題：${known}）。`,
  badCurve: (curve) => `curve は "open" か "closed" で指定してください（指定値は "${curve}"）。`,
  noKnots: 'リンクに節点がありません（knots=x,y;x,y;…）。',
  tooMany: (count, max) => `節点が多すぎます：${count} 個（上限は ${max} 個）。`,
  tooFew: (curve, min, count) =>
    `${curveName(curve)}には少なくとも ${min} 個の節点が必要です（リンクには ${count} 個）。`,
  knot: (j) => `節点 ${j}`,
  notPair: (what, text) =>
    `${what} は "x,y" の形の2つの数で指定してください（指定値は "${text}"）。`,
  notFinite: (what, text) =>
    `${what} は "x,y" の形の2つの有限な数で指定してください（指定値は "${text}"）。`,
  badK: (lo, hi, text) =>
    `k はこの曲線では ${lo} から ${hi} までの整数で指定してください（指定値は "${text}"）。`,
  dNeedsK: 'd（移動量）を指定するには k（移動節点）も必要です。',
  unsolvable: (detail: string) => `この曲線は描けません（${detail}）。`,
};
