import type { Curve, End, Erratum, ErratumId } from '../spline/index.ts';
import {
  type Messages,
  type PageMessages,
  type Setting,
  type ShareMessages,
  subscript,
} from './en.ts';

/*
 * The Japanese catalogue: the same keys as en.ts (TypeScript checks every one), in the paper's own
 * terms (節点, 制御点, 曲線セグメント, 相違量, 開曲線, 閉曲線). Numbers and formulas stay as in English.
 */

export const curveName = (curve: Curve) => (curve === 'open' ? '開曲線' : '閉曲線');

/** 端点メニューと比較表の見出し。 */
export const END_LABELS: Record<End, string> = {
  paper: '論文（Q₀ = Q₁）',
  natural: '自然端',
  'not-a-knot': 'not-a-knot',
};

/** 端点条件の名前。 */
export const END_NAMES: Record<End, string> = {
  paper: '論文（Q₀ = Q₁）',
  natural: '自然端（natural）',
  'not-a-knot': 'not-a-knot',
};

/**
 * 日本語の文中の英字の語：日本語の文字と接する側に空白を置く（「は not-a-knot の」、
 * 「自然端（natural）の」はそのまま）。
 */
export function spaced(word: string): string {
  return `${/^[A-Za-z]/.test(word) ? ' ' : ''}${word}${/[A-Za-z]$/.test(word) ? ' ' : ''}`;
}

/** mode・end・compare・degree・spacing の誤りの文（リンク、ファイル、要素で共通）。 */
/** The parameter spacings' names (issue 27). */
export const SPACING_JA = { uniform: '一様', chord: '弦長', centripetal: '求心' } as const;

export const choice: Messages['link']['choice'] = {
  bad: (key, got, known) =>
    `${key} には ${known} のいずれかを指定してください（指定値は「${got}」）。`,
  tooFewForEnd: (end, min, count) =>
    `端点条件 ${end} には少なくとも ${min} 個の節点が必要です（この曲線は ${count} 個）。`,
  tooFewForDegree: (degree, min, count) =>
    `次数 ${degree} には少なくとも ${min} 個の節点が必要です（この曲線は ${count} 個）。`,
  controlCubicOnly:
    '制御点のドラッグ（mode=control）は一様 3 次だけです。次数 3・一様パラメータにするか、節点をドラッグしてください。',
  equalNeighbours: (spacing, a, b) =>
    `${spacing} のパラメータ間隔には隣り合う節点が異なる点である必要があります（P${a} と P${b} が同じ点です）。`,
};

// No-break spaces keep "k = 6" on one line: Japanese text may otherwise break anywhere.
export const setting = (m: Setting & { n: number }) =>
  `（${curveName(m.curve)}、n\u00a0=\u00a0${m.n}、k\u00a0=\u00a0${m.k}）`;

/** One erratum's texts in Japanese; `printed` / `corrected` replace a TeX form that is prose. */
export interface ErratumTextJa {
  where: string;
  note: string;
  measure: string;
  printed?: string;
  corrected?: string;
}

/**
 * The errata's texts in Japanese, by erratum id (src/spline keeps its English ones). Every id of
 * `errata` needs an entry (tests/i18n/i18n.test.ts); TeX here is rendered through TEX_SOURCES.
 */
export const ERRATA_JA: Readonly<Record<ErratumId, ErratumTextJa>> = {
  'abstract-symmetry': {
    where: '概要、結論 ii)',
    note: '「開曲線」と「閉曲線」が入れ替わっています。本文（式(41)）とあとがきは正しく書かれています。',
    measure:
      '「対称」なのは閉曲線（n = 11、k = 6）か、印刷どおり開曲線（n = 12、k = 4）かを max |m(k−i) − m(k+i)| で比較',
    printed: '\\text{閉曲線：ほぼ対称、開曲線：対称}',
    corrected: '\\text{開曲線：ほぼ対称、閉曲線：対称}',
  },
  'forward-elimination-sign': {
    where: '3.1節と付録2、前進消去',
    note: '前進消去の各段で −1/a′ ≈ −(2 − √3) が掛かりますが、印刷では符号が落ちています。',
    measure: '前進消去後の ΔP′ᵢ / ΔPₖ（n = 12、k = 6、i = 6…11）',
  },
  'eq7-exponent': {
    where: '式(7)',
    note: '中括弧の中の指数は、付録の式(A.3)と同じく 2(i − 1) です。',
    measure: 'm_i（開曲線、n = 5…30、k = 4…n−1）',
  },
  'eq19-factor': {
    where: '式(19)、k = 1',
    note: '先頭の係数は −1/17 ではなく −1/71（b₄ = 71）です。',
    measure: 'm_i（開曲線、n = 6…30、k = 1）',
  },
  'c4-square': {
    where: 'c₄（k = 2）、式(28)の後',
    note: '2乗されるのは 71 だけです。',
    measure: 'm_i（開曲線、n = 5…30、k = 2）',
  },
  'eq31-exponent': {
    where: '式(31)、k = 3',
    note: '印刷された式を厳密解と照合して見つかったものです。指数は、対になる式(19)、(25)と同じく 2(i − 2) です。印刷どおりでは i = n − 2 の m が 1.8% ずれます。',
    measure: 'm_i（開曲線、n = 6…9、k = 3）',
  },
  'c5-exponent': {
    where: 'c₅（k = 3）、式(34)の後',
    note: '論文自身の消去法と照合して見つかったものです。c₅ = (6 − ΔQ₄)/71 で、ΔQ₄ は式(31)に i = n − 4 を代入したものなので、指数は c₃、c₄ と同じく 2(n − 6) です。印刷の形は印刷された式(31)から導かれたもので、印刷どおりでは n = 5 の m₃ が 1.727285 になります（厳密値 1.696429、訂正後 1.696435）。',
    measure: 'm_i（開曲線、n = 5…7、k = 3）',
  },
  'eq37-38-factor': {
    where: '式(37)、(38)、閉曲線',
    note: 'どちらも式(39)にある係数 3 が抜けています。これを補うと厳密解と一致します。',
    measure: 'm_i（閉曲線、n = 2…30、すべての k）',
  },
  'appendix1-braces': {
    where: '付録1、b_i の一般項',
    note: '括弧の位置が誤っています。本文の式(4)の下にある形が正しい形です。',
    measure: 'bᵢ と 1, 5, 19, 71, 265, … の比較（i = 1…10）',
  },
  'k1-limit': {
    where: '3.1節 2)、k = 1',
    note: '90/71 は c₃ を省いた値です。n が大きいときの厳密値は 3 − √3 です。',
    measure: 'n = 200 の開曲線の m₁ と、90/71 および √3 − (2√3 − 3)(2 − √3)⁰ との比較',
  },
  'k2-limit': {
    where: '3.1節 3)、k = 2',
    note: '120/71 は c₄ を省いた値です。n が大きいときの厳密値は √3 − (2√3 − 3)(2 − √3)² です。',
    measure: 'n = 200 の開曲線の m₂ と、120/71 および √3 − (2√3 − 3)(2 − √3)² との比較',
  },
  'sec31-aij-range': {
    where: '3.1節 1)、式(3)の後',
    note: '行列(1)は Q₁ … Qₙ₋₁ に掛かるので (n − 1) × (n − 1) 行列です。添字は、式(4)や付録1と同じく n − 1 までです。',
    measure: 'a_ij の添字の個数と行列(1)の行数の比較（n = 3…30）',
  },
  'sec32-q-length': {
    where: '3.2節、式(35)の後',
    note: 'Q₋₁ = Qₙ は独立な未知数ではありません。行列(35)は Q₀ … Qₙ に掛かる (n + 1) × (n + 1) 行列で、式(36)の ΔQ もそうなっています。',
    measure: 'Q の成分の個数と行列(35)の列数の比較（n = 2…30）',
  },
  'eq-a1-last-index': {
    where: '付録2、式(A.1)の最終行',
    note: '中括弧の中は、(A.2) の c_{n−k} = 6 + (7 − 4√3)c_{n−k−1} のとおり c_{n−k−1} です。すぐ上の行 ΔQ_{n−i} = −cᵢ(√3 − 2)^{n−k−i+1}ΔP_k で i = n − k とおいたものと一致します。(A.3) と式(13) は正しく書かれています。',
    measure:
      '(A.1) の最終行と (A.2) の cᵢ から求めた m_k と、論文自身の消去法の値との比較（n = 6…30、k = 4…n−2）',
  },
  'appendix2-series-brace': {
    where: '付録2、式(A.2)の後',
    note: '中括弧の閉じる位置が遅すぎます。6 が掛かるのは等比級数だけで、c₁ に掛かるのは (7 − 4√3)^{i−1} だけです。印刷どおりでは i = 4 で、c₄ = 6.4635 のところが 30.59 になります。次の行の (3 + 2√3){1 − (7 − 4√3)^{i−1}} + (7 − 4√3)^{i−1}c₁ は正しい形です。',
    measure: '論文自身の消去法から求めた (A.1) の cᵢ との比較（n = 20、k = 4、i = 2…16）',
  },
  'appendix2-q4-left-side': {
    where: '付録2、ΔQ_{k−1} … ΔQ₁ の後退代入',
    note: '左辺は ΔQ₄ です。ΔQ_{k−1} = (√3 − 2)ΔQₖ, ΔQ_{k−2} = (√3 − 2)²ΔQₖ, … の連なりは、対角項が 2 + √3 である最後の行、第4行で終わります。次の行の ΔQ₃ = (−19/71)(√3 − 2)^{k−4}ΔQₖ は (−19/71)ΔQ₄ です。',
    measure:
      '論文自身の消去法での 左辺（訂正 ΔQ₄、印刷 ΔQₖ）− (√3 − 2)^{k−4} ΔQₖ（n = 6…30、k = 5…n−1）',
  },
};

// Every erratum has its texts (ERRATA_JA's type has every ErratumId); a missing prose TeX stays as printed.
export const erratum = (e: Erratum): Partial<ErratumTextJa> => ERRATA_JA[e.id];

/** The Japanese catalogue. */
export const ja: Messages = {
  figure: {
    title: '一つの節点を移動する前（実線）と後（破線）の曲線',
    knot: (i, x, y) => `節点 P${i}、x ${x}、y ${y}`,
    knotRole: 'ドラッグできる節点',
    knotHelp:
      'ドラッグするか、矢印キーで動かします（Shift キーで 10 単位）。Enter キーで確定、Escape キーでリセットします。',
    control: (i, x, y) => `制御点 Q${i}、x ${x}、y ${y}`,
    controlRole: 'ドラッグできる制御点',
    offView: '全体を表示',
    offViewHelp:
      '動いた制御点が図の外に出ています（図の端の三角の印がその向きを指します）。曲線全体を表示し直します。',
    beyondNote: (degree, spacing, end) =>
      `次数 ${degree}、${SPACING_JA[spacing]}パラメータ${end ? `、端点条件 ${END_NAMES[end]}` : ''}：図はこの曲線を、動かした節点から解き直して描きます。下の「論文の結論」はこの曲線について言い直し、論文の一様3次Bスプラインのままの節はその旨を示します。`,
  },
  controls: {
    toolbar: '図の操作',
    figureBar: '移動と表示',
    magnify: '変化を拡大',
    exportMenu: '保存と共有',
    instruction: (mode, k) =>
      mode === 'control'
        ? `${k === null ? '制御点' : `オレンジの制御点 Q${subscript(k)}`}（ほかのどれでも）をドラッグすると、近くの区間だけが変わります。`
        : `${k === null ? '曲線上の節点' : `オレンジの節点 P${subscript(k)}`}（ほかのどれでも）をドラッグすると、すべての制御点が動きます。`,
    example: '例題',
    custom: '編集した曲線',
    curve: '曲線',
    open: '開曲線',
    closed: '閉曲線',
    end: '端点',
    ends: END_LABELS,
    endUnavailable: (end: End) =>
      end === 'paper'
        ? '論文の端点条件（Q₀ = Q₁）は一様3次のものです。この次数と間隔では not-a-knot（奇数次なら自然端も選べます）で解きます。'
        : '偶数次には自然端がありません。not-a-knot で解きます。',
    compare: 'Catmull–Rom',
    degree: '次数',
    degrees: (d) => (d === 3 ? '3（論文）' : `${d} 次`),
    spacing: 'パラメータ',
    spacings: SPACING_JA,
    knots: '節点数',
    add: '節点を追加',
    remove: '節点を削除',
    removeHelp: (k) => (k === null ? '先に節点を選択してください。' : `節点 P${k} を削除します。`),
    commit: 'この移動を残す',
    reset: 'リセット',
    resetHelp: '「移動前」に戻します（節点上で Escape キー）。',
    undo: '元に戻す',
    redo: 'やり直し',
    copy: 'リンクをコピー',
    arrows: 'ΔQ の矢印',
    layers: 'レイヤー',
    drag: 'ドラッグ',
    fitView: '全体を表示',
    fitViewHelp:
      '曲線全体を表示し直します。拡大・縮小は Ctrl + ホイール、トラックパッドのピンチか2本の指で、移動は空いた所を押したまま動かすか2本の指で行います。',
    countNote: (curve, n) =>
      curve === 'open'
        ? `P₁ … P${subscript(n - 1)}、n\u00a0=\u00a0${n}`
        : `P₀ … P${subscript(n)}、n\u00a0=\u00a0${n}`,
  },
  present: {
    button: 'プレゼン表示',
    help: 'プロジェクター向けに図と文字を大きく表示します（Escape キーで戻ります）。',
  },
  legend: {
    before: '移動前の曲線',
    after: '移動後の曲線',
    ctrlBefore: '移動前の制御点',
    ctrlAfter: '移動後の制御点',
    knot: '節点：曲線が通る点（ドラッグできます）',
    ghost: '移動節点の元の位置、ΔP',
    coincide: '+ の下に ×（✱）：移動が 1 px 未満の制御点',
    qLabel: (same) =>
      `制御点 Qᵢ、表1 の i 行${same.length ? `（${same.map(([a, b]) => `Q${subscript(a)} = Q${subscript(b)}`).join('、')}：同じ位置の2点）` : ''}`,
    influence: 'ΔP の単位量あたりの移動量：制御点（+）は |mᵢ|、曲線セグメント（帯）は Dᵢ',
    crBefore: 'Catmull–Rom 曲線（移動前）',
    crAfter: 'Catmull–Rom 曲線（移動後）',
  },

  announce: {
    none: 'まだ移動していません。節点をドラッグするか、Tab キーで節点を選んで矢印キーを押してください。',
    zero: (k) => `節点 ${k} を選択中です。まだ移動していません。`,
    moving: (k) => `節点 ${k} を移動中です。ドラッグを終えると移動の結果を表示します。`,
    moved: (k, dist, qdist, ratio, nearSqrt3) =>
      `節点 ${k} が ${dist} 単位移動し、対応する制御点は ${qdist} 単位、${nearSqrt3 ? `ほぼ √3 倍（${ratio}）` : `${ratio} 倍`}移動しました。`,
    neighbours: (list, ratio, about = true) =>
      about
        ? `隣の制御点：${list}。一つ離れるごとに約 ${ratio} 倍になります。`
        : `隣の制御点：${list}。一つ離れるごとの比は順に ${ratio} です。`,
    far: (seg, d) =>
      `三つ目の曲線セグメント（セグメント ${seg}）では、曲線の移動量は最大でもその ${d} です。`,
    controlNone:
      'まだ移動していません。制御点（＋印）をドラッグするか、Tab キーで制御点を選んで矢印キーを押してください。',
    controlZero: (k) => `制御点 Q${subscript(k)} を選択中です。まだ移動していません。`,
    controlMoving: (k) =>
      `制御点 Q${subscript(k)} を移動中です。ドラッグを終えると移動の結果を表示します。`,
    controlMoved: (k, changed, total, knotChanged) =>
      `Q${subscript(k)} を動かすと ${total} 個のセグメントのうち ${changed} 個が変わりました。節点 P${subscript(k)} を同じだけ動かすと ${knotChanged === total ? `${total} 個すべて` : `${total} 個のうち ${knotChanged} 個`}が変わり`,
    controlAway: (away, percent) => `、${away} 番目に離れたセグメントは ${percent} 動きます。`,
    controlStop: 'ます。',
    controlKnots: (knots, amounts) => `節点 ${knots} は ΔQ の ${amounts} 倍動きました。`,
    controlEndOther: (end, copy, factor, k, amount) =>
      `Q${subscript(copy)} は${spaced(END_NAMES[end])}の端点条件から決まるため、ΔQ の ${factor} 倍動きました${amount === null ? '' : `。節点 P${subscript(k)} は 4/6 ではなく ΔQ の ${amount} 倍動きました`}。`,
    controlEnd: (copy, k, amount) =>
      `論文の端の条件 Q${subscript(copy)} = Q${subscript(k)} により Q${subscript(copy)} も一緒に動き、節点 P${subscript(k)} は 4/6 ではなく ΔQ の ${amount} 倍動きました。`,
  },
  presets: {
    fig2: '図2（開曲線、n = 12、k = 6）',
    fig3: '図3（閉曲線、n = 11、k = 6）',
    circle: '円（閉曲線、節点 8 個）',
    zigzag: 'ジグザグ（開曲線、節点 9 個）',
    'letter-s': '文字 S の筆跡（開曲線、節点 9 個）',
    'letter-d': '文字 D の輪郭（閉曲線、節点 10 個）',
    'wave-1000': '長い波（開曲線、節点 1,000 個）',
    'loop-10000': '大きな閉曲線（閉曲線、節点 10,000 個）',
  },
  controller: {
    // The library's SplineError stays English (it is a library); the person gets a Japanese sentence.
    invalid: (detail) => `この状態は表示できません（${detail}）。`,
    unknownPreset: (id) => `例題「${id}」はありません。`,
    closedNeeds: (min) =>
      `閉曲線には少なくとも ${min} 個の節点が必要です。先に節点を追加してください。`,
    endNeeds: (end, min) =>
      `${spaced(END_NAMES[end]).trimStart()}の端点条件には少なくとも ${min} 個の節点が必要です。先に節点を追加してください。`,
    endSet: (end) => `端点条件：${END_NAMES[end]}。`,
    controlCubicOnly:
      '制御点のドラッグは一様 3 次だけです。先にドラッグを節点にするか、次数 3・一様パラメータにしてください。',
    degreeNeeds: (degree, min) =>
      `次数 ${degree} には少なくとも ${min} 個の節点が必要です。先に節点を追加してください。`,
    degreeSet: (degree) => (degree === 3 ? '次数 3（論文の 3 次）。' : `次数 ${degree}。`),
    spacingNeeds: (spacing, a, b) =>
      `${SPACING_JA[spacing]}のパラメータには隣り合う節点が異なる点である必要があります（P${a} と P${b} が同じ点です）。`,
    spacingSet: (spacing) => `パラメータ：${SPACING_JA[spacing]}。`,
    countRange: (min, max) => `節点数は ${min} から ${max} までの整数で指定してください。`,
    atMost: (max) => `節点は ${max} 個までです。`,
    added: (k) => `節点 ${k} を追加しました。`,
    addedOnSegment: (k, segment) => `曲線セグメント ${segment} 上に節点 ${k} を追加しました。`,
    selectFirst: '先に節点を選択してください（クリックするか、Tab キーで移動します）。',
    cannotRemove: (curve, min) =>
      `${curveName(curve)}には少なくとも ${min} 個の節点が必要なので、これ以上削除できません。`,
    removed: (k) => `節点 ${k} を削除しました。`,
    kept: (k, dx, dy) =>
      `節点 ${k} の移動 (${dx}, ${dy}) を確定し、新しい「移動前」にしました。「元に戻す」で戻せます。`,
    switched: (curve) => `同じ節点を通る${curveName(curve)}に切り替えました。`,
    resampled: (count) => `節点 ${count} 個で曲線を取り直しました。`,
    keptControl: (k, dx, dy) =>
      `制御点 Q${k} の移動 (${dx}, ${dy}) を確定し、新しい「移動前」にしました。「元に戻す」で戻せます。`,
    modeSwitched: (mode) =>
      mode === 'control'
        ? '制御点をドラッグします。節点は Pᵢ = (Qᵢ₋₁ + 4Qᵢ + Qᵢ₊₁)/6 に従って動きます。'
        : '節点をドラッグします。すべての制御点が動きます。',
  },
  app: {
    cubicOnly: (degree, spacing) =>
      `この節は論文の一様3次Bスプラインについてです。図は次数 ${degree}・${SPACING_JA[spacing]}パラメータです。`,
    copied: 'リンクをコピーしました。',
    copyThis: (href) => `このリンクをコピーしてください：${href}`,
    partFailed: (name) =>
      `「${name}」を読み込めませんでした（ネットワークを確認してください）。ほかの部分は使えます。再読み込みでもう一度試せます。`,
    loading: (knots) => `${knots.toLocaleString('ja')} 個の節点を読み込んでいます…`,
    linkTooLong: (length, max) =>
      `この図はリンクにするには大きすぎます（${length.toLocaleString('ja')} 文字。ブラウザが開けるのは ${max.toLocaleString('ja')} 文字までです）。共有するには「状態を保存」で保存したファイルを「状態を読み込む…」で開いてください。`,
  },
  link: {
    choice,
    tooLong: (length, max) => `リンクが長すぎます（${length} 文字。上限は ${max} 文字です）。`,
    badEscape: (part) => `リンクの「${part}」に不正な %-エスケープがあります。`,
    unknownKey: (key, known) => `リンクに不明なキー「${key}」があります（使えるキー：${known}）。`,
    twice: (key) => `リンクにキー「${key}」が2回出てきます。`,
    presetAndKnots:
      'リンクには preset= か、curve= と knots= の組か、どちらか一方だけを書いてください。',
    unknownPreset: (name, known) => `例題「${name}」はありません（使える例題：${known}）。`,
    badCurve: (curve) => `curve は "open" か "closed" で指定してください（指定値は "${curve}"）。`,
    noKnots: 'リンクに節点がありません（knots=x,y;x,y;…）。',
    tooMany: (count, max) => `節点が多すぎます：${count} 個（上限は ${max} 個）。`,
    tooFew: (curve, min, count) =>
      `${curveName(curve)}には少なくとも ${min} 個の節点が必要です（リンクには ${count} 個）。`,
    knot: (j) => `節点 ${j}`,
    notPair: (what, text) =>
      `${what} は "x,y" の形の2つの数で指定してください（指定値は "${text}"）。`,
    notFinite: (what, text) =>
      `${what} は "x,y" の形の2つの有限な数で指定してください（指定値は "${text}"）。`,
    badK: (lo, hi, text) =>
      `k はこの曲線では ${lo} から ${hi} までの整数で指定してください（指定値は "${text}"）。`,
    dNeedsK: 'd（移動量）を指定するには k（移動節点）も必要です。',
    unsolvable: (detail: string) => `この曲線は描けません（${detail}）。`,
  },
  plainState: {
    choice,
    notObject: '状態はオブジェクト {curve, knots, k, d} で指定してください。',
    unknownKey: (key) =>
      `状態に不明なキー「${key}」があります（使えるキー：curve, knots, k, d, mode, end, compare）。`,
    badCurve: 'curve は "open" か "closed" で指定してください。',
    knotsArray: 'knots は [x, y] の組の配列で指定してください。',
    odd: (count) => `knots の数の個数が ${count} 個で奇数のため、点の組になりません。`,
    tooMany: (count, max) => `節点が多すぎます：${count} 個（上限は ${max} 個）。`,
    tooFew: (curve, min, count) =>
      `${curveName(curve)}には少なくとも ${min} 個の節点が必要です（指定は ${count} 個）。`,
    badKnot: (j) => `節点 ${j} は2つの有限な数 [x, y] で指定してください。`,
    badK: (lo, hi) => `k は null か、この曲線では ${lo} から ${hi} までの整数で指定してください。`,
    badD: 'd は2つの有限な数 [dx, dy] で指定してください。',
    dNeedsK: 'd（移動量）を指定するには k（移動節点）も必要です。',
  },
  panels: {
    none: (known) => `panels には ${known} のうち少なくとも1つを指定してください。`,
    unknown: (name, known) => `パネル「${name}」はありません（使えるパネル：${known}）。`,
  },
  partParams: {
    badStep: (text, max) =>
      `「step=${text}」は段階の番号ではありません。1から${max}までの整数を指定してください。`,
    badExercise: (text, known) => `演習セット「${text}」はありません。あるのは ${known} です。`,
    twice: (key) => `リンクに「${key}」が2回あります。`,
  },
  toolbarOption: {
    unknown: (value, known) =>
      `toolbar には ${known} のいずれかを指定してください（指定された値：「${value}」）。`,
  },
  element: {
    unchanged: (error) => `${error}図はそのままです。`,
    loading: '図を読み込んでいます…',
  },
  readonly: {
    knotHelp: '表示専用の図です。ここでは節点を動かせません。',
    legendKnot: '節点：曲線が通る点',
    noMove: 'この図では節点を動かしていません。',
    tablesEmpty: 'この図では節点を動かしていないので、表は空です。',
    findingsPrompt: 'この図では節点を動かしていないので、示す結論はありません。',
  },
};

/** 教材ページの共有ダイアログ。 */
export const jaShare: ShareMessages = {
  open: '共有…',
  openHelp: 'この図へのリンクや、授業のページに入れるコードを作ります（プレビュー付き）。',
  title: 'この図を共有',
  intro:
    'リンクは、このページをこの図のまま開きます。二つのコードは、授業のページ（Moodle、Canvas、Web ページ）にこの図を入れます。スクリプトを読み込めるページには要素を、iframe しか使えないページには embed.html の iframe を使います。どちらもこのサイトから読み込みます。',
  close: '閉じる',
  choices: 'コードで表示するもの',
  panels: '表示する部分',
  panelNames: {
    figure: '図',
    table1: '表 1（mᵢ）',
    table2: '表 2（Dᵢ）',
    decay: '減衰のグラフ',
    differences: '差のグラフ',
    findings: '結論',
    errata: '正誤表',
    exercise: '演習（予想してから確かめる）',
    why: 'なぜ √3 と 2 − √3 か',
    influence: '影響行列',
    degrees: '次数の比較（2、3、5）',
    magnify: '図の中の減衰（Dᵢ のラベル、×10）',
  } as Record<string, string>,
  toolbar: 'ツールバー',
  toolbarNames: { full: 'すべて', minimal: '最小', none: 'なし' } as Record<string, string>,
  readonly: '表示のみ（ドラッグできない）',
  language: '言語',
  lesson: 'プレゼン表示（クリッカーで順に進む）',
  present: 'プレゼン表示で開く',
  lessonNote:
    'PageDown・→・Space で次の段階へ、PageUp・← で前へ。チェックを外した段階は省かれます。',
  oneStep: '段階を一つ以上残してください。',
  frameTitle: 'iframe の題名（スクリーンリーダーが読み上げます）',
  defaultFrameTitle: 'knotshift：一様3次Bスプラインの節点を一つ動かす',
  link: 'このページへのリンク',
  linkNote: '図と言語を含みます。表示する部分、ツールバー、表示のみはコードにだけ効きます。',
  element: '要素（スクリプトを読み込めるページ）',
  iframe: 'iframe（iframe しか使えないページ）',
  copy: 'コピー',
  copied: 'コピーしました。',
  selected: '選択しました。Ctrl+C（Mac では ⌘C）でコピーしてください。',
  tooLong: (length: number, max: number) =>
    `この図はリンクにするには大きすぎます（${length.toLocaleString('ja')} 文字、ブラウザーが開けるのは ${max.toLocaleString('ja')} 文字まで）。要素のコードか「状態を保存」を使ってください。`,
  onePanel: '少なくとも一つの部分を残してください。',
  preview: 'プレビュー',
  previewNote: '授業のページでの iframe の見え方です。',
};

/** ページ本体の文（src/app/page.ts）。要素には含めない。 */
export const jaPage: PageMessages = {
  title: 'knotshift — 一様3次Bスプラインの節点を一つ動かす',
  intro:
    '一様3次Bスプラインの節点を一つ動かして、すべての制御点がどう変わるかを見てみましょう（山崎・相澤、1987）。移動した節点に対応する制御点はほぼ √3 倍動き、一つ離れるごとに変動はほぼ −(2 − √3) ≈ −1/4 倍になります。',
  languages: '言語',
  knot: 'ここでいう節点は、曲線が通る点（論文の「節点」）のことで、ノットベクトルのノット値ではありません。',
  sections: {
    label: '目次',
    figure: '図',
    why: 'なぜ',
    influence: '影響',
    exercise: '予想',
    tables: '表',
    paper: '論文',
  },
  fallback: (error) => `このリンクは読み込めませんでした：${error}代わりに図2を表示します。`,
  fallbackSaved: (error) =>
    `このリンクは読み込めませんでした：${error}代わりに前回の図を表示します。`,
  restored:
    'このブラウザに保存された前回の図です。最初からやり直すには「例題」で図2を選んでください。',
  notKept:
    'このブラウザの保存領域がいっぱいのため、この図は保存されていません。前回保存された図はそのまま残っています。この図を残すには、リンクをコピーするか「状態を保存」を使ってください。',
  addressTooLong: (length, max) =>
    `この図はリンクにするには大きすぎるため（${length.toLocaleString('ja')} 文字。ブラウザが開けるのは ${max.toLocaleString('ja')} 文字までです）、アドレスバーには図を入れていません。図はこのブラウザに保存されています。共有するには「状態を保存」で保存したファイルを「状態を読み込む…」で開いてください。`,
  addressRefused:
    'ブラウザがこの図をアドレスバーに入れることを拒否したため、アドレスバーには図を入れていません。図はこのブラウザに保存されています。共有するには「状態を保存」を使ってください。',
  unchanged: (error) => `このリンクは読み込めませんでした：${error}図はそのままです。`,
  questionShown: (error) => `リンクの図は読み込めませんでした：${error}問題の図を表示しています。`,
  unread: (error) => `このリンクは読み込めませんでした：${error}`,
  restoreUnfinished: (knots) =>
    `このブラウザに保存された図（節点 ${knots.toLocaleString('ja')} 個）は前回描き終わらなかったため、自動では開きません。`,
  restoreSlow: (knots, seconds) =>
    `このブラウザに保存された図は節点が ${knots.toLocaleString('ja')} 個あり、描くのに約 ${seconds.toLocaleString('ja', { maximumFractionDigits: 1 })} 秒かかります。その間ページが応答しないため、自動では開きません。`,
  restoreBig: (knots) =>
    `このブラウザに保存された図は節点が ${knots.toLocaleString('ja')} 個あり、確認せずに開くには多すぎます。`,
  openAnyway: 'それでも開く',
  startOver: '図2からやり直す',
  updateReady: 'このページの新しい版があります。',
  updateReload: '再読み込み',
};
