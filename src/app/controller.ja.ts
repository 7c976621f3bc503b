import type { STRINGS } from './controller.ts';

const curveName = (curve: 'open' | 'closed') => (curve === 'open' ? '開曲線' : '閉曲線');

/** The controller's messages in Japanese: the twin of `STRINGS` in controller.ts. */
export const STRINGS_JA: typeof STRINGS = {
  // The library's SplineError stays English (it is a library); the person gets a Japanese sentence.
  invalid: (detail) => `この状態は表示できません（${detail}）。`,
  unknownPreset: (id) => `例題「${id}」はありません。`,
  closedNeeds: (min) =>
    `閉曲線には少なくとも ${min} 個の節点が必要です。先に節点を追加してください。`,
  countRange: (min, max) => `節点数は ${min} から ${max} までの整数で指定してください。`,
  atMost: (max) => `節点は ${max} 個までです。`,
  added: (k) => `節点 ${k} を追加しました。`,
  addedOnSegment: (k, segment) => `曲線セグメント ${segment} 上に節点 ${k} を追加しました。`,
  selectFirst: '先に節点を選択してください（クリックするか、Tab キーで移動します）。',
  cannotRemove: (curve, min) =>
    `${curveName(curve)}には少なくとも ${min} 個の節点が必要なので、これ以上削除できません。`,
  removed: (k) => `節点 ${k} を削除しました。`,
};
