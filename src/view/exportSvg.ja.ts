import type { AppState } from '../app/state.ts';
import type { STRINGS } from './exportSvg.ts';

/** The exported SVG's title and description in Japanese. */
export const STRINGS_JA: typeof STRINGS = {
  title: (s: AppState, n: number) =>
    `knotshift — ${s.curve === 'open' ? '開曲線' : '閉曲線'}, n = ${n}` +
    (s.k === null ? '' : `, 節点 P${s.k} を (${s.d[0]}, ${s.d[1]}) 移動`),
  desc: (link: string) =>
    'ユニフォームな 3 次 B スプライン：節点を一つ動かす前（実線）と後（破線）、制御点は移動前 ×、移動後 +' +
    `（山崎・相澤, 1987）。状態の knotshift リンク: #${link}`,
};
