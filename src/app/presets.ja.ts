import type { STRINGS } from './presets.ts';

/** The presets' menu labels in Japanese: the twin of `STRINGS` in presets.ts (the paper's 図2, 図3). */
export const STRINGS_JA: typeof STRINGS = {
  fig2: '図2（開曲線、n = 12, k = 6）',
  fig3: '図3（閉曲線、n = 11, k = 6）',
  circle: '円（閉曲線、節点 8 個）',
  zigzag: 'ジグザグ（開曲線、節点 9 個）',
  'letter-s': '文字 S の筆跡（開曲線、節点 9 個）',
  'letter-d': '文字 D の輪郭（閉曲線、節点 10 個）',
  'wave-1000': '長い波（開曲線、節点 1,000 個）',
  'loop-10000': '大きな閉曲線（閉曲線、節点 10,000 個）',
};
