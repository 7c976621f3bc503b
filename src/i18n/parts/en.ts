import type { Curve, End, Erratum } from '../../spline/index.ts';
import type { Spacing } from '../../spline/spacing.ts';
import { choice, END_LABELS, END_NAMES, type Setting, SPACING_NAMES, subscript } from '../en.ts';

// The strings of the widget's parts that come in chunks of their own (the tables, the plots,
// the findings and errata panels, the export menu): they come with the first such part a
// widget shows, so a figure-only element carries none of them. Same rules as ../en.ts.

/** Every string of the parts in chunks, in English. */
export const enParts = {
  /** A bad `lock=` (src/parts/toolbar/lock.ts). */
  lock: (value: string, known: string) => `lock takes a comma list of ${known} (got "${value}").`,
  /** The "Ends compared" view under Table 1 (issue 11). */
  ends: {
    summary: 'Ends compared: m and D under the three end conditions',
    names: END_LABELS,
    note: (k: number, paper: string, natural: string, notAKnot: string, limit: string) =>
      `For a move of knot P${subscript(k)}: m${subscript(k)} = ${paper} with the paper's ends, ${natural} natural, ${notAKnot} not-a-knot. ` +
      `At k = 1 the paper's end gives 3 − √3 = ${limit} on a long curve; the natural end gives exactly 1 (Q₁ = P₁).`,
    mCaption: (k: number) => `Multipliers mᵢ near k = ${k}`,
    dCaption: (k: number) => `Segment differences Dᵢ near k = ${k}`,
  },
  /**
   * The full toolbar's own controls (view/toolbar/fullControls.ts, the export menu's chunk): they
   * come with it, so a figure-only element carries none of these words.
   */
  fullControls: {
    editMenu: 'Edit curve',
    endHelp:
      "The open curve's end condition: the paper's (Q₀ = Q₁), natural (no curvature at the end knots) or not-a-knot.",
    compareHelp:
      'Also draw the Catmull–Rom spline through the same knots, before and after the move.',
    degreeHelp:
      "The B-spline's degree: the paper's is 3 (cubic). Other degrees interpolate at the same knots (scipy's not-a-knot ends on an open curve).",
    spacingHelp:
      "The knots' parameters: uniform (the paper's), chord length or centripetal (recomputed when a knot moves, as a CAD tool does).",
    addStart: 'Add at start',
    addStartHelp: 'Extends the open curve before its first knot.',
    addEnd: 'Add at end',
    addEndHelp: 'Extends the open curve after its last knot.',
    addHelp:
      'Adds a knot on the segment after the selected knot (double-click the curve to add one there).',
    commitHelp: 'Makes the moved curve the new “before” (Enter on a knot).',
    layerNames: {
      polygons: 'control polygons',
      labels: 'knot labels Pₖ',
      'q-labels': 'control point labels Qᵢ',
      band: 'bands (Dᵢ)',
      before: 'curve before the move',
      arrows: 'ΔQ arrows',
    },
    dragNames: { knot: 'knot points', control: 'control points' },
  },
  /** Visible strings of the tables. */
  tables: {
    /**
     * Beyond the uniform cubic (issue 27), above Table 1: these tables are the cubic's, and the
     * figure's degree has its own limit (mₖ far from the ends, and the ratio λ per step).
     */
    degreeNote: (degree: number, spacing: Spacing, mk: string, lambda: string) =>
      `The figure is degree ${degree} with ${SPACING_NAMES[spacing]} spacing; Tables 1 and 2 are the paper's uniform cubic (mₖ → √3, ratio √3 − 2). At degree ${degree}, uniform, far from the ends mₖ → ${mk} and each step multiplies |ΔQ| by λ = ${lambda}` +
      (spacing === 'uniform' ? '.' : '; with this spacing the ratio varies from knot to knot.'),
    caption1: (m: Setting & { n: number }) =>
      `Table 1 — ΔQᵢ = mᵢ ΔPₖ (${m.curve}, n = ${m.n}, k = ${m.k})`,
    caption2: (m: Setting & { n: number }) =>
      `Table 2 — segment differences Dᵢ (${m.curve}, n = ${m.n}, k = ${m.k})`,
    empty: 'Drag a knot (or Tab to one and press an arrow key) to fill the tables.',
    head1: ['i', 'exact mᵢ', 'printed', 'paper formula', 'measured'],
    head2: ['i', 'exact Dᵢ', 'printed', 'from printed Table 1', 'paper formula', 'measured'],
    /** Control mode: this move of Q_k, and the knot move of P_k beside it. */
    caption1Control: (m: Setting & { n: number }) =>
      `Table 1 — ΔQᵢ = mᵢ ΔQₖ: moving control point Qₖ (${m.curve}, n = ${m.n}, k = ${m.k})`,
    caption2Control: (m: Setting & { n: number }) =>
      `Table 2 — segment differences Dᵢ of moving Qₖ, beside those of moving knot Pₖ (${m.curve}, n = ${m.n}, k = ${m.k})`,
    emptyControl: 'Drag a control point (a + mark) to fill the tables.',
    /** Control mode's own column heads; the others are head1's and head2's. */
    headControl: ['ΔQᵢ ÷ ΔQₖ', 'Dᵢ ÷ |ΔQₖ|, moving Qₖ', 'Dᵢ ÷ |ΔPₖ|, moving knot Pₖ instead'],
    more: (count: number, bound: string) => `… ${count} more rows, all below ${bound}`,
    differs: (
      printed: string,
      exact: string,
      formula: string | null,
      slip: boolean,
      rounded = '—',
      sqrt3 = false,
    ) =>
      slip
        ? `Printed ${printed}, exact ${exact}. The paper's own formula gives ${formula ?? '—'}, which rounds to ${rounded}: the print does not follow from it here${sqrt3 ? ' (1.7321 is √3 itself, rounded)' : ''}.`
        : `Printed ${printed}, exact ${exact}. The paper computed its tables from approximate closed forms (the eliminated diagonal taken as 2 + √3 from row 4 on), which give ${formula ?? '—'}.`,
    noPaper: 'The paper gives no formula for so few knots.',
    /**
     * Under a table whose measured column shows fewer than 6 decimals (`decimals`, −1 for none):
     * why, with the rounding noise of this figure and move (`noise`, `scale`, `move` formatted).
     */
    measuredDigits: (decimals: number, noise: string, scale: string, move: string) =>
      `Measured values show ${decimals < 0 ? 'no digits' : `${decimals} decimal${decimals === 1 ? '' : 's'}`} here, only those that are significant: the figure's coordinates (up to ${scale}) carry rounding in their 16th digit, which this move of ${move} magnifies to as much as ${noise} in mᵢ and Dᵢ.`,
    /** Title of a "from printed Table 1" cell: what the number is. */
    fromPrintedHelp:
      'Dᵢ computed (exactly, as the max of a cubic) from the 4-decimal mᵢ of the printed Table 1, completed by the end conditions or the symmetry about k.',
    /**
     * Why a printed D differs from the exact one: Table 2 was computed from the rounded Table 1.
     * `slips` lists Table 1's entries of this segment that differ from the exact mᵢ rounded, as
     * "m₅ = −0.4643 (exact −0.4641)".
     */
    fromTable1: (printed: string, fromPrinted: string, exact: string, slips: string[]) =>
      `Printed ${printed}; from the printed Table 1 ${fromPrinted}; exact ${exact}. The paper computed Table 2 from the 4-decimal mᵢ of its Table 1, not from exact values, ` +
      (slips.length
        ? `and Table 1 prints ${slips.length > 1 ? `${slips.slice(0, -1).join(', ')} and ${slips.at(-1)}` : slips[0]} for this segment's control points.`
        : 'and their rounding alone moves this Dᵢ in the 4th decimal.'),
    /** One entry of `fromTable1`'s list. */
    slip: (i: number, printed: string, exact: string) =>
      `m${subscript(i)} = ${printed} (exact ${exact})`,
    /**
     * The check under Table 2: how many printed Dᵢ each candidate reproduces, in this table and in
     * Tables 2(a) and 2(b) together (`all` when D from the printed Table 1 reproduces every one).
     */
    provenance: (
      here: { from: number; exact: number; total: number },
      both: { from: number; exact: number; total: number },
      all: boolean,
    ) =>
      `Dᵢ computed from the printed Table 1 reproduces ${here.from} of ${here.total} printed values here (${both.from} of ${both.total} in Tables 2(a) and 2(b)); the exact Dᵢ reproduce ${here.exact} of ${here.total} (${both.exact} of ${both.total}).` +
      (all ? ' So Table 2 was computed from the rounded Table 1, its slips included.' : ''),
    /** The switch that adds the paper's columns (printed, from printed Table 1, formula). */
    checkPaper: 'Check the paper: printed values and formulas',
    /** Table 2's column when the Catmull–Rom comparison is on. */
    crHead: 'Catmull–Rom Dᵢ',
    /**
     * Under Table 2 with the comparison on. `cr`: Catmull–Rom's non-zero Dᵢ in segment order,
     * formatted; `bChanged` of `segments` the B-spline changes; `third` its D three segments
     * away (null on a curve too short); `jump` Catmull–Rom's largest jump of C'' at a knot, at
     * P`at`; `bJump` the B-spline's (rounding).
     */
    compareNote: (
      cr: string[],
      segments: number,
      bChanged: number,
      third: string | null,
      jump: string,
      at: number,
      bJump: string,
    ) =>
      `Catmull–Rom changes ${cr.length} segment${cr.length === 1 ? '' : 's'} (${cr.join(', ')}); ` +
      `the B-spline changes ${bChanged === segments ? `all ${segments}` : `${bChanged} of ${segments}`}` +
      (third ? `, the third away by ${third}. ` : '. ') +
      `Catmull–Rom is only C¹: its second derivative jumps at the knots (largest jump here: ${jump}, at P${at}); ` +
      `the B-spline’s is continuous (largest jump ${bJump}: rounding).`,
    /** How d3-shape draws Catmull–Rom's open ends (catmullRom.ts). */
    crOpenEnds:
      'At an open end d3 draws Catmull–Rom as if the knot before the first were the second (P₀ = P₂), and likewise at the last.',
    /** Under Table 1: why its n differs from the knot count (the paper's indexing). */
    nNote: (curve: Curve, n: number, end: End = 'paper') =>
      curve === 'open'
        ? `n = ${n} is the paper’s: control points Q₀ … Q${subscript(n)} (${end === 'paper' ? `Q₀ = Q₁, Q${subscript(n)} = Q${subscript(n - 1)} by the end conditions` : `Q₀ and Q${subscript(n)} from the ${END_NAMES[end]} end condition`}), n − 1 knots P₁ … P${subscript(n - 1)}.`
        : `n = ${n} is the paper’s: control points Q₀ … Q${subscript(n)}, n + 1 knots P₀ … P${subscript(n)}.`,
  },

  /** Every user-visible string of the decay plot. */
  decayPlot: {
    xTitle: 'control point i',
    yTitle: '|mᵢ|',
    exact: 'exact mᵢ (▲ > 0, ▼ < 0)',
    measured: 'measured',
    reference: '√3 (2−√3)',
    referenceExp: '|i−k|',
    paper: 'paper’s formula',
    k: (k: number) => `k = ${k}`,
    curve: (curve: Curve, n: number, k: number) =>
      `${curve === 'open' ? 'Open' : 'Closed'} curve, n = ${n}, k = ${k}`,
    cyclic: '|i−k| is counted around the loop',
    window: (a: number, b: number, n: number) => `i = ${a} … ${b} of 0 … ${n}`,
    clipped: (count: number, lo: string) => `${count} values below ${lo} sit on the bottom edge`,
    empty: 'Move a knot to see the multipliers mᵢ.',
    /** Beyond the paper (issue 27): each degree's line (d = 2…5: λ = …), on a switch under the plot. */
    degreeToggle: 'Other degrees: each one’s line far from the ends (degree 2–5)',
    head: (curve: Curve, n: number, k: number) => `${curve} curve, n = ${n}, k = ${k}`,
    aria: (
      head: string,
      k: number,
      mk: string,
      near: string[],
      ratio: string | null,
      flips: boolean,
    ) =>
      `Multipliers |m_i| on a log scale, ${head}: m_${k} = ${mk}` +
      (near.length ? `; neighbours ${near.join(', ')} …` : '') +
      (ratio ? `, each about ${ratio} times the last` : '') +
      (flips ? ', alternating in sign.' : '.'),
  },

  /** Every user-visible string of the differences plot. */
  differencesPlot: {
    xTitle: 'segment i',
    yTitle: 'Dᵢ',
    exact: 'exact Dᵢ',
    adjacent: 'ends at knot k',
    over: 'Dᵢ > 1 (overshoot)',
    measured: 'measured',
    fourPercent: '4%',
    one: '100%',
    knot: (k: number) => `knot ${k}`,
    curve: (curve: Curve, n: number, k: number) =>
      `${curve === 'open' ? 'Open' : 'Closed'} curve, n = ${n}, k = ${k}`,
    window: (a: number, b: number, first: number, last: number) =>
      `segments i = ${a} … ${b} of ${first} … ${last}`,
    clipped: (count: number, lo: string) => `${count} values below ${lo} sit on the bottom edge`,
    overNote: (list: string) => `Moves more than the knot: ${list}`,
    overItem: (i: number, d: string) => `segment ${i} (D = ${d})`,
    empty: 'Move a knot to see the segment differences Dᵢ.',
    head: (curve: Curve, n: number, k: number) => `${curve} curve, n = ${n}, k = ${k}`,
    aria: (head: string, adjacent: string[], k: number, then: string[], away: number | null) =>
      `Segment differences D_i on a log scale, ${head}: ${adjacent.join(' and ')} next to knot ${k}` +
      (then.length ? `; then ${then.join(', ')} …` : '') +
      (away ? `; below 4% from ${away} segments away.` : '.'),
    /** The summary with the overshoot note appended as one more sentence. */
    ariaOver: (aria: string, note: string) => `${aria} ${note}.`,
  },

  /** Every user-visible string of the findings panel. */
  findingsPanel: {
    heading: 'What the paper found — with this curve’s numbers',
    prompt: 'Drag a knot to see the paper’s four findings stated with the numbers of this curve.',
    otherEnd:
      'The paper’s findings are for its own ends (Q₀ = Q₁): choose them under Ends to see them with this curve’s numbers, or compare the three conditions under Table 1.',
    listSeparator: ', ',
    emptyList: '—',
    erratumLink: 'See the erratum.',
    /** Issue 27: the heading while the curve is another degree or spacing (the findings restated). */
    headingDegree: (degree: number, spacing: Spacing): string =>
      `What the paper found, restated for degree ${degree} with ${SPACING_NAMES[spacing]} spacing — with this curve’s numbers`,
  },

  /** The errata panel. The errata's own texts come from src/spline in English: here they pass through. */
  errataPanel: {
    heading: 'Errata: each printed formula checked against an exact solve',
    intro:
      'Each check recomputes the printed and the corrected form against the exact solution of the linear system.',
    /** The summary of the collapsed list (it starts closed: issue 22). */
    show: (n: number) => `The ${n} errata, each with its check`,
    printed: 'Printed',
    corrected: 'Corrected',
    kind: { misprint: 'misprint', approximation: 'approximation' },
    /** Beside the kind of a slip in an intermediate step whose final result is right. */
    minor: 'intermediate step; the result is right',
    pending: 'Checking against the exact solve…',
    result: 'printed off by {printed}, corrected off by {corrected}',
    approximate: ' (the paper’s own approximation)',
    exact: ' (exact up to rounding)',
    failed: 'The check failed: {message}',
    /** The check line: what was compared, then the result. */
    checkLine: (measure: string, result: string) => `${measure}: ${result}`,
    where: (e: Erratum) => e.where,
    note: (e: Erratum) => e.note,
    /** What the check compared; `measure` is the library's English wording. */
    measure: (_e: Erratum, measure: string) => measure,
    /** The TeX of the printed and the corrected form (a translation must be in TEX_SOURCES). */
    printedTex: (e: Erratum) => e.printed,
    correctedTex: (e: Erratum) => e.corrected,
  },

  /** Visible strings of the export menu. */
  exportMenu: {
    caption: 'Caption',
    captionHelp:
      'Optional text under the saved figure’s key (Save SVG, Save PNG); new lines are kept, long ones wrap.',
    group: 'Export and import',
    svg: 'Save SVG',
    svgHelp: 'The figure as a standalone SVG file (opens in a browser or Inkscape).',
    png: 'Save PNG',
    pngHelp: 'The figure as a PNG image at twice its size.',
    csv: 'Save tables',
    csvHelp: 'Tables 1 and 2 as CSV, every row, full precision.',
    json: 'Save state',
    jsonHelp: 'The curve, its knots and the move as a JSON file you can load again.',
    load: 'Load state…',
    loadHelp: 'Opens a state file saved with “Save state”.',
    pngFailed: (why: string) => `The PNG could not be made: ${why}`,
    maybeNotSaved:
      'If no file was saved: this widget runs in a sandboxed frame, and browsers save files from one only when its sandbox attribute has allow-downloads.',
    readFailed: 'The file could not be read.',
    loadFailed: (why: string) => `This file could not be loaded: ${why} The figure is unchanged.`,
    /** A caption with a code point XML forbids (an SVG with one does not open): it is left out. */
    captionRefused: (code: string) =>
      `A caption cannot hold the character ${code} (XML forbids it, so an SVG file with it would not open); it was left out.`,
  },

  /** Why a state file (JSON) cannot be loaded: one sentence each, quoted in the load alert. */
  stateFile: {
    choice,
    tooLarge: (mb: number) => `The file is too large (over ${mb} MB).`,
    forbidden: (key: string) => `The file contains the forbidden key "${key}".`,
    notJson: 'The file is not valid JSON.',
    tooDeep: (max: number) =>
      `The file nests arrays or objects more than ${max} levels deep; a state file has 3.`,
    notObject: 'The file must hold one JSON object.',
    tooManyKeys: (max: number, known: string) =>
      `The file has more than ${max} keys; a state file has only ${known}.`,
    /** Not a failure: the file loads without its end condition. */
    endOpenOnly: (end: string) =>
      `The file’s end condition "${end}" was left out: an end condition applies to open curves only.`,
    unknownKey: (key: string, known: string) => `Unknown key ${key} in the file (known: ${known}).`,
    notState: (format: string) =>
      `This is not a knotshift state file (format must be "${format}").`,
    version: (got: string, reads: number) =>
      `The file is version ${got}; this page reads versions 1 to ${reads}.`,
    badCurve: (got: string) => `curve must be "open" or "closed" (got ${got}).`,
    knotsArray: 'knots must be an array of [x, y] pairs.',
    tooMany: (count: number, max: number) => `Too many knots: ${count} (at most ${max}).`,
    tooFew: (curve: Curve, min: number, count: number) =>
      `${curve === 'open' ? 'An open' : 'A closed'} curve needs at least ${min} knots (the file has ${count}).`,
    badK: (lo: number, hi: number, got: string) =>
      `k must be a whole number from ${lo} to ${hi} for this curve (got ${got}).`,
    dNeedsK: 'd (the move) needs k (the moved knot).',
    /** What a number belongs to: knot j, the move d, and the x or y of one of them. */
    knot: (j: number) => `Knot ${j}`,
    move: 'd',
    x: (what: string) => `The x of ${what.toLowerCase()}`,
    y: (what: string) => `The y of ${what.toLowerCase()}`,
    notPair: (what: string, got: string) => `${what} must be a pair [x, y] (got ${got}).`,
    tooLargeNumber: (what: string) => `${what} is too large to be a finite number.`,
    nanString: (what: string, got: string) =>
      `${what} is the string ${got}; JSON has no NaN or Infinity.`,
    notNumber: (what: string, got: string) => `${what} must be a number (got ${got}).`,
  },

  /** Why a PNG could not be made (quoted by exportMenu.pngFailed). */
  exportPng: {
    noSize: 'The SVG has no width and height in px.',
    cannotDraw: 'The browser could not draw the SVG as an image.',
    blockedByCsp:
      'This page’s Content-Security-Policy does not allow blob: images (Save PNG needs img-src blob:).',
    noCanvas: 'This browser has no 2D canvas.',
    noPng: 'The canvas gave no PNG.',
  },

  /** Visible strings of an exported figure. */
  exportSvg: {
    title: (s: Setting & { d: readonly [number, number] }, n: number) =>
      `knotshift — ${s.curve} curve, n = ${n}` +
      (s.k === null ? '' : `, knot P${s.k} moved by (${s.d[0]}, ${s.d[1]})`),
    desc: (link: string) =>
      'A uniform cubic B-spline before (solid) and after (dashed) moving one knot, control points ' +
      `before × and after + (Yamasaki & Aizawa, 1987). The state as a knotshift link: #${link}`,
  },

  /**
   * Sentence templates of the findings. `{name}`
   * is a number from the finding, `_{…}` a subscript; the panel fills them in.
   */
  findings: {
    centre: {
      interior:
        'Q_{{k}} moves the same way as P_{{k}}, m_{{k}} = {mk} times as far — about √3 = {sqrt3} (within 2%).',
      short:
        'Q_{{k}} moves the same way as P_{{k}}, m_{{k}} = {mk} times as far: on so short a loop not yet about √3 = {sqrt3} ({off}% off, more than 2%).',
      endStart:
        'Q_{{k}} moves the same way as P_{{k}}, but near the open end only m_{{k}} = {mk} times as far.',
      endMirror:
        'Q_{{k}} moves the same way as P_{{k}}, but near the open end only m_{{k}} = {mk} times as far; k = {k} mirrors k = {j}.',
      printedFraction:
        'For k = {j} the paper gives m_{{j}} ≈ {pnum}/{pden} = {printed}; for large n the exact value is {limit}.',
      printedDecimal:
        'For k = {j} the paper gives m_{{j}} ≈ {printed}; for large n the exact value is {limit}.',
    },
    symmetry: {
      closed:
        'A closed curve changes exactly symmetrically about k: the largest |m_{k−i} − m_{k+i}| is {asym}.',
      middle:
        'k = {k} is the middle knot of this open curve, so the change is exactly symmetric: the largest |m_{k−i} − m_{k+i}| is {asym}.',
      open: 'An open curve changes nearly symmetrically about k: the largest |m_{k−i} − m_{k+i}| is {asym}, {asymPct}% of m_{k} — within 2%, our rule for “nearly” (exactly 0 only for the middle knot).',
      lopsided:
        'So near the open end the change is not nearly symmetric: m_{{ileft}} = {mleft} against m_{{iright}} = {mright}, a gap of {asymPct}% of m_{k} (more than 2%), as Q_{0} = Q_{1} (or Q_{n} = Q_{n−1}) holds the near side back.',
      end: 'k = {k} is an end knot of this open curve: no control point beyond it to compare with.',
      erratum: 'The abstract swaps “open” and “closed” here; the body has it right.',
    },
    ratio: {
      both: 'Each step away flips the sign and shrinks the change: going right the ratios are {right}, going left {left}.',
      right:
        'Each step away flips the sign and shrinks the change: going right the ratios are {right} (k is at the left end).',
      left: 'Each step away flips the sign and shrinks the change: going left the ratios are {left} (k is at the right end).',
      allAbout: 'Each is about −(2 − √3) = {expected} (within 2%).',
      othersAbout: 'The others are about −(2 − √3) = {expected} (within 2%).',
      first:
        'The step into Q_{{firstI}} is −1/5 = {firstRatio}: with Q_{0} = Q_{1} the first row reads 5ΔQ_{1} + ΔQ_{2} = 0, the paper’s 1/5 (after eq. (28)).',
      last: 'The step into Q_{{lastI}} is −1/5 = {lastRatio}: with Q_{n} = Q_{n−1} the last row reads ΔQ_{n−2} + 5ΔQ_{n−1} = 0, as at the first end (eq. (28)).',
      far: 'The last steps, into Q_{{farI}} and Q_{{farJ}} across the loop from k, are −1/5 = {farRatio}: those two mirror each other about k and move alike, so each one’s row reads like an open end’s 5ΔQ_{1} + ΔQ_{2} = 0.',
      nearOpposite:
        'The last steps, into Q_{{nearOppositeI}} and Q_{{nearOppositeJ}}, are −2/7 = {nearOppositeRatio}: between them sits Q_{{opposite}}, opposite k, which moves −1/2 as much as each of them.',
      none: 'The curve is too short for a step away from k.',
    },
    falloff: {
      both: 'D_{i} falls off exponentially: three segments away, D_{{sleft}} = {dleft} and D_{{sright}} = {dright}.',
      left: 'D_{i} falls off exponentially: three segments away, D_{{sleft}} = {dleft} (none on the right).',
      right:
        'D_{i} falls off exponentially: three segments away, D_{{sright}} = {dright} (none on the left).',
      same: 'D_{i} falls off exponentially: three segments away on either side is the same segment of this loop, D_{{sleft}} = {dleft}.',
      below: 'That is below 4%, as the paper says.',
      notBelow: 'That is not below 4% here.',
      none: 'The curve is too short to have a segment three segments away from k.',
      overshoot:
        'D_{{smax}} = 1 + {overshoot} exceeds 1: the segment from P_{{smax}} to P_{{snext}} moves farther than the knot itself — the curve overshoots.',
    },
  },
};

/** The shape of the parts' strings in every language. */
export type PartMessages = typeof enParts;
