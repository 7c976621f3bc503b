import type { STRINGS } from './figure.ts';

/** The figure's labels in Japanese: the twin of `STRINGS` in figure.ts. */
export const STRINGS_JA: typeof STRINGS = {
  title: '一つの節点を移動する前（実線）と後（破線）の曲線',
  knot: (i, x, y) => `節点 P${i}、x ${x}、y ${y}`,
  knotRole: 'ドラッグできる節点',
  knotHelp:
    'ドラッグするか、矢印キーで動かします（Shift キーで 10 単位）。Enter キーで確定、Escape キーでリセットします。',
};
