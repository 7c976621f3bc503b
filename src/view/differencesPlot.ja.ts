import type { STRINGS } from './differencesPlot.ts';

const curveName = (curve: 'open' | 'closed') => (curve === 'open' ? '開曲線' : '閉曲線');

/** The differences plot's words in Japanese: the twin of `STRINGS` in differencesPlot.ts. */
export const STRINGS_JA: typeof STRINGS = {
  xTitle: '曲線セグメント i',
  yTitle: 'Dᵢ',
  exact: '厳密値 Dᵢ',
  adjacent: '節点 k に接する',
  over: 'Dᵢ > 1（行き過ぎ）',
  measured: '実測値',
  fourPercent: '4%',
  one: '100%',
  knot: (k) => `節点 ${k}`,
  curve: (curve, n, k) => `${curveName(curve)}、n = ${n}, k = ${k}`,
  window: (a, b, first, last) => `曲線セグメント i = ${a} … ${b}（全体は ${first} … ${last}）`,
  clipped: (count, lo) => `${lo} 未満の ${count} 個の値は下端に描いています`,
  overNote: (list) => `節点より大きく動くもの：${list}`,
  overItem: (i, d) => `セグメント ${i}（D = ${d}）`,
  empty: '節点を動かすと、曲線セグメントの相違量 Dᵢ が表示されます。',
  head: (curve, n, k) => `${curveName(curve)}、n = ${n}, k = ${k}`,
  aria: (head, adjacent, k, then, away) =>
    `対数目盛で表した曲線セグメントの相違量 D_i（${head}）：節点 ${k} の両側は ${adjacent.join(' と ')}` +
    (then.length ? `、続いて ${then.join(', ')} …` : '') +
    (away ? `。${away} セグメント離れると 4% 未満です。` : '。'),
  ariaOver: (aria, note) => `${aria}${note}。`,
};
