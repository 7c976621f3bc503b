import { subscript } from '../en.ts';
import {
  choice,
  curveName,
  END_LABELS,
  END_NAMES,
  erratum,
  SPACING_JA,
  setting,
  spaced,
} from '../ja.ts';
import type { PartMessages } from './en.ts';

// The Japanese strings of the parts in chunks (./en.ts has the English ones and the shape).

/** Every string of the parts in chunks, in Japanese. */
export const jaParts: PartMessages = {
  lock: (value, known) =>
    `lock には ${known} をカンマで区切って指定してください（指定された値：「${value}」）。`,
  ends: {
    summary: '端点条件の比較：3つの端点条件での m と D',
    names: END_LABELS,
    note: (k, paper, natural, notAKnot, limit) =>
      `節点 P${subscript(k)} の移動では、m${subscript(k)} は論文の端点条件で ${paper}、自然端で ${natural}、not-a-knot で ${notAKnot} です。` +
      `k = 1 のとき、論文の端点条件では長い曲線で 3 − √3 = ${limit} に、自然端ではちょうど 1（Q₁ = P₁）になります。`,
    mCaption: (k) => `k = ${k} 付近の係数 mᵢ`,
    dCaption: (k) => `k = ${k} 付近の相違量 Dᵢ`,
  },
  fullControls: {
    editMenu: '曲線の編集',
    endHelp: '開曲線の端点条件：論文の条件（Q₀ = Q₁）、自然端（端の節点で曲率 0）、not-a-knot。',
    compareHelp: '同じ節点を通る Catmull–Rom 曲線も、移動の前後で描きます。',
    degreeHelp:
      '次数：論文は 3（一様3次Bスプライン）。他の次数も同じ節点を補間します（開曲線の端は scipy の not-a-knot）。',
    spacingHelp:
      '節点のパラメータ：一様（論文）、弦長、求心。弦長と求心は節点を動かすと計算し直します（CAD と同じ）。',
    addStart: '先頭に追加',
    addStartHelp: '開曲線の最初の節点の前に節点を追加します。',
    addEnd: '末尾に追加',
    addEndHelp: '開曲線の最後の節点の後に節点を追加します。',
    addHelp:
      '選択した節点の次の曲線セグメント上に節点を追加します（曲線をダブルクリックすると、その位置に追加します）。',
    commitHelp: '移動後の曲線を新しい「移動前」にします（節点上で Enter キー）。',
    layerNames: {
      polygons: '制御多角形',
      labels: '節点ラベル Pₖ',
      'q-labels': '制御点ラベル Qᵢ',
      band: '帯（Dᵢ）',
      before: '移動前の曲線',
      arrows: 'ΔQ の矢印',
    },
    dragNames: { knot: '節点', control: '制御点' },
  },
  tables: {
    degreeNote: (degree, spacing, mk, lambda) =>
      `図は次数 ${degree}・${SPACING_JA[spacing]}パラメータです。表 1・表 2 は論文の一様3次Bスプラインのものです（mₖ → √3、比 √3 − 2）。次数 ${degree}（一様）では端から遠いと mₖ → ${mk}、一つ離れるごとに |ΔQ| が λ = ${lambda} 倍になります` +
      (spacing === 'uniform' ? '。' : '。このパラメータでは比は節点ごとに変わります。'),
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
        ? `n\u00a0=\u00a0${n} は論文の記号：制御点は Q₀ … Q${subscript(n)}（${end === 'paper' ? `端点条件で Q₀ = Q₁、Q${subscript(n)} = Q${subscript(n - 1)}` : `Q₀ と Q${subscript(n)} は${spaced(END_NAMES[end])}の端点条件から`}）、節点は P₁ … P${subscript(n - 1)} の n − 1 個です。`
        : `n\u00a0=\u00a0${n} は論文の記号：制御点は Q₀ … Q${subscript(n)}、節点は P₀ … P${subscript(n)} の n + 1 個です。`,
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
    degreeToggle: 'ほかの次数：端から遠い所での各次数の線（次数 2〜5）',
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
    headingDegree: (degree, spacing) =>
      `論文の結論を次数 ${degree}・${SPACING_JA[spacing]}パラメータで言い直すと（この曲線の数値で）`,
  },

  errataPanel: {
    heading: '正誤表：印刷された式を一つずつ厳密解と照合',
    intro: '各検算では、印刷された式と訂正した式を、連立一次方程式の厳密解と比べて計算し直します。',
    show: (n) => `${n}件の誤りと、その検算`,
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
    captionRefused: (code: string) =>
      `キャプションには文字 ${code} を入れられません（XML で使えない文字で、入っていると SVG ファイルが開けません）。取り除きました。`,
  },

  stateFile: {
    choice,
    tooLarge: (mb) => `ファイルが大きすぎます（${mb} MB を超えています）。`,
    forbidden: (key) => `ファイルに使えないキー「${key}」が含まれています。`,
    notJson: 'ファイルが正しい JSON ではありません。',
    tooDeep: (max) =>
      `ファイルの配列やオブジェクトの入れ子が ${max} 段を超えています（状態ファイルは 3 段です）。`,
    notObject: 'ファイルには JSON オブジェクトを一つだけ書いてください。',
    tooManyKeys: (max, known) =>
      `ファイルのキーが ${max} 個を超えています。状態ファイルのキーは ${known} だけです。`,
    endOpenOnly: (end) =>
      `ファイルの端点条件 "${end}" は読み込みませんでした。端点条件は開曲線にだけあります。`,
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
};
