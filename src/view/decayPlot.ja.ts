import type { STRINGS } from './decayPlot.ts';

const curveName = (curve: 'open' | 'closed') => (curve === 'open' ? '開曲線' : '閉曲線');

/** The decay plot's words in Japanese: the twin of `STRINGS` in decayPlot.ts. */
export const STRINGS_JA: typeof STRINGS = {
  xTitle: '制御点 i',
  yTitle: '|mᵢ|',
  exact: '厳密値 mᵢ（▲ > 0、▼ < 0）',
  measured: '実測値',
  reference: '√3 (2−√3)',
  referenceExp: '|i−k|',
  paper: '論文の式',
  k: (k) => `k = ${k}`,
  curve: (curve, n, k) => `${curveName(curve)}、n = ${n}, k = ${k}`,
  cyclic: '|i−k| は閉曲線を一周する向きに数えています',
  window: (a, b, n) => `i = ${a} … ${b}（全体は 0 … ${n}）`,
  clipped: (count, lo) => `${lo} 未満の ${count} 個の値は下端に描いています`,
  empty: '節点を動かすと、係数 mᵢ が表示されます。',
  head: (curve, n, k) => `${curveName(curve)}、n = ${n}, k = ${k}`,
  aria: (head, k, mk, near, ratio, flips) =>
    `対数目盛で表した係数 |m_i|（${head}）：m_${k} = ${mk}` +
    (near.length ? `、その隣は ${near.join(', ')} …` : '') +
    (ratio ? `、一つ離れるごとに約 ${ratio} 倍` : '') +
    (flips ? 'で、符号は交互に変わります。' : '。'),
};
