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
};

// ----------------------------------------------------------------------------------------------

const decay: T['decay'] = {
  magnify: '変化を拡大する',
};

// ----------------------------------------------------------------------------------------------

const exercise: T['exercise'] = {
  title: '予想してから確かめる',
  intro:
    '理解を確かめましょう。ページが移動を用意し、その結果を隠します。予想してから、答えを図の上で確かめてください。得点はこのページの中だけにあり、どこにも送られず保存もされません。',
  setLabel: '演習セット',
  sets: { basics: '基本（開曲線）', closed: '閉曲線' },
  start: '演習を始める',
  leave: '演習をやめる',
  again: '最初から',
  progress: (set, i, total) => `${set}　全${total}問中の第${i}問`,
  move: (curve, n, k, dx, dy) =>
    `${curve === 'open' ? '開曲線' : '閉曲線'}、n = ${n}。節点 P${subscript(k)} を ΔP = (${dx}, ${dy}) だけ動かします。確かめるまで、移動後の曲線と表とグラフは隠してあります。`,
  ask: {
    where: (i) =>
      `制御点 Q${subscript(i)} はどこへ動くでしょうか。図の上の輪を予想の位置までドラッグするか、輪にフォーカスして矢印キーで動かしてください（Shift で10倍）。Enter で確かめます。`,
    sign: (i) => `乗数 m${subscript(i)} の符号はどちらでしょうか。`,
    segment: (k) =>
      `節点 P${subscript(k)} から右へ進んで、相違量 Dᵢ が最大値の 4 % を初めて下回るのはどの曲線セグメントでしょうか。`,
    distance: (k) => `制御点 Q${subscript(k)} は |ΔP| の何倍動くでしょうか（±0.01 以内なら正解）。`,
  },
  point: (i) => `Q${subscript(i)}′`,
  focusGuess: '予想の輪へ移動',
  marker: (label, x, y) =>
    `${label} の予想 (${x}, ${y})。ドラッグするか矢印キーで動かします（Shift で10倍）。Enter で確かめます。`,
  truth: (label, x, y) => `本当の ${label} は (${x}, ${y})。`,
  signLabel: '符号',
  plus: '＋ 正',
  minus: '− 負',
  segmentLabel: (first, last) => `曲線セグメントの番号（${first}～${last}）`,
  distanceLabel: '|ΔQ| / |ΔP| の値',
  reveal: '確かめる',
  next: '次の問題',
  finish: '得点を見る',
  pickSign: 'まず ＋ か − を選んでください。',
  badSegment: (text, first, last) =>
    `「${text}」は曲線セグメントの番号ではありません。${first}から${last}までの整数を指定してください。`,
  badNumber: (text) => `「${text}」は数ではありません。1.5 のように指定してください。`,
  right: '正解です。',
  wrong: '惜しい、不正解です。',
  whereResult: (label, x, y, error, percent) =>
    `本当の ${label} は (${x}, ${y}) です。予想との距離は ${error} で、移動量の ${percent} % です（20 % 以内なら正解）。`,
  whereWhy: (k, i, m, against) =>
    `理由。ΔQ${subscript(i)} = m${subscript(i)} ΔP で m${subscript(i)} = ${m} です。${against ? `最も動く Q${subscript(k)} の隣は ΔP と逆向きに、|ΔQ${subscript(k)}| の約 0.268 倍だけ動きます（1段ごとの比は √3 − 2）。` : 'ここでは ΔP と同じ向きに動きます。'}`,
  signResult: (i, m) => `m${subscript(i)} = ${m}。`,
  signWhy:
    '理由。k から離れるごとに乗数は前の約 √3 − 2 ≈ −0.268 倍になるので、符号は ＋、−、＋、− と交互に変わります。',
  segmentResult: (segment, D, previous) =>
    `4 % を初めて下回るのは曲線セグメント ${segment} で、D = ${D} % です（その前は ${previous} %）。`,
  segmentWhy:
    '理由。相違量は1セグメントごとに約 2 − √3 ≈ 0.268 倍になり（100 %、14 %、3.7 % …）、3つ離れると 4 % を下回ります。',
  distanceResult: (k, ratio, error) =>
    `|ΔQ${subscript(k)}| / |ΔP| = ${ratio} です。答えとの差は ${error} です。`,
  distanceWhy:
    '理由。端では Q₀ = Q₁ なので最初の行は 5ΔQ₁ + ΔQ₂ = 6ΔP になります。ΔQ₂ ≈ (√3 − 2)ΔQ₁ とおくと m₁ ≈ 6 / (3 + √3) = 3 − √3 ≈ 1.268（論文の 90/71）で、両側に隣がある内部の節点の √3 ≈ 1.732 より小さくなります。',
  score: (correct, total) => `得点 ${total}問中 ${correct}問正解`,
  done: (correct, total) =>
    `終了です。${total}問中 ${correct}問正解でした。最初からやり直すか、別のセットを選ぶか、演習をやめて図を自由に動かしてください。`,
  noQuestion: (set, i) => `セット「${set}」の第${i}問は曲線に合わないので飛ばします。`,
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
