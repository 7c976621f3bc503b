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

const curveName = (curve: Curve) => (curve === 'open' ? '開曲線' : '閉曲線');

/** 端点メニューと比較表の見出し。 */
const END_LABELS: Record<End, string> = {
  paper: '論文（Q₀ = Q₁）',
  natural: '自然端',
  'not-a-knot': 'not-a-knot',
};

/** 端点条件の名前。 */
const END_NAMES: Record<End, string> = {
  paper: '論文（Q₀ = Q₁）',
  natural: '自然端（natural）',
  'not-a-knot': 'not-a-knot',
};

/** mode・end・compare の誤りの文（リンク、ファイル、要素で共通）。 */
const choice: Messages['link']['choice'] = {
  bad: (key, got, known) =>
    `${key} には ${known} のいずれかを指定してください（指定値は「${got}」）。`,
  tooFewForEnd: (end, min, count) =>
    `端点条件 ${end} には少なくとも ${min} 個の節点が必要です（この曲線は ${count} 個）。`,
};

// No-break spaces keep "k = 6" on one line: Japanese text may otherwise break anywhere.
const setting = (m: Setting & { n: number }) =>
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
const erratum = (e: Erratum): Partial<ErratumTextJa> => ERRATA_JA[e.id];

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
  },
  ends: {
    summary: '端点条件の比較：3つの端点条件での m と D',
    names: END_LABELS,
    note: (k, paper, natural, notAKnot, limit) =>
      `節点 P${subscript(k)} の移動では、m${subscript(k)} は論文の端点条件で ${paper}、自然端で ${natural}、not-a-knot で ${notAKnot} です。` +
      `k = 1 のとき、論文の端点条件では長い曲線で 3 − √3 = ${limit} に、自然端ではちょうど 1（Q₁ = P₁）になります。`,
    mCaption: (k) => `k = ${k} 付近の係数 mᵢ`,
    dCaption: (k) => `k = ${k} 付近の相違量 Dᵢ`,
  },
  tables: {
    caption1: (m) => `表1 — ΔQᵢ = mᵢ ΔPₖ${setting(m)}`,
    caption2: (m) => `表2 — 曲線セグメントの相違量 Dᵢ${setting(m)}`,
    empty:
      '節点をドラッグする（または Tab キーで節点を選んで矢印キーを押す）と、表に値が入ります。',
    head1: ['i', '厳密値 mᵢ', '論文記載値', '論文の式', '図からの計測値'],
    head2: ['i', '厳密値 Dᵢ', '論文記載値', '印刷された表1から', '論文の式', '図からの計測値'],
    caption1Control: (m) => `表1 — ΔQᵢ = mᵢ ΔQₖ：制御点 Qₖ を動かす${setting(m)}`,
    caption2Control: (m) =>
      `表2 — 制御点 Qₖ を動かしたときの相違量 Dᵢ と、節点 Pₖ を動かしたときの相違量${setting(m)}`,
    emptyControl: '制御点（＋印）をドラッグすると、表が表示されます。',
    headControl: [
      'ΔQᵢ ÷ ΔQₖ',
      'Dᵢ ÷ |ΔQₖ|（Qₖ を動かす）',
      'Dᵢ ÷ |ΔPₖ|（代わりに節点 Pₖ を動かす）',
    ],
    more: (count, bound) => `… ほか ${count} 行（いずれも ${bound} 未満）`,
    differs: (printed, exact, formula, slip, rounded = '—', sqrt3 = false) =>
      slip
        ? `論文記載値 ${printed}、厳密値 ${exact}。論文自身の式では ${formula ?? '—'}（四捨五入で ${rounded}）となり、論文記載値はこの式からは出てきません${sqrt3 ? '（1.7321 は √3 そのものを丸めた値です）' : ''}。`
        : `論文記載値 ${printed}、厳密値 ${exact}。論文は表の値を近似的な閉じた式（前進消去後の対角項を第4行以降 2 + √3 とみなしたもの）から計算しており、その式では ${formula ?? '—'} となります。`,
    noPaper: 'この節点数では、論文に式がありません。',
    measuredDigits: (decimals, noise, scale, move) =>
      `図からの計測値は有効な桁だけを${decimals < 0 ? '示せません（有効な桁がありません）' : `小数第${decimals}位まで示しています`}。図の座標（最大 ${scale}）には 16 桁目の丸め誤差があり、今回の移動量 ${move} ではそれが mᵢ と Dᵢ に最大で約 ${noise} の誤差として拡大されるためです。`,
    fromPrintedHelp:
      '印刷された表1の小数第4位までの mᵢ（端点条件または k に関する対称性で補ったもの）から、3次式の最大値として厳密に計算した Dᵢ です。',
    fromTable1: (printed, fromPrinted, exact, slips) =>
      `論文記載値 ${printed}、印刷された表1から計算した値 ${fromPrinted}、厳密値 ${exact}。論文は表2を厳密値からではなく、表1の小数第4位までの mᵢ から計算しています。` +
      (slips.length
        ? `この曲線セグメントの制御点について、表1は ${slips.join('、')} と印刷しています。`
        : 'その丸めだけで、この Dᵢ が小数第4位で変わります。'),
    slip: (i, printed, exact) => `m${subscript(i)} = ${printed}（厳密値 ${exact}）`,
    provenance: (here, both, all) =>
      `印刷された表1から計算した Dᵢ は、この表の論文記載値 ${here.total} 個のうち ${here.from} 個を再現します（表2(a)・(b) 合わせて ${both.total} 個のうち ${both.from} 個）。厳密値の Dᵢ が再現するのは ${here.total} 個のうち ${here.exact} 個です（${both.total} 個のうち ${both.exact} 個）。` +
      (all ? 'したがって表2は、丸められた表1から（その誤りも含めて）計算されたものです。' : ''),
    checkPaper: '論文と照合：論文記載値と論文の式',
    crHead: 'Catmull–Rom の Dᵢ',
    compareNote: (cr, segments, bChanged, third, jump, at, bJump) =>
      `Catmull–Rom 曲線で変わるのは ${cr.length} セグメント（${cr.join('、')}）だけです。` +
      `一様3次Bスプラインは${bChanged === segments ? `全 ${segments} セグメント` : `${segments} セグメント中 ${bChanged} セグメント`}が変わり` +
      (third ? `、3 つ離れたセグメントでも ${third} 動きます。` : 'ます。') +
      `Catmull–Rom 曲線は C¹ 級にすぎず、2 階微分が節点で跳びます（ここでの最大の跳び：${jump}、P${at}）。` +
      `一様3次Bスプラインの 2 階微分は連続です（最大の跳び ${bJump}：丸め誤差）。`,
    crOpenEnds:
      '開曲線の端では、d3 は最初の節点の前に2番目の節点があるもの（P₀ = P₂）として Catmull–Rom 曲線を描きます。最後の端も同様です。',
    nNote: (curve, n, end = 'paper') =>
      curve === 'open'
        ? `n\u00a0=\u00a0${n} は論文の記号：制御点は Q₀ … Q${subscript(n)}（${end === 'paper' ? `端点条件で Q₀ = Q₁、Q${subscript(n)} = Q${subscript(n - 1)}` : `Q₀ と Q${subscript(n)} は${END_NAMES[end]}の端点条件から`}）、節点は P₁ … P${subscript(n - 1)} の n − 1 個です。`
        : `n\u00a0=\u00a0${n} は論文の記号：制御点は Q₀ … Q${subscript(n)}、節点は P₀ … P${subscript(n)} の n + 1 個です。`,
  },
  controls: {
    toolbar: '図の操作',
    example: '例題',
    custom: '編集した曲線',
    curve: '曲線',
    open: '開曲線',
    closed: '閉曲線',
    end: '端点',
    endHelp: '開曲線の端点条件：論文の条件（Q₀ = Q₁）、自然端（端の節点で曲率 0）、not-a-knot。',
    ends: END_LABELS,
    compare: 'Catmull–Rom',
    compareHelp: '同じ節点を通る Catmull–Rom 曲線も、移動の前後で描きます。',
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
    commit: 'この移動を残す',
    commitHelp: '移動後の曲線を新しい「移動前」にします（節点上で Enter キー）。',
    reset: 'リセット',
    resetHelp: '「移動前」に戻します（節点上で Escape キー）。',
    undo: '元に戻す',
    redo: 'やり直し',
    copy: 'リンクをコピー',
    arrows: 'ΔQ の矢印',
    layers: 'レイヤー',
    layerNames: {
      polygons: '制御多角形',
      labels: '節点ラベル Pₖ',
      'q-labels': '制御点ラベル Qᵢ',
      band: '帯（Dᵢ）',
      before: '移動前の曲線',
      arrows: 'ΔQ の矢印',
    },
    drag: 'ドラッグ',
    dragNames: { knot: '節点', control: '制御点' },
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
    qLabel: '制御点 Qᵢ、表1 の i 行（Q₀ = Q₁：同じ位置の2点）',
    influence: 'ΔP の単位量あたりの移動量：制御点（+）は |mᵢ|、曲線セグメント（帯）は Dᵢ',
    crBefore: 'Catmull–Rom 曲線（移動前）',
    crAfter: 'Catmull–Rom 曲線（移動後）',
  },
  decayPlot: {
    xTitle: '制御点 i',
    yTitle: '|mᵢ|',
    exact: '厳密値 mᵢ（▲ > 0、▼ < 0）',
    measured: '図からの計測値',
    reference: '√3 (2−√3)',
    referenceExp: '|i−k|',
    paper: '論文の式',
    k: (k) => `k = ${k}`,
    curve: (curve, n, k) => `${curveName(curve)}、n = ${n}、k = ${k}`,
    cyclic: '|i−k| は閉曲線を一周する向きに数えています',
    window: (a, b, n) => `i = ${a} … ${b}（全体は 0 … ${n}）`,
    clipped: (count, lo) => `${lo} 未満の ${count} 個の値は下端に描いています`,
    empty: '節点を動かすと、係数 mᵢ が表示されます。',
    head: (curve, n, k) => `${curveName(curve)}、n = ${n}、k = ${k}`,
    aria: (head, k, mk, near, ratio, flips) =>
      `対数目盛で表した係数 |m_i|（${head}）：m_${k} = ${mk}` +
      (near.length ? `、その隣は ${near.join(', ')} …` : '') +
      (ratio ? `、一つ離れるごとに約 ${ratio} 倍` : '') +
      (flips ? 'で、符号は交互に変わります。' : '。'),
  },
  differencesPlot: {
    xTitle: '曲線セグメント i',
    yTitle: 'Dᵢ',
    exact: '厳密値 Dᵢ',
    adjacent: '節点 k に接する',
    over: 'Dᵢ > 1（行き過ぎ）',
    measured: '図からの計測値',
    fourPercent: '4%',
    one: '100%',
    knot: (k) => `節点 ${k}`,
    curve: (curve, n, k) => `${curveName(curve)}、n = ${n}、k = ${k}`,
    window: (a, b, first, last) => `曲線セグメント i = ${a} … ${b}（全体は ${first} … ${last}）`,
    clipped: (count, lo) => `${lo} 未満の ${count} 個の値は下端に描いています`,
    overNote: (list) => `節点より大きく動くもの：${list}`,
    overItem: (i, d) => `セグメント ${i}（D = ${d}）`,
    empty: '節点を動かすと、曲線セグメントの相違量 Dᵢ が表示されます。',
    head: (curve, n, k) => `${curveName(curve)}、n = ${n}、k = ${k}`,
    aria: (head, adjacent, k, then, away) =>
      `対数目盛で表した曲線セグメントの相違量 D_i（${head}）：節点 ${k} の両側は ${adjacent.join(' と ')}` +
      (then.length ? `、続いて ${then.join(', ')} …` : '') +
      (away ? `。${away} セグメント離れると 4% 未満です。` : '。'),
    ariaOver: (aria, note) => `${aria}${note}。`,
  },
  findingsPanel: {
    heading: '論文の結論（この曲線の数値で）',
    prompt: '節点をドラッグすると、論文の四つの結論をこの曲線の数値で示します。',
    otherEnd:
      '論文の結果は論文の端点条件（Q₀ = Q₁）についてのものです。「端点」で論文の条件を選ぶとこの曲線の数値で示します。3つの条件の比較は表1の下にあります。',
    // Lists of numbers keep the comma: numbers look the same in both languages.
    listSeparator: ', ',
    emptyList: '—',
    erratumLink: '正誤表を参照してください。',
  },
  errataPanel: {
    heading: '正誤表：印刷された式を一つずつ厳密解と照合',
    intro: '各検算では、印刷された式と訂正した式を、連立一次方程式の厳密解と比べて計算し直します。',
    printed: '印刷',
    corrected: '訂正',
    kind: { misprint: '誤植', approximation: '近似' },
    minor: '途中の式。結果は正しい',
    pending: '厳密解と照合しています…',
    result: '印刷の誤差 {printed}、訂正後の誤差 {corrected}',
    approximate: '（論文自身の近似による誤差）',
    exact: '（丸め誤差の範囲で厳密）',
    failed: '検算に失敗しました：{message}',
    checkLine: (measure, result) => `${measure}：${result}`,
    where: (e) => erratum(e).where ?? e.where,
    note: (e) => erratum(e).note ?? e.note,
    measure: (e, measure) => erratum(e).measure ?? measure,
    printedTex: (e) => erratum(e).printed ?? e.printed,
    correctedTex: (e) => erratum(e).corrected ?? e.corrected,
  },

  exportMenu: {
    caption: 'キャプション',
    captionHelp:
      '保存する図（SVG、PNG）の凡例の下に入れる文です（任意）。改行はそのまま残り、長い行は折り返します。',
    group: '書き出しと読み込み',
    svg: 'SVG で保存',
    svgHelp: '図を単独の SVG ファイルとして保存します（ブラウザーや Inkscape で開けます）。',
    png: 'PNG で保存',
    pngHelp: '図を 2 倍の大きさの PNG 画像として保存します。',
    csv: '表を保存',
    csvHelp: '表 1 と表 2 を CSV で保存します（全行、全桁）。',
    json: '状態を保存',
    jsonHelp: '曲線、節点と移動を JSON ファイルに保存します。あとで読み込めます。',
    load: '状態を読み込む…',
    loadHelp: '「状態を保存」で保存したファイルを開きます。',
    pngFailed: (why: string) => `PNG を作れませんでした：${why}`,
    maybeNotSaved:
      'ファイルが保存されなかった場合：このウィジェットはサンドボックス化されたフレームの中で動いており、ブラウザはその sandbox 属性に allow-downloads があるときにだけファイルを保存します。',
    readFailed: 'ファイルを読めませんでした。',
    loadFailed: (why: string) => `このファイルは読み込めません：${why}図は変わっていません。`,
  },
  stateFile: {
    choice,
    tooLarge: (mb) => `ファイルが大きすぎます（${mb} MB を超えています）。`,
    forbidden: (key) => `ファイルに使えないキー「${key}」が含まれています。`,
    notJson: 'ファイルが正しい JSON ではありません。',
    tooDeep: (max) =>
      `ファイルの配列やオブジェクトの入れ子が ${max} 段を超えています（状態ファイルは 3 段です）。`,
    notObject: 'ファイルには JSON オブジェクトを一つだけ書いてください。',
    unknownKey: (key, known) => `ファイルに不明なキー ${key} があります（使えるキー：${known}）。`,
    notState: (format) =>
      `knotshift の状態ファイルではありません（format は "${format}" である必要があります）。`,
    version: (got, reads) =>
      `ファイルのバージョンは ${got} ですが、このページが読めるのはバージョン 1〜${reads} です。`,
    badCurve: (got) => `curve は "open" か "closed" で指定してください（指定値は ${got}）。`,
    knotsArray: 'knots は [x, y] の組の配列で指定してください。',
    tooMany: (count, max) => `節点が多すぎます：${count} 個（上限は ${max} 個）。`,
    tooFew: (curve, min, count) =>
      `${curveName(curve)}には少なくとも ${min} 個の節点が必要です（ファイルには ${count} 個）。`,
    badK: (lo, hi, got) =>
      `k はこの曲線では ${lo} から ${hi} までの整数で指定してください（指定値は ${got}）。`,
    dNeedsK: 'd（移動量）を指定するには k（移動節点）も必要です。',
    knot: (j) => `節点 ${j}`,
    move: 'd',
    x: (what) => `${what} の x`,
    y: (what) => `${what} の y`,
    notPair: (what, got) => `${what} は [x, y] の組で指定してください（指定値は ${got}）。`,
    tooLargeNumber: (what) => `${what} が大きすぎて有限な数になりません。`,
    nanString: (what, got) =>
      `${what} が文字列 ${got} になっています。JSON には NaN や Infinity はありません。`,
    notNumber: (what, got) => `${what} は数で指定してください（指定値は ${got}）。`,
  },
  exportPng: {
    noSize: 'SVG に px 単位の幅と高さがありません。',
    cannotDraw: 'ブラウザーが SVG を画像として描けませんでした。',
    blockedByCsp:
      'このページの Content-Security-Policy が blob: の画像を許可していません（PNG の保存には img-src blob: が必要です）。',
    noCanvas: 'このブラウザーには 2D キャンバスがありません。',
    noPng: 'キャンバスから PNG が得られませんでした。',
  },
  exportSvg: {
    title: (s, n) =>
      `knotshift — ${curveName(s.curve)}、n = ${n}` +
      (s.k === null ? '' : `、節点 P${s.k} を (${s.d[0]}, ${s.d[1]}) 移動`),
    desc: (link: string) =>
      '一様3次Bスプライン：節点を一つ動かす前（実線）と後（破線）、制御点は移動前 ×、移動後 +' +
      `（山崎・相澤、1987）。状態の knotshift リンク：#${link}`,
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
      `Q${subscript(k)} を動かすと ${total} 個のセグメントのうち ${changed} 個が変わりました。節点 P${subscript(k)} を同じだけ動かすと${knotChanged === total ? `${total} 個すべて` : `${total} 個のうち ${knotChanged} 個`}が変わり`,
    controlAway: (away, percent) => `、${away} 番目に離れたセグメントは ${percent} 動きます。`,
    controlStop: 'ます。',
    controlKnots: (knots, amounts) => `節点 ${knots} は ΔQ の ${amounts} 倍動きました。`,
    controlEndOther: (end, copy, factor, k, amount) =>
      `Q${subscript(copy)} は${END_NAMES[end]}の端点条件から決まるため、ΔQ の ${factor.replace('-', '−')} 倍動きました${amount === null ? '' : `。節点 P${subscript(k)} は 4/6 ではなく ΔQ の ${amount} 倍動きました`}。`,
    controlEnd: (copy, k, amount) =>
      `論文の端の条件 Q${subscript(copy)} = Q${subscript(k)} により Q${subscript(copy)} も一緒に動き、節点 P${subscript(k)} は 4/6 ではなく ΔQ の ${amount} 倍動きました。`,
  },
  // The same `{name}` and `_{…}` placeholders as in English (tests/i18n/i18n.test.ts checks them).
  findings: {
    centre: {
      interior:
        'Q_{{k}} は P_{{k}} と同じ向きに m_{{k}} = {mk} 倍動きます。ほぼ √3 = {sqrt3} 倍です（差は 2% 以内）。',
      short:
        'Q_{{k}} は P_{{k}} と同じ向きに m_{{k}} = {mk} 倍動きます。これほど短い閉曲線では、まだほぼ √3 = {sqrt3} 倍とはいえません（差は {off}% で、2% を超えます）。',
      endStart:
        'Q_{{k}} は P_{{k}} と同じ向きに動きますが、開曲線の端に近いため m_{{k}} = {mk} 倍にとどまります。',
      endMirror:
        'Q_{{k}} は P_{{k}} と同じ向きに動きますが、開曲線の端に近いため m_{{k}} = {mk} 倍にとどまります。k = {k} は k = {j} と左右対称の位置にあります。',
      printedFraction:
        '論文は k = {j} について m_{{j}} ≈ {pnum}/{pden} = {printed} としていますが、n が大きいときの厳密値は {limit} です。',
      printedDecimal:
        '論文は k = {j} について m_{{j}} ≈ {printed} としていますが、n が大きいときの厳密値は {limit} です。',
    },
    symmetry: {
      closed:
        '閉曲線の変化は k に関して厳密に対称です。|m_{k−i} − m_{k+i}| の最大値は {asym} です。',
      middle:
        'k = {k} はこの開曲線の中央の節点なので、変化は厳密に対称です。|m_{k−i} − m_{k+i}| の最大値は {asym} です。',
      open: '開曲線の変化は k に関してほぼ対称です。|m_{k−i} − m_{k+i}| の最大値は {asym} で、m_{k} の {asymPct}% です。2% 以内を「ほぼ対称」とします（厳密に 0 になるのは中央の節点だけです）。',
      lopsided:
        '開曲線の端に近いため、変化はほぼ対称とはいえません。m_{{ileft}} = {mleft} に対して m_{{iright}} = {mright} で、差は m_{k} の {asymPct}%（2% 超）です。端点条件 Q_{0} = Q_{1}（または Q_{n} = Q_{n−1}）が端の側の変動を抑えるためです。',
      end: 'k = {k} はこの開曲線の端の節点なので、反対側に比べる制御点がありません。',
      erratum:
        '論文の概要ではここの「開曲線」と「閉曲線」が入れ替わっています。本文は正しく書かれています。',
    },
    ratio: {
      both: '一つ離れるごとに向きが反転し、変動量が小さくなります。比は右側が {right}、左側が {left} です。',
      right:
        '一つ離れるごとに向きが反転し、変動量が小さくなります。比は右側が {right} です（k は左端にあります）。',
      left: '一つ離れるごとに向きが反転し、変動量が小さくなります。比は左側が {left} です（k は右端にあります）。',
      allAbout: 'いずれもほぼ −(2 − √3) = {expected} です（差は 2% 以内）。',
      othersAbout: 'それ以外はほぼ −(2 − √3) = {expected} です（差は 2% 以内）。',
      first:
        'Q_{{firstI}} への比は −1/5 = {firstRatio} です。Q_{0} = Q_{1} のため第1行が 5ΔQ_{1} + ΔQ_{2} = 0 となるからで、論文の式(28)の後の 1/5 倍にあたります。',
      last: 'Q_{{lastI}} への比は −1/5 = {lastRatio} です。Q_{n} = Q_{n−1} のため最終行が ΔQ_{n−2} + 5ΔQ_{n−1} = 0 となり、始端と同じです（式(28)）。',
      far: '最後の Q_{{farI}} と Q_{{farJ}}（閉曲線上で k の反対側）への比は −1/5 = {farRatio} です。この二つは k に関して対称で同じだけ動くため、それぞれの行が開曲線の端の 5ΔQ_{1} + ΔQ_{2} = 0 と同じ形になるからです。',
      nearOpposite:
        '最後の Q_{{nearOppositeI}} と Q_{{nearOppositeJ}} への比は −2/7 = {nearOppositeRatio} です。両者の間にある k の反対側の Q_{{opposite}} が、それぞれの −1/2 倍だけ動くからです。',
      none: '曲線が短すぎて、k から一つ離れた制御点がありません。',
    },
    falloff: {
      both: 'D_{i} は指数関数的に小さくなります。三つ目の曲線セグメントでは D_{{sleft}} = {dleft}、D_{{sright}} = {dright} です。',
      left: 'D_{i} は指数関数的に小さくなります。三つ目の曲線セグメントでは D_{{sleft}} = {dleft} です（右側にはありません）。',
      right:
        'D_{i} は指数関数的に小さくなります。三つ目の曲線セグメントでは D_{{sright}} = {dright} です（左側にはありません）。',
      same: 'D_{i} は指数関数的に小さくなります。この閉曲線では左右どちらから数えても三つ目は同じ曲線セグメントで、D_{{sleft}} = {dleft} です。',
      below: '論文のとおり 4% 未満です。',
      notBelow: 'ここでは 4% 未満になっていません。',
      none: '曲線が短すぎて、k から三つ目の曲線セグメントがありません。',
      overshoot:
        'D_{{smax}} = 1 + {overshoot} は 1 を超えています。P_{{smax}} から P_{{snext}} までの曲線セグメントが節点そのものより大きく動き、曲線が行き過ぎています（オーバーシュート）。',
    },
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
      `${END_NAMES[end]}の端点条件には少なくとも ${min} 個の節点が必要です。先に節点を追加してください。`,
    endSet: (end) => `端点条件：${END_NAMES[end]}。`,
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
    magnify: '図の中の減衰（Dᵢ のラベル、×10）',
  } as Record<string, string>,
  toolbar: 'ツールバー',
  toolbarNames: { full: 'すべて', minimal: '最小', none: 'なし' } as Record<string, string>,
  readonly: '表示のみ（ドラッグできない）',
  language: '言語',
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
  fallback: (error) => `このリンクは読み込めませんでした：${error}代わりに図2を表示します。`,
  fallbackSaved: (error) =>
    `このリンクは読み込めませんでした：${error}代わりに前回の図を表示します。`,
  restored:
    'このブラウザに保存された前回の図です。最初からやり直すには「例題」で図2を選んでください。',
  addressTooLong: (length, max) =>
    `この図はリンクにするには大きすぎるため（${length.toLocaleString('ja')} 文字。ブラウザが開けるのは ${max.toLocaleString('ja')} 文字までです）、アドレスバーには図を入れていません。図はこのブラウザに保存されています。共有するには「状態を保存」で保存したファイルを「状態を読み込む…」で開いてください。`,
  addressRefused:
    'ブラウザがこの図をアドレスバーに入れることを拒否したため、アドレスバーには図を入れていません。図はこのブラウザに保存されています。共有するには「状態を保存」を使ってください。',
  unchanged: (error) => `このリンクは読み込めませんでした：${error}図はそのままです。`,
  unread: (error) => `このリンクは読み込めませんでした：${error}`,
  restoreUnfinished: (knots) =>
    `このブラウザに保存された図（節点 ${knots.toLocaleString('ja')} 個）は前回描き終わらなかったため、自動では開きません。`,
  restoreSlow: (knots, seconds) =>
    `このブラウザに保存された図は節点が ${knots.toLocaleString('ja')} 個あり、描くのに約 ${seconds.toLocaleString('ja', { maximumFractionDigits: 1 })} 秒かかります。その間ページが応答しないため、自動では開きません。`,
  restoreBig: (knots) =>
    `このブラウザに保存された図は節点が ${knots.toLocaleString('ja')} 個あり、確認せずに開くには多すぎます。`,
  openAnyway: 'それでも開く',
  startOver: '図2からやり直す',
};
