import type { STRINGS } from './legend.ts';

/** The legend's words in Japanese: the twin of `STRINGS` in legend.ts. */
export const STRINGS_JA: typeof STRINGS = {
  before: '移動前の曲線',
  after: '移動後の曲線',
  ctrlBefore: '移動前の制御点',
  ctrlAfter: '移動後の制御点',
  knot: '節点（ドラッグできます）',
  ghost: '移動節点の元の位置、ΔP',
  influence: 'ΔP の単位量あたりの移動量：制御点（+）は |mᵢ|、曲線セグメント（帯）は Dᵢ',
};
