// 共有ダイアログの問題作成（src/view/share/authoring.ts）の文。遅延読み込みの部分だけが持つ。
import { subscript } from '../en.ts';
import type { AuthorMessages } from './en.ts';

/** 問題作成の文（日本語）。 */
export const jaAuthor: AuthorMessages = {
  intro:
    '問題は、いま図に示されている図形と移動について尋ねます。次の問題は、このダイアログを閉じて節点を動かしてから戻って作ります。前の問題と同じ移動の問題は追加できません。前の問題の答え合わせがその答えを見せてしまうからです。',
  current: (curve, count, k, dx, dy) =>
    `いまの図：節点 ${count} 個の${curve === 'open' ? '開いた' : '閉じた'}曲線、節点 P${subscript(k)} を (${dx}, ${dy}) 動かしています。`,
  noMove: 'まず節点を一つ動かしてください。問題は図に示された移動について尋ねます。',
  controlMode:
    '問題は節点の移動について尋ねます。図を制御点の移動から節点の移動に切り替えて、節点を動かしてください。',
  setTitle: '問題集の題名',
  defaultTitle: '私の問題',
  mastery: '合格点（パーセント、省略可。成績簿のため）',
  kind: '問題の種類',
  kinds: {
    where: 'Qₖ₊₁ の行き先（推測をドラッグ）',
    sign: 'mₖ₊₂ の符号',
    segment: 'Dᵢ が 4 % を下回る最初のセグメント',
    distance: 'Qₖ の移動量（|ΔP| の何倍か）',
    degree: '最も局所的（または最も非局所的）な次数（2・3・5）',
    spacing: '弦長パラメータで比 −0.268 は保たれるか',
  },
  shortKinds: {
    where: 'Qₖ₊₁ の行き先',
    sign: 'mₖ₊₂ の符号',
    segment: '4 % を下回る最初のセグメント',
    distance: '|ΔQₖ| / |ΔP|',
    degree: '最も局所的な次数',
    spacing: '弦長パラメータでの比',
  },
  words: '問題の上に出す先生の言葉（省略可）',
  add: '問題を追加',
  added: (n) => `問題 ${n} を追加しました。`,
  sameMove: (n, j) =>
    `追加しませんでした。問題 ${j} が同じ移動について尋ねているので、その答え合わせが問題 ${n} の答えを見せてしまいます。ダイアログを閉じて節点を別の所へ動かしてから追加してください。`,
  refused: (why) => `追加しませんでした。${why}`,
  list: '問題（生徒が解く順）',
  empty: 'まだ問題がありません。',
  summary: (kind, curve, count, k, dx, dy) =>
    `${kind}：節点 ${count} 個の${curve === 'open' ? '開いた' : '閉じた'}曲線、P${subscript(k)} を (${dx}, ${dy}) 移動`,
  up: '上へ',
  down: '下へ',
  remove: '削除',
  upHelp: (i) => `問題 ${i} を上へ`,
  downHelp: (i) => `問題 ${i} を下へ`,
  removeHelp: (i) => `問題 ${i} を削除`,
  moved: (i, to) => `問題 ${i} は問題 ${to} になりました。`,
  removed: (i) => `問題 ${i} を削除しました。`,
  preview: '生徒として試す',
  previewTitle: '生徒が解く問題集',
  copyAs: '問題集をコピー・保存',
  link: 'このページへのリンク（問題集を実行）',
  element: '要素のコード',
  iframe: 'iframe のコード',
  none: 'まず問題を追加してください。',
  json: 'JSON ファイルを保存',
  scorm: 'SCORM パッケージを保存',
  saved: (name) => `${name} を保存しました。`,
  building: 'SCORM パッケージを作っています…',
  needsBuild:
    'SCORM パッケージには、このサイトの embed.html を一つのファイルとして入れます。それがあるのはビルドしたサイトだけです。npm run build を実行し、ビルドしたページを開いてください。',
  scormFailed: (why) => `SCORM パッケージを作れませんでした（${why}）。`,
};
