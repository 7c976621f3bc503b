import type { STRINGS } from './page.ts';

/** The teaching page's own strings in Japanese: the twin of `STRINGS` in page.ts. */
export const STRINGS_JA: typeof STRINGS = {
  title: 'knotshift — ユニフォームな3次式Bスプラインの節点を一つ動かす',
  intro:
    'ユニフォームな3次式Bスプラインの節点を一つ動かして、すべての制御点がどう変わるかを見てみましょう（山崎・相澤、1987）。移動した節点に対応する制御点はほぼ √3 倍動き、一つ離れるごとに変動はほぼ −(2 − √3) ≈ −1/4 倍になります。',
  languages: '言語',
  fallback: (error) => `このリンクは読み込めませんでした：${error}代わりに図2を表示します。`,
  fallbackSaved: (error) =>
    `このリンクは読み込めませんでした：${error}代わりに前回の図を表示します。`,
  restored:
    'このブラウザに保存された前回の図です。最初からやり直すには「例題」で図2を選んでください。',
  unchanged: (error) => `このリンクは読み込めませんでした：${error}図はそのままです。`,
};
