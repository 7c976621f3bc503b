import type { STRINGS } from './controls.ts';

/** The toolbar's words in Japanese: the twin of `STRINGS` in controls.ts (short button labels). */
export const STRINGS_JA: typeof STRINGS = {
  toolbar: '図の操作',
  example: '例題',
  custom: '編集した曲線',
  curve: '曲線',
  open: '開曲線',
  closed: '閉曲線',
  knots: '節点数',
  add: '節点を追加',
  addStart: '先頭に追加',
  addStartHelp: '開曲線の最初の節点の前に節点を追加します。',
  addEnd: '末尾に追加',
  addEndHelp: '開曲線の最後の節点の後に節点を追加します。',
  addHelp:
    '選択した節点の次の曲線セグメント上に節点を追加します（曲線をダブルクリックすると、その位置に追加します）。',
  remove: '節点を削除',
  removeHelp: (k) => (k === null ? '先に節点を選択してください。' : `節点 P${k} を削除します。`),
  commit: '確定',
  commitHelp: '移動後の曲線を新しい「移動前」にします（節点上で Enter キー）。',
  reset: 'リセット',
  resetHelp: '「移動前」に戻します（節点上で Escape キー）。',
  undo: '元に戻す',
  redo: 'やり直し',
  copy: 'リンクをコピー',
  arrows: 'ΔQ の矢印',
};
