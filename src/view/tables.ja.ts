import type { Model } from '../app/model.ts';
import type { STRINGS } from './tables.ts';

// No-break spaces keep "k = 6" on one line: Japanese text may otherwise break anywhere.
const setting = (m: Model) =>
  `（${m.curve === 'open' ? '開曲線' : '閉曲線'}、n\u00a0=\u00a0${m.n}, k\u00a0=\u00a0${m.k}）`;

/** The tables' words in Japanese: the twin of `STRINGS` in tables.ts (the paper's 表1, 表2). */
export const STRINGS_JA: typeof STRINGS = {
  caption1: (m) => `表1 — ΔQᵢ = mᵢ ΔPₖ${setting(m)}`,
  caption2: (m) => `表2 — 曲線セグメントの相違量 Dᵢ${setting(m)}`,
  empty: '節点をドラッグする（または Tab キーで節点を選んで矢印キーを押す）と、表に値が入ります。',
  head1: ['i', '厳密値 mᵢ', '印刷値', '論文の式', '実測値'],
  head2: ['i', '厳密値 Dᵢ', '印刷値', '論文の式', '実測値'],
  more: (count, bound) => `… ほか ${count} 行（いずれも ${bound} 未満）`,
  differs: (printed, exact, formula, slip, rounded = '—', sqrt3 = false) =>
    slip
      ? `印刷値 ${printed}、厳密値 ${exact}。論文自身の式では ${formula ?? '—'}（四捨五入で ${rounded}）となり、印刷値はこの式からは出てきません${sqrt3 ? '（1.7321 は √3 そのものを丸めた値です）' : ''}。`
      : `印刷値 ${printed}、厳密値 ${exact}。論文は表の値を近似的な閉じた式（前進消去後の対角項を第4行以降 2 + √3 とみなしたもの）から計算しており、その式では ${formula ?? '—'} となります。`,
  noPaper: 'この節点数では、論文に式がありません。',
};
