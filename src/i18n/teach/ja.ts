// The teaching parts' strings in Japanese (keys: ./en.ts). One block per part, as there.
import { subscript } from '../en.ts';
import type { TeachMessages } from './en.ts';

type T = TeachMessages;

const why: T['why'] = {
  title: 'なぜ √3 と 2 − √3 なのか',
};

// ----------------------------------------------------------------------------------------------

const influence: T['influence'] = {
  title: '影響行列',
  intro:
    '行 k は節点 Pₖ の単位移動、列 i は制御点 Qᵢ で、各セルはいま表示している曲線の係数 mᵢ（ΔQᵢ = mᵢ ΔPₖ）です。行をクリックまたはタップするとその節点を選択します。行列にフォーカスがあるときは ↑ と ↓ で行を移り、Home と End で最初と最後の行に移ります。',
  mapLabel: (curve: 'open' | 'closed', knots: number) =>
    `${curve === 'open' ? '開曲線' : '閉曲線'}（節点 ${knots} 個）の影響行列。行が節点、列が制御点`,
  row: (k: number, moved: boolean, selected: boolean) =>
    `行 P${subscript(k)}${moved ? '（移動した節点）' : ''}${selected ? '（選択中）' : ''}`,
  full: (cells: number, smallest: string) =>
    `${cells} 個のセルのどれも 0 ではありません（|mᵢ| の最小は ${smallest}）。逆行列は密で、どの節点もすべての制御点を動かします。`,
  zeros: (zeros: number, cells: number) =>
    `${cells} 個のセルのうち ${zeros} 個は倍精度で 0 です（節点から遠すぎて表せません）。`,
  band: (k: number, ratio: string, r: string) =>
    `行 P${subscript(k)} では対角から 1 つ離れるごとに m が ${ratio} 倍になります（r = √3 − 2 = ${r}）。指数的に減衰する帯です。`,
  endsOpen: (
    first: [number, string] | null,
    last: [number, string] | null,
    k: number,
    mk: string,
  ) => {
    const own = (e: [number, string]) =>
      `P${subscript(e[0])} は自分の Q${subscript(e[0])} を ${e[1]} 倍動かし`;
    const ends = [first, last].filter((e): e is [number, string] => e !== null);
    return ends.length === 0
      ? '端の行は表示範囲の外にあります。'
      : `端では行が異なります。${ends.map(own).join('、')}ます（行 P${subscript(k)} では m${subscript(k)} = ${mk}）。`;
  },
  endsClosed: (mk: string) =>
    `閉曲線には端がありません。各行は上の行を 1 列ずらしたもので、ループを一周します（対角は mₖ = ${mk}）。`,
  window: (r0: number, r1: number, c0: number, c1: number, knots: number) =>
    `長い曲線（節点 ${knots} 個）なので、選択した節点のまわりの行 P${subscript(r0)} … P${subscript(r1)} と列 Q${subscript(c0)} … Q${subscript(c1)} を表示しています。`,
  legend: 'mᵢ は青が正、赤が負。色が濃いほど |mᵢ| が大きい（対数目盛、10⁻⁶ … √3）',
  live: (k: number, cells: string, more: number) =>
    `行 P${subscript(k)}。${cells}${more > 0 ? `。ほかに ${more} 個のセルがあり、どれもより小さい値です` : ''}。`,
  separator: '、',
  none: '節点が選択されていません。行をクリックまたはタップすると、その係数をここに表示します。',
};

// ----------------------------------------------------------------------------------------------

const decay: T['decay'] = {
  magnify: '変化を拡大する',
};

// ----------------------------------------------------------------------------------------------

const exercise: T['exercise'] = {
  title: '予想してから確かめる',
};

// ----------------------------------------------------------------------------------------------

const link: T['link'] = {
  badStep: (text: string, max: number) =>
    `「step=${text}」は段階の番号ではありません。1から${max}までの整数を指定してください。`,
  badExercise: (text: string, known: string) =>
    `演習セット「${text}」はありません。あるのは ${known} です。`,
  twice: (key: string) => `リンクに「${key}」が2回あります。`,
};

/** Every string of the teaching parts, in Japanese. */
export const jaTeach: TeachMessages = { why, influence, decay, exercise, link };
