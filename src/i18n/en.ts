import type { Curve, End } from '../spline/index.ts';
import type { Spacing } from '../spline/spacing.ts';

/**
 * Every sentence, label and message the widget, the page and the element show, in English: one
 * object per part (the figure, each panel, the formats' error sentences …). `ja.ts` has the same
 * shape, so TypeScript refuses a missing or an extra key there; a part takes its own slice
 * (`messages(lang).figure`). Library errors (SplineError) and the CLI stay English.
 */
/** The curve and the moved knot a sentence speaks of (a state's or a model's fields). */
export interface Setting {
  curve: Curve;
  k: number | null;
}

/** The end conditions' names in sentences and menus. */
export const END_NAMES: Record<End, string> = {
  paper: "paper's (Q₀ = Q₁)",
  natural: 'natural',
  'not-a-knot': 'not-a-knot',
};

/** The end conditions in the Ends menu and the Ends compared view's heads. */
export const END_LABELS: Record<End, string> = {
  paper: 'paper (Q₀ = Q₁)',
  natural: 'natural',
  'not-a-knot': 'not-a-knot',
};

const SUBSCRIPTS = '₀₁₂₃₄₅₆₇₈₉';
/** 1 → "first", 2 → "second", 3 → "third"; then "4th", … (up to 20th). */
const ordinal = (i: number): string => ['first', 'second', 'third'][i - 1] ?? `${i}th`;

/** A paper index as subscript digits (m₅), for plain-text sentences. */
export const subscript = (i: number): string =>
  String(i).replace(/\d/g, (c) => SUBSCRIPTS[Number(c)]!);

/** The parameter spacings' names (issue 27). */
export const SPACING_NAMES: Record<Spacing, string> = {
  uniform: 'uniform',
  chord: 'chord-length',
  centripetal: 'centripetal',
};

/** The link's, the file's and the element's sentences on mode, end, compare, degree and spacing. */
export const choice = {
  bad: (key: string, got: string, known: string) =>
    `${key} must be one of ${known} (got "${got}").`,
  tooFewForEnd: (end: string, min: number, count: number) =>
    `The ${end} end condition needs at least ${min} knots (this curve has ${count}).`,
  tooFewForDegree: (degree: number, min: number, count: number) =>
    `Degree ${degree} needs at least ${min} knots (this curve has ${count}).`,
  controlCubicOnly:
    'Dragging control points (mode=control) is for the uniform cubic: choose degree 3 and uniform spacing, or drag knots.',
  equalNeighbours: (spacing: string, a: number, b: number) =>
    `${spacing} spacing needs distinct neighbouring knots (P${a} and P${b} are the same point).`,
};

export const en = {
  /** Visible strings of the figure. */
  figure: {
    title: 'Curve before (solid) and after (dashed) the move of one knot',
    knot: (i: number, x: string, y: string) => `Knot P${i}, x ${x}, y ${y}`,
    knotRole: 'draggable knot',
    knotHelp:
      'Drag, or use the arrow keys (Shift for 10 units); Enter keeps the move, Escape resets.',
    /** Control mode's handles, the + marks. */
    control: (i: number, x: string, y: string) => `Control point Q${i}, x ${x}, y ${y}`,
    controlRole: 'draggable control point',
    /** On the figure, while a moved control point is out of view (an arrow at the edge points to it). */
    offView: 'Fit view',
    offViewHelp:
      'A moved control point is out of view (the arrow at the edge points to it): show the whole curve again.',
    /** Beyond the uniform cubic (issue 27): under the figure, what it draws and what it does not. */
    beyondNote: (degree: number, spacing: Spacing, end: End | null) =>
      `Degree ${degree}, ${SPACING_NAMES[spacing]} spacing${end ? `, ${END_NAMES[end]} ends` : ''}: the figure draws this B-spline, re-solved through the moved knots. The findings below are restated for it; the sections that stay the paper's uniform cubic say so.`,
  },
  /** Visible strings of the toolbar. */
  controls: {
    toolbar: 'Figure controls',
    figureBar: 'Move and view',
    magnify: 'Magnify',
    exportMenu: 'Save & share',
    /** The one line over the figure that says what to do (issue 22). */
    instruction: (mode: 'knot' | 'control', k: number | null) =>
      mode === 'control'
        ? `Drag ${k === null ? 'a' : `the orange`} control point${k === null ? '' : ` Q${subscript(k)}`} (or any other): only the segments near it change.`
        : `Drag ${k === null ? 'a knot on the curve' : `the orange knot P${subscript(k)}`} (or any other): every control point moves.`,
    example: 'Example',
    custom: 'Your curve',
    curve: 'Curve',
    open: 'open',
    closed: 'closed',
    end: 'Ends',
    ends: END_LABELS,
    endUnavailable: (end: End): string =>
      end === 'paper'
        ? 'The paper’s ends (Q₀ = Q₁) belong to its uniform cubic: at this degree and spacing the curve is solved with not-a-knot ends, or natural ones at an odd degree.'
        : 'An even degree has no natural ends: the curve is solved with not-a-knot ends.',
    compare: 'Catmull–Rom',
    degree: 'Degree',
    degrees: (d: number) => (d === 3 ? '3 (paper)' : String(d)),
    spacing: 'Spacing',
    spacings: SPACING_NAMES,
    knots: 'Knots',
    add: 'Add knot',
    remove: 'Remove knot',
    removeHelp: (k: number | null) => (k === null ? 'Select a knot first.' : `Removes knot P${k}.`),
    commit: 'Keep this move',
    reset: 'Reset',
    resetHelp: 'Back to “before” (Escape on a knot).',
    undo: 'Undo',
    redo: 'Redo',
    copy: 'Copy link',
    arrows: 'ΔQ arrows',
    layers: 'Layers',
    /** The Drag switch (issue 11): what a drag moves. */
    drag: 'Drag',
    fitView: 'Fit view',
    fitViewHelp:
      'Shows the whole curve again (zoom with Ctrl + mouse wheel, a trackpad pinch or two fingers; pan by pressing on empty space or with two fingers).',
    /** Beside the knot count: the knots' paper indices and the paper's n, which differs from it. */
    countNote: (curve: Curve, n: number) =>
      curve === 'open' ? `P₁ … P${subscript(n - 1)}, n = ${n}` : `P₀ … P${subscript(n)}, n = ${n}`,
  },
  /** Presentation mode (a projector): its button and what it says. */
  present: {
    button: 'Present',
    help: 'Presentation mode: a large figure and text for a projector (Escape leaves it).',
  },
  /** Visible strings of the legend. */
  legend: {
    before: 'before the move',
    after: 'after the move',
    ctrlBefore: 'control point before',
    ctrlAfter: 'control point after',
    knot: 'knot: a point on the curve (drag me)',
    ghost: 'moved knot’s old place, ΔP',
    coincide: '× under + (✱): a control point that moved less than a pixel',
    /** `same`: the pairs of control points drawn as one ([[0, 1], [12, 11]]), none: no words. */
    qLabel: (same: readonly (readonly [number, number])[]) =>
      `control point Qᵢ, row i of Table 1${same.length ? ` (${same.map(([a, b]) => `Q${subscript(a)} = Q${subscript(b)}`).join(', ')}: two in one place)` : ''}`,
    influence: 'how far it moved per unit ΔP: |mᵢ| for control points (+), Dᵢ for segments (band)',
    crBefore: 'Catmull–Rom, before',
    crAfter: 'Catmull–Rom, after',
  },

  /** Visible strings of the announcements. */
  announce: {
    none: 'No move yet: drag a knot, or Tab to one and press an arrow key.',
    zero: (k: number) => `Knot ${k} is selected and has not moved.`,
    /** During a drag (the numbers come when it ends). */
    moving: (k: number) => `Moving knot ${k}… let go to see what the move did.`,
    moved: (k: number, dist: string, qdist: string, ratio: string, nearSqrt3: boolean) =>
      `Knot ${k} moved ${dist} units; its control point moved ${qdist} units, ${nearSqrt3 ? `about √3 times (${ratio})` : `${ratio} times as far`}.`,
    /** `ratio`: the mean step when every step is about −(2 − √3), else the steps themselves. */
    neighbours: (list: string, ratio: string, about = true) =>
      about
        ? `Neighbours: ${list} — each about ${ratio} times the last.`
        : `Neighbours: ${list} — step by step ${ratio} times the last.`,
    far: (seg: string, d: string) =>
      `In the third segment away (segment ${seg}) the curve moved at most ${d} of that.`,
    /** Control mode (issue 11): the move of Q_k, and the knot move of P_k beside it. */
    controlNone:
      'No move yet: drag a control point (a + mark), or Tab to one and press an arrow key.',
    controlZero: (k: number) => `Control point Q${subscript(k)} is selected and has not moved.`,
    controlMoving: (k: number) =>
      `Moving control point Q${subscript(k)}… let go to see what the move did.`,
    /** `changed` of `total` segments moved; the knot move of P_k changes `knotChanged` of them. */
    controlMoved: (k: number, changed: number, total: number, knotChanged: number) =>
      `Moving Q${subscript(k)} changed ${changed} of ${total} segments; moving knot P${subscript(k)} as far as it just moved changes ${knotChanged === total ? `all ${total}` : `${knotChanged} of ${total}`}`,
    /** The clause after controlMoved: the nearest segment the control move left alone. */
    controlAway: (away: number, percent: string) =>
      `, the ${ordinal(away)} one away by ${percent}.`,
    controlStop: '.',
    /** The knots that moved and by how much of ΔQ_k (measured), e.g. "P₃, P₄, P₅: 0.167, 0.667, 0.167". */
    controlKnots: (knots: string, amounts: string) => `The knots ${knots} moved ${amounts} of ΔQ.`,
    /** Near an open end: the paper's end copy moved too. */
    /** Near an open end under natural or not-a-knot ends: the end point follows from its row. */
    controlEndOther: (end: End, copy: number, factor: string, k: number, amount: string | null) =>
      `Q${subscript(copy)} follows from the ${END_NAMES[end]} end condition, so it moved ${factor} × ΔQ${amount === null ? '' : `; knot P${subscript(k)} moved ${amount} of ΔQ, not 4/6`}.`,
    controlEnd: (copy: number, k: number, amount: string) =>
      `Q${subscript(copy)} = Q${subscript(k)} (the paper’s end condition), so Q${subscript(copy)} moved with it and knot P${subscript(k)} moved ${amount} of ΔQ, not 4/6.`,
  },
  /** The presets' menu labels by id. */
  presets: {
    fig2: 'Fig. 2 (open, n = 12, k = 6)',
    fig3: 'Fig. 3 (closed, n = 11, k = 6)',
    circle: 'Circle (closed, 8 knots)',
    zigzag: 'Zig-zag (open, 9 knots)',
    'letter-s': 'Letter S stroke (open, 9 knots)',
    'letter-d': 'Letter D outline (closed, 10 knots)',
    'wave-1000': 'Long wave (open, 1,000 knots)',
    'loop-10000': 'Big loop (closed, 10,000 knots)',
  },
  /** The controller's messages. */
  controller: {
    /** A state the library rejected: `detail` is its SplineError message, which stays English. */
    invalid: (detail: string) => detail,
    unknownPreset: (id: string) => `Unknown preset "${id}".`,
    closedNeeds: (min: number) => `A closed curve needs at least ${min} knots; add a knot first.`,
    endNeeds: (end: End, min: number) =>
      `The ${END_NAMES[end]} end condition needs at least ${min} knots; add a knot first.`,
    endSet: (end: End) => `End condition: ${END_NAMES[end]}.`,
    controlCubicOnly:
      'Dragging control points is for the uniform cubic: switch Drag to knots first, or choose degree 3 and uniform spacing.',
    degreeNeeds: (degree: number, min: number) =>
      `Degree ${degree} needs at least ${min} knots; add a knot first.`,
    degreeSet: (degree: number) =>
      degree === 3 ? 'Degree 3, the paper’s cubic.' : `Degree ${degree}.`,
    spacingNeeds: (spacing: Spacing, a: number, b: number) =>
      `${SPACING_NAMES[spacing]} spacing needs distinct neighbouring knots: P${a} and P${b} are the same point.`,
    spacingSet: (spacing: Spacing) => `Spacing: ${SPACING_NAMES[spacing]}.`,
    countRange: (min: number, max: number) =>
      `The number of knots must be a whole number from ${min} to ${max}.`,
    atMost: (max: number) => `At most ${max} knots.`,
    added: (k: number) => `Added knot ${k}.`,
    addedOnSegment: (k: number, segment: number) => `Added knot ${k} on segment ${segment}.`,
    selectFirst: 'Select a knot first (click it or Tab to it).',
    cannotRemove: (curve: Curve, min: number) =>
      `${curve === 'open' ? 'An open' : 'A closed'} curve needs at least ${min} knots, so this one cannot lose another.`,
    removed: (k: number) => `Removed knot ${k}.`,
    /** A move in progress that an edit or a new move made the new “before”; dx, dy already formatted. */
    kept: (k: number, dx: string, dy: string) =>
      `Kept the move of knot ${k} by (${dx}, ${dy}) as the new “before”; Undo brings it back.`,
    switched: (curve: Curve) =>
      `Switched to ${curve === 'open' ? 'an open' : 'a closed'} curve through the same knots.`,
    resampled: (count: number) => `Resampled the curve with ${count} knots.`,
    /** Control mode's move in progress, kept as the new “before”. */
    keptControl: (k: number, dx: string, dy: string) =>
      `Kept the move of control point Q${k} by (${dx}, ${dy}) as the new “before”; Undo brings it back.`,
    modeSwitched: (mode: 'knot' | 'control'): string =>
      mode === 'control'
        ? 'Now dragging control points: the knots follow, Pᵢ = (Qᵢ₋₁ + 4Qᵢ + Qᵢ₊₁)/6.'
        : 'Now dragging knot points: every control point follows.',
  },
  /** The widget's own messages. */
  app: {
    /** Issue 27: first in a part that is only about the uniform cubic, while the figure is not it. */
    cubicOnly: (degree: number, spacing: Spacing) =>
      `This section is about the paper's uniform cubic; the figure shows degree ${degree} with ${SPACING_NAMES[spacing]} spacing.`,
    copied: 'Link copied.',
    copyThis: (href: string) => `Copy this link: ${href}`,
    partFailed: (name: string) =>
      `The “${name}” part could not be loaded (is the network down?). The rest works; reload to try again.`,
    loading: (knots: number) => `Loading ${knots.toLocaleString('en')} knots…`,
    linkTooLong: (length: number, max: number) =>
      `This figure is too big for a link (${length.toLocaleString('en')} characters; browsers open at most ${max.toLocaleString('en')}). To share it, use “Save state” and open the file with “Load state…”.`,
  },
  /** The link's error sentences. */
  link: {
    choice,
    tooLong: (length: number, max: number) =>
      `The link is too long (${length} characters; at most ${max}).`,
    badEscape: (part: string) => `The link has a malformed %-escape in "${part}".`,
    unknownKey: (key: string, known: string) =>
      `Unknown key "${key}" in the link (known: ${known}).`,
    twice: (key: string) => `The key "${key}" appears twice in the link.`,
    presetAndKnots: 'A link gives either preset= or curve= and knots=, not both.',
    unknownPreset: (name: string, known: string) => `Unknown preset "${name}" (known: ${known}).`,
    badCurve: (curve: string) => `curve must be "open" or "closed" (got "${curve}").`,
    noKnots: 'The link has no knots (knots=x,y;x,y;…).',
    tooMany: (count: number, max: number) => `Too many knots: ${count} (at most ${max}).`,
    tooFew: (curve: Curve, min: number, count: number) =>
      `${curve === 'open' ? 'An open' : 'A closed'} curve needs at least ${min} knots (the link has ${count}).`,
    /** What a bad pair is called in the next two sentences: a knot, or `d`. */
    knot: (j: number) => `Knot ${j}`,
    notPair: (what: string, text: string) => `${what} must be two numbers "x,y" (got "${text}").`,
    notFinite: (what: string, text: string) =>
      `${what} must be two finite numbers "x,y" (got "${text}").`,
    badK: (lo: number, hi: number, text: string) =>
      `k must be a whole number from ${lo} to ${hi} for this curve (got "${text}").`,
    dNeedsK: 'd (the move) needs k (the moved knot).',
    /** A readable state the solver cannot draw (e.g. coordinates near 1e308); `detail` stays English. */
    unsolvable: (detail: string) => `The curve cannot be drawn: ${detail}.`,
  },
  /** The validation sentences. */
  plainState: {
    choice,
    notObject: 'A state must be an object {curve, knots, k, d}.',
    unknownKey: (key: string) =>
      `Unknown key "${key}" in the state (known: curve, knots, k, d, mode, end, compare).`,
    badCurve: 'curve must be "open" or "closed".',
    knotsArray: 'knots must be an array of [x, y] pairs.',
    odd: (count: number) => `knots must hold whole points: ${count} numbers is odd.`,
    tooMany: (count: number, max: number) => `Too many knots: ${count} (at most ${max}).`,
    tooFew: (curve: Curve, min: number, count: number) =>
      `${curve === 'open' ? 'An open' : 'A closed'} curve needs at least ${min} knots (got ${count}).`,
    badKnot: (j: number) => `Knot ${j} must be two finite numbers [x, y].`,
    badK: (lo: number, hi: number) =>
      `k must be null or a whole number from ${lo} to ${hi} for this curve.`,
    badD: 'd must be two finite numbers [dx, dy].',
    dNeedsK: 'd (the move) needs k (the moved knot).',
  },
  /** The `panels=` error sentences. */
  panels: {
    none: (known: string) => `panels must list at least one of ${known}.`,
    unknown: (name: string, known: string) => `Unknown panel "${name}" (known: ${known}).`,
  },
  /** The sentences of a bad `step=` or `exercise=` (a link's, an attribute's, embed.html's query). */
  partParams: {
    badStep: (text: string, max: number) =>
      `“step=${text}” is not a step: give a whole number from 1 to ${max}.`,
    badExercise: (text: string, known: string) =>
      `There is no exercise set “${text}”; the sets are: ${known}.`,
    twice: (key: string) => `The link gives “${key}” twice.`,
  },
  /** The `toolbar=` error sentence. */
  toolbarOption: {
    unknown: (value: string, known: string) => `toolbar must be one of ${known} (got "${value}").`,
  },
  /** The element's own message. */
  element: {
    unchanged: (error: string) => `${error} The figure is unchanged.`,
    loading: 'Loading the figure…',
  },
  /** A read-only widget's words where the editable one invites a drag (see src/app/readonlyWords.ts). */
  readonly: {
    knotHelp: 'A fixed figure: its knots cannot be moved here.',
    legendKnot: 'knot: a point on the curve',
    noMove: 'No knot is moved in this figure.',
    tablesEmpty: 'No knot is moved in this figure, so the tables are empty.',
    findingsPrompt: 'No knot is moved in this figure, so there are no findings to state.',
  },
};

/** The shape of every language's catalogue: the English one's. */
export type Messages = typeof en;

/**
 * The teaching page's share dialog (src/view/share/shareDialog.ts): apart from `en`, so the
 * element, which never shows it, does not carry its words.
 */
export const enShare = {
  open: 'Share…',
  openHelp: 'A link, or the code to put this figure into a course page, with a preview.',
  title: 'Share this figure',
  intro:
    'The link opens this page with this figure. The two snippets put it into a course page (Moodle, Canvas, a web page): the element beside knotshift-embed.js, or an iframe of embed.html where only iframes are allowed. Both load from this site.',
  close: 'Close',
  choices: 'What the snippets show',
  panels: 'Parts',
  panelNames: {
    figure: 'Figure',
    table1: 'Table 1 (mᵢ)',
    table2: 'Table 2 (Dᵢ)',
    decay: 'Decay plot',
    differences: 'Difference plot',
    findings: 'Findings',
    errata: 'Errata',
    exercise: 'Exercises (predict, then reveal)',
    why: 'Why √3 and 2 − √3?',
    influence: 'Influence matrix',
    degrees: 'Compare degrees (2, 3, 5)',
    magnify: 'Decay in the figure (Dᵢ labels, ×10)',
  } as Record<string, string>,
  toolbar: 'Toolbar',
  toolbarNames: { full: 'Full', minimal: 'Minimal', none: 'None' } as Record<string, string>,
  readonly: 'Read-only (no dragging)',
  language: 'Language',
  lesson: 'Presentation (a clicker steps through it)',
  present: 'Open in presentation mode',
  lessonNote:
    'PageDown, → or Space go to the next step, PageUp or ← back; unticked steps are left out.',
  oneStep: 'Keep at least one step.',
  frameTitle: 'Title of the iframe (read by screen readers)',
  defaultFrameTitle: 'knotshift: moving one knot of a uniform cubic B-spline',
  link: 'Link to this page',
  linkNote:
    'Carries the figure and the language; the parts, toolbar and read-only apply to the snippets.',
  element: 'Element (a page that may load scripts)',
  iframe: 'Iframe (a page that allows only iframes)',
  copy: 'Copy',
  copied: 'Copied.',
  selected: 'Selected: press Ctrl+C (⌘C on a Mac) to copy.',
  tooLong: (length: number, max: number) =>
    `This figure is too big for a link (${length.toLocaleString('en')} characters; browsers open at most ${max.toLocaleString('en')}). Use the element snippet, or Save state.`,
  onePanel: 'Keep at least one part.',
  preview: 'Preview',
  previewNote: 'The iframe snippet as a course page will show it.',
};

/** The shape of the share dialog's words in every language. */
export type ShareMessages = typeof enShare;

/**
 * The teaching page's own strings (src/app/page.ts): apart from `en`, as the share dialog's are,
 * so the element, which never shows them, does not carry them.
 */
export const enPage = {
  title: 'knotshift — moving one knot of a uniform cubic B-spline',
  intro:
    'Move one knot of a uniform cubic B-spline and watch every control point respond — Yamasaki & Aizawa (1987). The moved knot’s control point moves about √3 times as far; each step away multiplies the change by about −(2 − √3) ≈ −1/4.',
  languages: 'Language',
  /** Under the title: what "knot" means on this page (the paper's knot point). */
  knot: 'A knot here is a point the curve passes through (the paper’s “knot point”), not a knot value of a knot vector.',
  /** The header's jumps to the page's sections (issue 22). */
  sections: {
    label: 'Sections',
    figure: 'Figure',
    why: 'Why',
    influence: 'Influence',
    exercise: 'Predict',
    tables: 'Tables',
    paper: 'The paper',
  },
  fallback: (error: string) => `This link could not be read: ${error} Showing Fig. 2 instead.`,
  fallbackSaved: (error: string) =>
    `This link could not be read: ${error} Showing your last figure instead.`,
  restored: 'Your last figure, kept in this browser. Choose Fig. 2 under Example to start over.',
  /** Storage refused a figure (full): said once; the copy kept before stays. */
  notKept:
    'This browser’s storage is full, so this figure is not kept here; the last one kept stays. To keep this one, copy its link or use “Save state”.',
  addressTooLong: (length: number, max: number) =>
    `This figure is too big for a link (${length.toLocaleString('en')} characters; browsers open at most ${max.toLocaleString('en')}), so the address bar now holds none. It stays in this browser; to share it, use “Save state” and open the file with “Load state…”.`,
  addressRefused:
    'The browser refused to put this figure in the address bar, so the address bar now holds none. It stays in this browser; to share it, use “Save state”.',
  unchanged: (error: string) => `This link could not be read: ${error} The figure is unchanged.`,
  /** A link that opened an exercise set, with figure keys beside it that could not be read. */
  questionShown: (error: string) =>
    `The link’s figure could not be read: ${error} The question’s own figure is shown.`,
  /** A stored figure that is not drawn unasked (issue 15): why, and the two ways on. */
  unread: (error: string) => `This link could not be read: ${error}`,
  restoreUnfinished: (knots: number) =>
    `The figure kept in this browser (${knots.toLocaleString('en')} knots) did not finish drawing last time, so it is not opened automatically.`,
  restoreSlow: (knots: number, seconds: number) =>
    `The figure kept in this browser has ${knots.toLocaleString('en')} knots; drawing it would take about ${seconds.toLocaleString('en', { maximumFractionDigits: 1 })} s, during which the page cannot respond, so it is not opened automatically.`,
  restoreBig: (knots: number) =>
    `The figure kept in this browser has ${knots.toLocaleString('en')} knots, too many to open without asking.`,
  openAnyway: 'Open it anyway',
  startOver: 'Start over with Fig. 2',
  /** A new build has been downloaded for offline use and waits for a reload (src/app/update.ts). */
  updateReady: 'A new version of this page is ready.',
  updateReload: 'Reload',
};

/** The shape of the teaching page's strings in every language. */
export type PageMessages = typeof enPage;
