import type { STRINGS } from './plainState.ts';

const curveName = (curve: 'open' | 'closed') => (curve === 'open' ? '開曲線' : '閉曲線');

/** The validation sentences in Japanese: the twin of `STRINGS` in plainState.ts. */
export const STRINGS_JA: typeof STRINGS = {
  notObject: '状態はオブジェクト {curve, knots, k, d} で指定してください。',
  unknownKey: (key) => `状態に不明なキー「${key}」があります（使えるキー：curve, knots, k, d）。`,
  badCurve: 'curve は "open" か "closed" で指定してください。',
  knotsArray: 'knots は [x, y] の組の配列で指定してください。',
  odd: (count) => `knots の数の個数が ${count} 個で奇数のため、点の組になりません。`,
  tooMany: (count, max) => `節点が多すぎます：${count} 個（上限は ${max} 個）。`,
  tooFew: (curve, min, count) =>
    `${curveName(curve)}には少なくとも ${min} 個の節点が必要です（指定は ${count} 個）。`,
  badKnot: (j) => `節点 ${j} は2つの有限な数 [x, y] で指定してください。`,
  badK: (lo, hi) => `k は null か、この曲線では ${lo} から ${hi} までの整数で指定してください。`,
  badD: 'd は2つの有限な数 [dx, dy] で指定してください。',
  dNeedsK: 'd（移動量）を指定するには k（移動節点）も必要です。',
};
