// The teaching parts' strings in Japanese (keys: ./en.ts). One block per part, as there.
import { subscript } from '../en.ts';
import { END_NAMES, spaced } from '../ja.ts';
import { pinText, type TeachMessages } from './en.ts';

type T = TeachMessages;

const why: T['why'] = {
  title: 'なぜ √3 と 2 − √3 なのか',
  intro:
    '方程式から図の数値までを4つの段階でたどります。以下の数値はすべて上の曲線から計算したもので、節点を動かすと追従します。',
  steps: '導出の段階',
  stepNames: [
    '移動した節点から離れたところ',
    '有限の曲線 — 前進消去',
    '後退代入と閉じた式',
    '閉曲線',
  ],
  previous: '前の段階',
  next: '次の段階',
  position: (s: number, of: number, name: string) => `段階 ${s}/${of}「${name}」。`,
  keys: 'パネルにフォーカスを置くと ← と → で段階を切り替えられます。',
  head: (curve: 'open' | 'closed', n: number, k: number) =>
    `この曲線は${curve === 'open' ? '開曲線' : '閉曲線'}、n = ${n}、節点 k = ${k}。`,
  assumedK: (k: number) => `まだ節点を動かしていないので、中央の節点 k = ${k} で示します。`,
  otherEnds:
    'この曲線は別の端点条件を使っています。導出は論文のものなので、数値は論文の端点条件（Q₀ = Q₁、Qₙ = Qₙ₋₁）で計算しています。',
  s1Rows:
    '連立方程式の第 i 行は ΔQᵢ₋₁ + 4ΔQᵢ + ΔQᵢ₊₁ = 6ΔPᵢ で、0 でないのは ΔPₖ だけです。したがって k から離れたところでは',
  s1Try: '等比数列 ΔQᵢ = rⁱ を試します。rⁱ⁻¹ で割ると2次方程式が残ります。',
  s1Root:
    '2つの根の積は 1 で、一方は増大し他方は減衰します。k から遠くでは減衰する根 r = √3 − 2 ≈ −0.268 だけが残り、1つ離れるごとに |ΔQ| は約 0.268 倍になり符号が反転します。',
  s1Centre: '長い曲線では ΔQₖ₊ⱼ = ΔQₖ₋ⱼ = mₖ rʲ なので、第 k 行は mₖr + 4mₖ + mₖr = 6 となります。',
  s1Ratios: 'この曲線で k から離れる向きにとった比と r = √3 − 2 との比較。',
  ratioCol: 'mᵢ / mᵢ∓₁ の比',
  vsR: '比 − r',
  indexCol: '番号 i / i ∓ 1',
  s1Mk: (mk, limit, diff, paperEnds) =>
    `${paperEnds ? '論文の端点条件（Q₀ = Q₁）で同じ n と k の場合は' : 'この曲線では'} mₖ = ${mk}。√3 = 1.7320508… で、この k での長い曲線の値は ${limit}（差 ${diff}）。`,
  s1Move: (dp, dq, own) =>
    `あなたの移動量は |ΔPₖ| = ${dp} なので、Qₖ は |ΔQₖ| = mₖ |ΔPₖ| = ${dq} 動きました${own ? `（この曲線自身の${spaced(END_NAMES[own.end])}の端点条件での mₖ = ${own.mk} による）` : ''}。`,
  s2Intro:
    '有限の開曲線には端があり、Q₁ … Qₙ₋₁ についての連立方程式は両隅が 5 になります（Q₀ = Q₁、Qₙ = Qₙ₋₁）。Gauss の消去法で1行ずつ消去すると、対角項は次のとおりです（式(4)、(5)）。',
  s2B: 'ここで b₁ = 1、b₂ = 5 であり',
  bCaption: '数列 bᵢ',
  s2Footnote: '論文の脚注。bᵢ₋₁/bᵢ が 2 − √3 に収束する速さ（相対誤差、ここで計算した値）。',
  footnoteCaption: 'bᵢ₋₁/bᵢ の 2 − √3 に対する相対誤差',
  ratioB: 'bᵢ₋₁ / bᵢ の値',
  relError: '相対誤差',
  s2Why: (err4, dist4, fold) =>
    `第4行で bᵢ₋₁/bᵢ はすでに 2 − √3 との差が ${dist4}（相対誤差 ${err4}）で、誤差は1行ごとに ${fold} 分の1（(2 + √3)² 分の1）に減ります。そこで論文は第4行以降の対角項をすべて 2 + √3（最後の行は 3 + √3）とみなします。k = 1、2、3 を別に扱うのはこのためです。`,
  pivotsCaption: 'この曲線の対角項',
  pivotCol: '対角項 a′ᵢᵢ',
  paperCol: '論文のみなし値',
  s2Rhs:
    '右辺 6ΔP は第 k 行だけが 0 でありません。消去によってそれが下へ運ばれ、k より下の各行は上の行の −1/a′ 倍を受け取るので',
  s2Erratum:
    '正誤。印刷では (2 − √3)ⁱ⁻ᵏ と符号が落ちています。消去から得られるのは (√3 − 2) です。',
  s2RhsCheck: 'この曲線で k より下の行の ΔP′ᵢ / ΔP′ᵢ₋₁ と √3 − 2 との比較。',
  matrixCaption: (n: number, k: number) =>
    `開曲線（n = ${n}）で節点 ${k} を単位量動かしたときの連立方程式 [A | 6ΔP]`,
  matrixTooBig: (n: number, max: number) =>
    `行列は n ≤ ${max} のときに表示します。この曲線は n = ${n} です。上の対角項はこの曲線のものです。`,
  stage: (s: number, of: number, pivot: string) =>
    s === 0
      ? `消去前の連立方程式（消去は全部で ${of} 段階）。`
      : `第 ${s}/${of} 段階の後。第 ${s + 1} 行から第 ${s} 行の (1/${pivot}) 倍を引きました。`,
  stepBack: '消去を1段階戻す',
  stepOn: '消去を1段階進める',
  play: '消去を再生する',
  pause: '一時停止',
  reduced: '動きを減らす設定のためアニメーションは止めています。ボタンで1段階ずつ進めてください。',
  openOfClosed: (n: number, k: number) =>
    `これは閉曲線です。段階2と3は同じ n = ${n} の開曲線（節点 ${k}）についての説明です。`,
  noOpen: '開曲線には n ≥ 3 が必要で、この n には開曲線の連立方程式がありません。',
  s3Intro:
    '最後の行の未知数は1つで、その上の各行では新しい未知数が1つずつ増えるだけです。下から順に',
  s3Closed:
    '論文の対角項を使うと、すべての mᵢ が閉じた式で得られます。k ≥ 4 では式(7)〜(14)、k = 1、2、3 では式(18)〜(34)（印刷の誤りは訂正済み）。この曲線の厳密解と比べると',
  s3Caption: 'mᵢ の後退代入、厳密解、論文の閉じた式',
  backCol: '後退代入',
  exactCol: '厳密解',
  formCol: '閉じた式',
  diffCol: '閉じた式 − 厳密解',
  s3NoForm: 'n < 5 では論文に閉じた式はありません。',
  s3Ends: '端の近くでは対角項が 5、19/5、71/19 でまだ 2 + √3 になっておらず、mₖ は小さくなります。',
  endsCaption: '端に近い mₖ の論文の値、この曲線の値、長い曲線の極限',
  endCol: '節点 k',
  printedCol: '論文',
  hereCol: (n: number) => `厳密解（n = ${n}）`,
  limitCol: '極限（n → ∞）',
  s4Intro: '閉曲線には端がありません。係数行列は巡回行列で、対角が 4、その両隣と両隅が 1 です。',
  s4R: '論文は次の量を使って解きます。',
  s4Mk: 'これから次が得られます（式(39)）。',
  s4Sym: 'どの行も自分の節点から見ると同じ形なので、変化は k について厳密に対称です（式(41)）。',
  symCaption: 'mₖ₊ⱼ と mₖ₋ⱼ の比較',
  jCol: '距離 j',
  plusCol: 'mₖ₊ⱼ の値',
  minusCol: 'mₖ₋ⱼ の値',
  differenceCol: '差',
  closedCol: (n: number) => `閉曲線（n = ${n}）`,
  openCol: 'この開曲線',
  s4Here: (mk: string) => `この閉曲線では mₖ = ${mk}。`,
  s4Open: (n, k, kind, pct) =>
    `${
      kind === 'middle'
        ? 'この曲線は開曲線ですが、k が中央の節点なので両端の影響が等しく、やはり対称です。'
        : kind === 'none'
          ? `この曲線は開曲線で、P${subscript(k)} は端の隣にあります。その側には Q${subscript(k)} の写しである Q${subscript(2 * k < n ? 0 : n)} しかない（Q₀ = Q₁、Qₙ = Qₙ₋₁）ので、比べる対はありません。`
          : kind === 'nearly'
            ? `この曲線は開曲線で、k から両端までの距離が違うため対は異なりますが、差は最大でも mₖ の ${pct} % で、ほぼ対称です。`
            : `この曲線は開曲線で、近い方の端がその側を引き止めるため、対の差は mₖ の ${pct} % に達し、ほぼ対称とはいえません。`
    }閉曲線の列は n = ${n}、k = ${k} の閉曲線の値で、閉曲線は k がどこにあっても対称です。`,
  fig3: '論文の図3（閉曲線）を表示する',
};

// ----------------------------------------------------------------------------------------------

const influence: T['influence'] = {
  title: '影響行列',
  intro:
    '行 k は節点 Pₖ の単位移動、列 i は制御点 Qᵢ で、各セルはいま表示している曲線の係数 mᵢ（ΔQᵢ = mᵢ ΔPₖ）です。行をクリックまたはタップするとその節点を選択します。行列にフォーカスがあるときは ↑ と ↓ で行を移り、Home と End で最初と最後の行に、← と → で行の中を移ります。セルを指すかタップすると、その値を行列の下に表示します。カラーバーの下のグラフは選択した行を描きます。',
  mapLabel: (curve: 'open' | 'closed', knots: number) =>
    `${curve === 'open' ? '開曲線' : '閉曲線'}（節点 ${knots} 個）の影響行列。行が節点、列が制御点`,
  row: (k: number, moved: boolean, selected: boolean) =>
    `行 P${subscript(k)}${moved ? '（移動した節点）' : ''}${selected ? '（選択中）' : ''}`,
  full: (cells: number, smallest: string) =>
    `${cells} 個のセルのどれも 0 ではありません（|mᵢ| の最小は ${smallest}）。逆行列は密で、どの節点もすべての制御点を動かします。`,
  exactZeros: (exact, cells, end, pinned) =>
    `${cells} 個のセルのうち ${exact} 個は丸めではなく厳密に 0 です。${spaced(END_NAMES[end])}の端点条件により ${pinned.map((i) => pinText(end, i)).join('、')} となるので、ほかの節点は ${pinned.map((i) => `Q${subscript(i)}`).join(' と ')} を動かしません。`,
  zeros: (count: number, cells: number) =>
    `${cells} 個のセルのうち ${count} 個は倍精度で 0 です（節点から遠すぎて表せません）。`,
  others: (smallest) =>
    `ほかのセルはどれも 0 ではありません（|mᵢ| の最小は ${smallest}）。それらを除けば、どの節点もすべての制御点を動かします。`,
  band: (k: number, ratio: string, r: string) =>
    `行 P${subscript(k)} では対角から 1 つ離れるごとに m が ${ratio} 倍になります（r = √3 − 2 = ${r}）。指数的に減衰する帯です。`,
  endsOpen: (
    first: [number, string] | null,
    last: [number, string] | null,
    k: number,
    mk: string,
  ) => {
    const own = (e: [number, string]) =>
      `P${subscript(e[0])} は自分の Q${subscript(e[0])} を ${e[1]} 倍動かし`;
    const ends = [first, last].filter((e): e is [number, string] => e !== null);
    return ends.length === 0
      ? '端の行は表示範囲の外にあります。'
      : `端では行が異なります。${ends.map(own).join('、')}ます（行 P${subscript(k)} では m${subscript(k)} = ${mk}）。`;
  },
  endsClosed: (mk: string) =>
    `閉曲線には端がありません。各行は上の行を 1 列ずらしたもので、ループを一周します（対角は mₖ = ${mk}）。`,
  window: (r0: number, r1: number, c0: number, c1: number, knots: number) =>
    `長い曲線（節点 ${knots} 個）なので、選択した節点のまわりの行 P${subscript(r0)} … P${subscript(r1)} と列 Q${subscript(c0)} … Q${subscript(c1)} を表示しています。`,
  legend: (top: string) =>
    `mᵢ は青が正、赤が負、灰色がちょうど 0。色が濃いほど |mᵢ| が大きい（対数目盛、10⁻⁴ … ${top}、${top} はここでの最大値）`,
  live: (k, cells, more, largest) =>
    `行 P${subscript(k)}。${cells}${more > 0 && largest ? `。ほかに ${more} 個のセルがあり、${largest[1] === '0' ? 'どれも 0 です' : `絶対値の最大は |m${subscript(largest[0])}| = ${largest[1]} です`}` : ''}。`,
  separator: '、',
  none: '節点が選択されていません。行をクリックまたはタップすると、その係数をここに表示します。',
  readout: (k, i, value, zero) =>
    `セル P${subscript(k)}、Q${subscript(i)}：m${subscript(i)} = ${value}${zero === 'exact' ? `（端点条件による厳密な 0 で、P${subscript(k)} は Q${subscript(i)} を動かしません）` : zero === 'underflow' ? '（倍精度で 0、小さすぎて表せません）' : `、つまり ΔQ${subscript(i)} = ${value} ΔP${subscript(k)}`}。`,
  readoutHint:
    'セルを指すかタップするか、行列にフォーカスを置いて ← と → を押すと、その値をここに表示します。',
  profileTitle: (k) =>
    `行 P${subscript(k)} のグラフ：i に対する |mᵢ|（対数目盛、▲ 正、▼ 負、○ ちょうど 0）`,
  profileLabel: (k, from, to) =>
    `行 P${subscript(k)} のグラフ：i = ${from} … ${to} の |mᵢ|（対数目盛）`,
  profileAxis: '番号 i',
};

// ----------------------------------------------------------------------------------------------

const decay: T['decay'] = {
  magnify: '変化を拡大',
  factor: (m: number) => `×${m}`,
  percent: (value: string) => `${value} %`,
  badge: (m: number) => `変化 ×${m}`,
  note: (m: number) =>
    m === 1
      ? '各セグメントの数字は、そのセグメントの最大の動き Dᵢ を、この移動での最大値に対する百分率で示したものです。図は実寸です。'
      : `移動後の曲線と制御点（緑）は、移動した節点の隣より先の変化を${m}倍に拡大して描いています（実寸ではありません）。Qₖ₋₁、Qₖ、Qₖ₊₁ は真の位置に描くので、曲線は移動した節点を通ります。また、どの制御点も Qₖ の実際の移動量より遠くには描きません。節点は元の位置のままで、数値はすべて真の値です。`,
};

// ----------------------------------------------------------------------------------------------

const exercise: T['exercise'] = {
  title: '予想してから確かめる',
  intro:
    '理解を確かめましょう。ページが移動を用意し、その結果を隠します。予想してから、答えを図の上で確かめてください。得点はこのページの中だけにあり、どこにも送られず保存もされません。',
  setLabel: '演習セット',
  sets: { basics: '基本（開曲線）', closed: '閉曲線', beyond: '論文の先へ：次数とパラメータ' },
  start: '演習を始める',
  leave: '演習をやめる',
  again: '最初から',
  progress: (set, i, total) => `${set}　全${total}問中の第${i}問`,
  move: (curve, n, k, dx, dy, end) =>
    `${curve === 'open' ? '開曲線' : '閉曲線'}${end === 'natural' ? '（自然端）' : end === 'not-a-knot' ? '（not-a-knot 端）' : ''}、n = ${n}。節点 P${subscript(k)} を ΔP = (${dx}, ${dy}) だけ動かします。確かめるまで、移動後の曲線と表とグラフは隠してあります。`,
  ask: {
    where: (i) =>
      `制御点 Q${subscript(i)} はどこへ動くでしょうか。図の上の輪を予想の位置までドラッグするか、輪にフォーカスして矢印キーで動かしてください（Shift で10倍）。Enter で確かめます。`,
    sign: (i) => `乗数 m${subscript(i)} の符号はどちらでしょうか。`,
    segment: (k, next, limit) =>
      `節点 P${subscript(k)} から P${subscript(next)} の方へ（番号が増える向きに）進んで、相違量 Dᵢ が最大値の ${limit} % を初めて下回るのはどの曲線セグメントでしょうか。曲線セグメント i は節点 Pᵢ から Pᵢ₊₁ までで、図に番号を示してあります（番号をタップすると選べます）。`,
    distance: (k) => `制御点 Q${subscript(k)} は |ΔP| の何倍動くでしょうか（±0.01 以内なら正解）。`,
    degree: (local) =>
      `この曲線を、同じ節点を通る次数 2、3（論文）、5 の一様Bスプラインで描き、同じ移動をします。${local === 'most' ? '最も局所的な次数、つまり |ΔP| の 1 % を超えて動く曲線セグメントが最も少ない' : '最も局所的でない次数、つまり |ΔP| の 1 % を超えて動く曲線セグメントが最も多い'}のはどれでしょうか。`,
    spacing: (k) =>
      `節点のパラメータを、論文の等間隔ではなく弦長（|Pᵢ₊₁ − Pᵢ| に比例する間隔）にします。P${subscript(k)} の近くで、隣り合う ΔQ の比は √3 − 2 ≈ −0.268 のまま（どの比も ±0.02 以内）でしょうか、それとも変わるでしょうか。`,
  },
  choiceLabel: { degree: '次数', spacing: '1 段ごとの比' },
  choices: {
    degree: (d) => (d === '3' ? '3 次（論文）' : `${d} 次`),
    spacing: (c) => (c === 'stays' ? '約 −0.268 のまま' : '段ごとに変わる'),
  },
  pickChoice: 'まず答えを一つ選んでください。',
  theAnswer: '✓ 答え',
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
  moveFirst:
    'まず輪を予想の位置へ動かしてください。ドラッグするか、輪にフォーカスして矢印キーで動かします。',
  locked:
    '問題に答えている間は、隠した移動を変えたり見せたりする操作は使えません。使うには、答えを確かめるか演習をやめてください。',
  badSegment: (text, first, last) =>
    `「${text}」は曲線セグメントの番号ではありません。${first}から${last}までの整数を指定してください。`,
  badNumber: (text) => `「${text}」は数ではありません。1.5 のように指定してください。`,
  right: '正解です。',
  wrong: '惜しい、不正解です。',
  whereResult: (label, x, y, error, percent) =>
    `本当の ${label} は (${x}, ${y}) です。予想との距離は ${error} で、移動量の ${percent} % です（移動量の 20 % 以内、または画面上で 12 ピクセル以内なら正解）。`,
  whereWhy: (k, i, m, against) =>
    `理由。ΔQ${subscript(i)} = m${subscript(i)} ΔP で m${subscript(i)} = ${m} です。${against ? `最も動く Q${subscript(k)} の隣は ΔP と逆向きに、|ΔQ${subscript(k)}| の約 0.268 倍だけ動きます（1段ごとの比は √3 − 2）。` : 'ここでは ΔP と同じ向きに動きます。'}`,
  signResult: (i, m) => `m${subscript(i)} = ${m}。`,
  signWhy:
    '理由。k から離れるごとに乗数は前の約 √3 − 2 ≈ −0.268 倍になるので、符号は ＋、−、＋、− と交互に変わります。',
  segmentResult: (segment, D, previous, limit) =>
    `${limit} % を初めて下回るのは曲線セグメント ${segment} で、D = ${D} % です（その前は ${previous} %）。`,
  separator: '、',
  segmentWhy: (path, first, then, limit) =>
    `理由。曲線セグメント k から先の相違量は ${path} です。最初の一歩は ×${first} で、0.268 ではありません。セグメント k は動かした節点そのものを含み、次のセグメントには動かない2つの節点の間の揺れしかないからです。その先は1つごとに前の約 2 − √3 ≈ 0.268 倍になり（ここでは ×${then}）、すぐに ${limit} % を下回ります。`,
  distanceResult: (k, ratio, error) =>
    `|ΔQ${subscript(k)}| / |ΔP| = ${ratio} です。答えとの差は ${error} です。`,
  distanceWhy: {
    paperEnd: (k, end, other) =>
      `理由。端では Q${subscript(end)} = Q${subscript(k)} なので、行 P${subscript(k)} は 5ΔQ${subscript(k)} + ΔQ${subscript(other)} = 6ΔP になります。ΔQ${subscript(other)} ≈ (√3 − 2)ΔQ${subscript(k)} とおくと m${subscript(k)} ≈ 6 / (3 + √3) = 3 − √3 ≈ 1.268（論文の 90/71）で、両側に隣がある内部の節点の √3 ≈ 1.732 より小さくなります。`,
    otherEnd: (k) =>
      `理由。P${subscript(k)} は端の隣にあり、端の行は論文の重ねた制御点ではなく端の条件で決まります。そのため m${subscript(k)} は論文の端の 3 − √3 ≈ 1.268 とも、内部の節点の √3 ≈ 1.732 とも違います。`,
    inner: (k, before, after) =>
      `理由。行 P${subscript(k)} は ΔQ${subscript(before)} + 4ΔQ${subscript(k)} + ΔQ${subscript(after)} = 6ΔP です。両隣を ≈ (√3 − 2)ΔQ${subscript(k)} とおくと 2√3 ΔQ${subscript(k)} = 6ΔP となり、m${subscript(k)} ≈ √3 ≈ 1.732 です。`,
  },
  degreeCount: (d, changed) => `${d} 次：${changed}`,
  degreeResult: (d, local, counts, segments) =>
    `${local === 'most' ? '最も局所的な' : '最も局所的でない'}のは ${d} 次です。|ΔP| の 1 % を超えて動いた曲線セグメント（全 ${segments}）：${counts}。`,
  degreeRatio: (d, ratio) => `${d} 次 ${ratio}`,
  degreeWhy: (ratios) =>
    `理由：移動した節点から 1 段離れるごとに、変化は次数ごとの比（オイラー・フロベニウス多項式の根）倍になります：${ratios}。次数が高いほど曲線はなめらかで、1 段ごとに残る変化が大きく、局所性は低くなります。開曲線の端の近くでは端の条件が数を変えます。`,
  ratioItem: (to, from, ratio) => `m${subscript(to)}/m${subscript(from)} = ${ratio}`,
  spacingResult: (k, stays, ratios, worst, tolerance) =>
    `弦長パラメータでは、P${subscript(k)} の近くの比は ${ratios} です。√3 − 2 ≈ −0.268 との差は最大 ${worst} で、${stays ? `±${tolerance} 以内：比は保たれます` : `±${tolerance} を超えます：比は変わります`}。`,
  spacingWhy: (stays, end) =>
    `${
      stays
        ? '理由：この節点の弦はすべて同じ長さなので、弦長パラメータは等間隔、つまり論文の一様パラメータと同じになり、1 段ごとの比も √3 − 2 のままです'
        : '理由：弦の長さがまちまちだとパラメータの間隔が違い、連立方程式の各行も節点ごとに違うので、比も変わります。√3 − 2 は等間隔のときの値です'
    }（乗数は節点自身のパラメータでの線形応答${stays ? '' : 'で、実際の移動ではパラメータも変わります'}${end === 'natural' ? '。論文の端には弦長版がないので自然端' : end === 'not-a-knot' ? '。not-a-knot 端' : ''}）。`,
  score: (correct, total) => `得点 ${total}問中 ${correct}問正解`,
  done: (correct, total) =>
    `終了です。${total}問中 ${correct}問正解でした。最初からやり直すか、別のセットを選ぶか、演習をやめて図を自由に動かしてください。`,
  noQuestion: (set, i) => `セット「${set}」の第${i}問は曲線に合わないので飛ばします。`,
  room: {
    send: '送信',
    sent: '送信しました。先生が答えを明かすまでは、答えを変えて送り直せます。',
    waiting: '先生が問題を出すのを待っています。',
    over: 'このセットは終わりました。先生が次のセットを始めるかもしれません。',
    unanswered: 'この問題には答えを送っていません。',
    distanceTruth: (k, ratio) => `答えは |ΔQ${subscript(k)}| / |ΔP| = ${ratio} です。`,
  },
  file: {
    set: '問題セット',
    question: (i) => `第${i}問`,
    tooLong: (length, max) => `問題セットは${length}文字あります。読めるのは${max}文字までです。`,
    notJson: '問題セットが JSON ではありません。括弧、カンマ、引用符を確かめてください。',
    notObject:
      '問題セットは JSON のオブジェクト { "version": 1, "title": …, "questions": […] } にしてください。',
    badFormat: (got) =>
      `問題セットの format は "knotshift-exercises" にしてください（${got} とあります）。`,
    badVersion: (got) => `問題セットの version は 1 にしてください（${got} とあります）。`,
    badTitle: (max, got) =>
      `問題セットには title（1〜${max}文字の文字列）が必要です（${got} とあります）。`,
    badId: (got) =>
      `問題セットの id は英数字・-・_ の1〜40文字にしてください（${got} とあります）。`,
    badMastery: (got) =>
      `問題セットの mastery は0〜100のパーセントにしてください（${got} とあります）。`,
    badQuestions: (max, got) =>
      `問題セットの "questions" には1〜${max}問のリストが必要です（${got} とあります）。`,
    unknownKey: (where, key, known) =>
      `${where}：「${key}」という項目はありません。項目は ${known} です。`,
    notQuestion: (where) => `${where}はオブジェクト { "kind": …, "figure": … } にしてください。`,
    badKind: (where, got, known) =>
      `${where}：kind は ${known} のどれかにしてください（${got} とあります）。`,
    badFigure: (where) =>
      `${where}：figure は { "preset": 名前 } か { "curve": "open" または "closed", "knots": [[x, y], …] } にしてください。`,
    presetAndKnots: (where) =>
      `${where}：figure に preset と knots の両方があります。どちらか一方にしてください。`,
    unknownPreset: (where, got, known) =>
      `${where}：プリセット ${got} はありません。プリセットは ${known} です。`,
    badCurve: (where, got) =>
      `${where}：curve は "open" か "closed" にしてください（${got} とあります）。`,
    badKnots: (where, min, max, got) =>
      `${where}：knots は${min}〜${max}個の点 [x, y] のリストにしてください（${got} とあります）。`,
    badKnot: (where, j, got) =>
      `${where}：節点 ${j} は有限の数2つの [x, y] にしてください（${got} とあります）。`,
    badEnd: (where, got, known) =>
      `${where}：end は ${known} のどれかにしてください（${got} とあります）。`,
    tooFewForEnd: (where, end, min, count) =>
      `${where}：${end} の端には節点が${min}個以上必要です（この図は${count}個です）。`,
    noMove: (where) => `${where}：独自の図には移動 k（節点）と d（ΔP、[dx, dy]）が必要です。`,
    badK: (where, lo, hi, got) =>
      `${where}：k は曲線の節点 ${lo}…${hi} にしてください（${got} とあります）。`,
    badD: (where, got) =>
      `${where}：d は ΔP を [dx, dy]（有限の数2つ、両方0ではない）で書いてください（${got} とあります）。`,
    badLimit: (where, got) =>
      `${where}：limit は最大の Dᵢ に対する0と1の間の割合（例 0.04）にしてください（${got} とあります）。`,
    limitNotSegment: (where) => `${where}：limit を取るのは区間の問題だけです。`,
    localNotDegree: (where) => `${where}：local を取るのは次数の問題だけです。`,
    badLocal: (where, got) =>
      `${where}：local は "most"（最も局所的）か "least"（最も局所的でない）にしてください（${got} とあります）。`,
    badWords: (where, max) => `${where}：words は${max}文字までの文字列にしてください。`,
    unsolvable: (where, why) => `${where}：この図は解けません（${why}）。`,
    noAnswer: {
      where: (where) =>
        `${where}：位置の問題には曲線上の Q_{k+1} が必要です。別の k（または閉曲線）を選んでください。`,
      sign: (where) =>
        `${where}：符号の問題には曲線上の Q_{k+2} が必要です。端から離れた k を選んでください。`,
      segment: (where, limit) =>
        `${where}：節点 k の後に、最大の Dᵢ の ${limit} % を下回る区間がありません。別の k か大きい limit を選んでください。`,
      distance: (where) => `${where}：この移動には答えがありません。`,
      degreeTie: (where, local, counts) =>
        `${where}：${local === 'most' ? '最も局所的' : '最も局所的でない'}次数が二つ並び（1 % を超えて動いた曲線セグメント：${counts.map(([d, c]) => `${d} 次：${c}`).join('、')}）、答えが一つに決まりません。"local": "${local === 'most' ? 'least' : 'most'}" で逆を問うか、開曲線の端に近い節点を動かしてください。`,
      degreeFew: (where, degree, fewest) =>
        `${where}：${degree} 次には節点が ${fewest} 個以上必要です。図の節点を増やしてください。`,
      spacingSteps: (where) =>
        `${where}：パラメータの問題は k の両側で 2 段ずつ比を測ります。開曲線の端まで両側に節点が 2 個ずつある k を選んでください（閉曲線は節点 6 個以上）。隣り合う節点が同じ位置にあってもいけません。`,
      spacingEnd: (where, off) =>
        `${where}：k が端に近すぎて、一様パラメータでもそこでの比が −0.268 から最大 ${off} ずれます。パラメータの問題になるよう、端から離れた k を選んでください。`,
      spacingClose: (where, worst) =>
        `${where}：弦長パラメータでの比と −0.268 の差は最大 ${worst} で、許容差 0.02 に近すぎて判定できません。弦がはっきり等しいか、はっきり不ぞろいな節点を選んでください。`,
    },
    repeats: (where, earlier) =>
      `${where}は第${earlier}問と同じ移動を問うので、第${earlier}問の答え合わせで答えが見えてしまいます。`,
    fetchFailed: (url, why) => `問題セット ${url} を取得できませんでした（${why}）。`,
    otherOrigin: (url) =>
      `問題セットはこのページと同じサイトから読み込んでください。${url} は別のサイトです。`,
  },
};

// ----------------------------------------------------------------------------------------------

/** 授業（プレゼン表示で、クリッカーで進める段階）。 */
const lesson: TeachMessages['lesson'] = {
  lesson: '授業',
  prev: '前の段階',
  next: '次の段階',
  fullscreen: '全画面',
  fullscreenHelp: '全画面表示（F キー）。Escape キーで戻ります。',
  position: (step, of, name) => `段階 ${step} / ${of}：${name}`,
  keys: 'PageDown・→・スペース：次の段階、PageUp・←：前の段階、F：全画面。',
  badStep: '「lesson=」には段階の番号（0, 1, 2 …）を指定してください。最初の段階から始めます。',
  badSteps: (text, known) =>
    text === ''
      ? `「lesson-steps」に段階がありません。段階は ${known} です。`
      : `授業の段階「${text}」はありません。段階は ${known} です。`,
  steps: {
    move: '論文の移動',
    x10: '変化を10倍',
    x100: '変化を100倍',
    why1: 'なぜ（1）動かした節点から離れると',
    why2: 'なぜ（2）前進消去',
    why3: 'なぜ（3）後退代入',
    why4: 'なぜ（4）閉曲線',
    influence: '影響の表',
    exercise: '予想してから確かめる',
  },
};

/** Every string of the teaching parts, in Japanese. */
const degrees: T['degrees'] = {
  title: '次数の比較',
  intro:
    '図と同じ節点、同じ移動を、節点を通る次数 2、3（論文の次数）、5 の一様Bスプラインで描きます。次数が高いほど滑らかで、局所性は弱くなります。移動した節点から一歩離れるごとに、変化がより多く残ります。',
  none: '図の節点を動かすと、次数ごとに変化がどこまで広がるかを比べられます。',
  control:
    'この比較は節点の移動についてです。「ドラッグ：節点」を選んで節点を動かすと、次数を比べられます。',
  panel: (d) => (d === 3 ? '次数 3（論文）' : `次数 ${d}`),
  ratio: (r) => `1 歩ごとの比 ${r}`,
  changed: (count, of) => `${of} 区間のうち ${count} 区間が 1\u00a0% を超えて変化`,
  ends: (end) => `開曲線の端：${END_NAMES[end]}`,
  tooFew: (d, fewest) => `次数 ${d} には節点が ${fewest} 個以上必要です。`,
  stretch: (from, to, of) =>
    `長い曲線：${of.toLocaleString('ja')} 個の節点のうち、節点の周りの P${subscript(from)} … P${subscript(to)} を比べます（どの次数の変化も 1e−16 未満になる所で切っています）。`,
  label: (d, changed) =>
    `次数 ${d}：移動前（実線）と移動後（破線）の曲線${changed ? `。${changed}` : ''}。`,
  key: '実線：移動前、破線：移動後、網掛け：|ΔPₖ| の 1 % を超えて動いた区間。',
};

export const jaTeach: TeachMessages = { why, influence, decay, exercise, lesson, degrees };
