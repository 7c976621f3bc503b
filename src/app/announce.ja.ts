import type { STRINGS } from './announce.ts';

/** The announcements in Japanese: the twin of `STRINGS` in announce.ts. */
export const STRINGS_JA: typeof STRINGS = {
  none: 'まだ移動していません。節点をドラッグするか、Tab キーで節点を選んで矢印キーを押してください。',
  zero: (k) => `節点 ${k} を選択中です。まだ移動していません。`,
  moved: (k, dist, qdist, ratio, nearSqrt3) =>
    `節点 ${k} が ${dist} 単位移動し、対応する制御点は ${qdist} 単位、${nearSqrt3 ? `ほぼ √3 倍（${ratio}）` : `${ratio} 倍`}移動しました。`,
  neighbours: (list, ratio) => `隣の制御点：${list}。一つ離れるごとに約 ${ratio} 倍になります。`,
  far: (seg, d) =>
    `三つ目の曲線セグメント（セグメント ${seg}）では、曲線の移動量は最大でもその ${d} です。`,
};
