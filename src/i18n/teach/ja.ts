// The teaching parts' strings in Japanese (keys: ./en.ts). One block per part, as there.
import type { TeachMessages } from './en.ts';

type T = TeachMessages;

const why: T['why'] = {
  title: 'なぜ √3 と 2 − √3 なのか',
};

// ----------------------------------------------------------------------------------------------

const influence: T['influence'] = {
  title: '影響行列',
};

// ----------------------------------------------------------------------------------------------

const decay: T['decay'] = {
  magnify: '変化を拡大する',
  factor: (m: number) => `×${m}`,
  percent: (value: string) => `${value} %`,
  badge: (m: number) => `変化 ×${m}`,
  note: (m: number) =>
    m === 1
      ? '各セグメントの数字は、そのセグメントの最大の動き Dᵢ を、この移動での最大値に対する百分率で示したものです。図は実寸です。'
      : `移動後の曲線と制御点（緑の線）は、変化を${m}倍に拡大して描いています。節点は元の位置のままで、数値はすべて真の値です。`,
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
