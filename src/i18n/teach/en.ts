// The teaching parts' own strings (why √3, the influence matrix, the decay in the
// figure, the exercises): page only, like the share dialog's, so the element does not carry them.
// One block per part, each its own const, so the parts can grow apart.
import type { End } from '../../spline/index.ts';
import { END_NAMES, subscript } from '../en.ts';

/** A column an end condition pins, as its equation: natural Q₁ = P₁, not-a-knot Q₂ = (8P₂ − P₁ − P₃)/6. */
export function pinText(end: End, i: number): string {
  const [q, p] = [`Q${subscript(i)}`, (j: number) => `P${subscript(j)}`];
  return end === 'natural' ? `${q} = ${p(i)}` : `${q} = (8${p(i)} − ${p(i - 1)} − ${p(i + 1)})/6`;
}

/** What step 4 says of an open curve's pairs m_{k±j}. */
export type SymmetryKind = 'middle' | 'none' | 'nearly' | 'lopsided';

/** The "Why √3 and 2 − √3?" panel (src/view/teach/whyPanel.ts). */
const why = {
  title: 'Why √3 and 2 − √3?',
  intro:
    'Four steps from the equations to the numbers in the figure. Every number below is computed from the curve above; move a knot and they follow.',
  steps: 'Steps of the derivation',
  stepNames: [
    'Away from the moved knot',
    'The finite curve: forward elimination',
    'Back substitution and the closed forms',
    'The closed curve',
  ],
  previous: 'Previous step',
  next: 'Next step',
  position: (s: number, of: number, name: string) => `Step ${s} of ${of}: ${name}.`,
  keys: 'Focus the panel and use ← and → to change step.',
  head: (curve: 'open' | 'closed', n: number, k: number) =>
    `This curve: ${curve === 'open' ? 'open' : 'closed'}, n = ${n}, knot k = ${k}.`,
  assumedK: (k: number) => `No knot is moved yet, so the steps use the middle knot, k = ${k}.`,
  otherEnds:
    'This curve uses another end condition; the derivation is the paper’s, so its numbers use the paper’s ends (Q₀ = Q₁, Qₙ = Qₙ₋₁).',
  // Step 1
  s1Rows:
    'Row i of the system reads ΔQᵢ₋₁ + 4ΔQᵢ + ΔQᵢ₊₁ = 6ΔPᵢ, and only ΔPₖ is not zero. So away from k:',
  s1Try: 'Try a geometric sequence ΔQᵢ = rⁱ. Dividing by rⁱ⁻¹ leaves a quadratic:',
  s1Root:
    'Its roots multiply to 1: one grows, one decays. Far from k only the decaying one can be there, r = √3 − 2 ≈ −0.268: each step away shrinks |ΔQ| to about 0.268 times what it was and flips its sign.',
  s1Centre: 'On a long curve ΔQₖ₊ⱼ = ΔQₖ₋ⱼ = mₖ rʲ, so row k reads mₖr + 4mₖ + mₖr = 6:',
  s1Ratios: 'This curve’s ratios, going away from k, against r = √3 − 2:',
  ratioCol: 'mᵢ / mᵢ∓₁',
  vsR: 'minus r',
  indexCol: 'i / i ∓ 1',
  /** `paperEnds`: the curve has other ends, and these are the paper ends' numbers (said so). */
  s1Mk: (mk: string, limit: string, diff: string, paperEnds: boolean) =>
    `${paperEnds ? 'With the paper’s ends (Q₀ = Q₁), this n and k' : 'This curve'}: mₖ = ${mk}; √3 = 1.7320508…; the long-curve value at this k is ${limit} (difference ${diff}).`,
  /** `own`: under another end condition, the curve's own end and mₖ, which the move used. */
  s1Move: (dp: string, dq: string, own: { end: End; mk: string } | null) =>
    `Your move: |ΔPₖ| = ${dp}, so Qₖ moved |ΔQₖ| = mₖ |ΔPₖ| = ${dq}${own ? `, with this curve’s own ${END_NAMES[own.end]} ends, whose mₖ is ${own.mk}` : ''}.`,
  // Step 2
  s2Intro:
    'A finite open curve has ends: the system over Q₁ … Qₙ₋₁ has 5 in its two corners (Q₀ = Q₁, Qₙ = Qₙ₋₁). Gaussian elimination, row by row, leaves these pivots (eqs. (4), (5)):',
  s2B: 'with b₁ = 1, b₂ = 5 and',
  bCaption: 'The sequence bᵢ',
  s2Footnote:
    'The paper’s footnote: how fast bᵢ₋₁/bᵢ reaches 2 − √3 (relative error, computed here):',
  footnoteCaption: 'Relative error of bᵢ₋₁/bᵢ against 2 − √3',
  ratioB: 'bᵢ₋₁ / bᵢ',
  relError: 'relative error',
  /** `err4`: the relative error at row 4, `dist4` its distance |b₃/b₄ − (2 − √3)|. */
  s2Why: (err4: string, dist4: string, fold: string) =>
    `At row 4 bᵢ₋₁/bᵢ is already within ${dist4} of 2 − √3 (a relative error of ${err4}), and the error shrinks ${fold}-fold per row (by (2 + √3)²), so the paper takes every pivot from row 4 on as 2 + √3 (and the last as 3 + √3). That is why it treats k = 1, 2, 3 apart.`,
  pivotsCaption: 'This curve’s pivots',
  pivotCol: 'a′ᵢᵢ',
  paperCol: 'the paper takes',
  s2Rhs:
    'The right-hand side 6ΔP has only row k. Elimination carries it down: each row below k gets −1/a′ times the one above, so',
  s2Erratum:
    'Erratum: the print has (2 − √3)ⁱ⁻ᵏ, without the sign; (√3 − 2) is what the elimination gives.',
  s2RhsCheck: 'This curve: ΔP′ᵢ / ΔP′ᵢ₋₁ for the rows below k, against √3 − 2:',
  matrixCaption: (n: number, k: number) =>
    `The system [A | 6ΔP] of an open curve with n = ${n}, for a unit move of knot ${k}`,
  matrixTooBig: (n: number, max: number) =>
    `The matrix is drawn for n ≤ ${max}; this curve has n = ${n}. The pivots above are its own.`,
  stage: (s: number, of: number, pivot: string) =>
    s === 0
      ? `The system as written (${of} elimination steps to go).`
      : `After step ${s} of ${of}: row ${s + 1} minus (1/${pivot}) × row ${s}.`,
  stepBack: 'Undo one elimination step',
  stepOn: 'One elimination step',
  play: 'Play the elimination',
  pause: 'Pause',
  reduced: 'Animation is off (your system asks for reduced motion); step through with the buttons.',
  openOfClosed: (n: number, k: number) =>
    `This is a closed curve; steps 2 and 3 are about the open curve with the same n = ${n} (knot ${k}).`,
  noOpen: 'An open curve needs n ≥ 3; there is no open system for this n.',
  // Step 3
  s3Intro: 'The last row has one unknown; each row above then has one new one. From the bottom up:',
  s3Closed:
    'With the paper’s pivots this gives every mᵢ in closed form: eqs. (7)–(14) for k ≥ 4, (18)–(34) for k = 1, 2, 3 (corrected where the print errs). Against the exact solve of this curve:',
  s3Caption: 'mᵢ: back substitution, exact solve, the paper’s closed form',
  backCol: 'back substitution',
  exactCol: 'exact',
  formCol: 'closed form',
  diffCol: 'closed form − exact',
  s3NoForm: 'The paper gives no closed form for n < 5.',
  s3Ends: 'Near the ends the pivots are 5, 19/5, 71/19, not yet 2 + √3, and mₖ is smaller:',
  endsCaption: 'mₖ near the ends: the paper’s value, this curve’s, the limit for a long curve',
  endCol: 'k',
  printedCol: 'the paper',
  hereCol: (n: number) => `exact, n = ${n}`,
  limitCol: 'limit, n → ∞',
  // Step 4
  s4Intro:
    'A closed curve has no ends: the matrix is cyclic, 4 on the diagonal and 1 beside it and in the two corners.',
  s4R: 'The paper solves it with',
  s4Mk: 'which gives (eq. (39))',
  s4Sym:
    'Every row looks the same from its own knot, so the change is exactly symmetric about k (eq. (41)):',
  symCaption: 'mₖ₊ⱼ against mₖ₋ⱼ',
  jCol: 'j',
  plusCol: 'mₖ₊ⱼ',
  minusCol: 'mₖ₋ⱼ',
  differenceCol: 'difference',
  closedCol: (n: number) => `closed, n = ${n}`,
  openCol: 'this open curve',
  s4Here: (mk: string) => `This closed curve: mₖ = ${mk}.`,
  /**
   * An open curve's pairs: `middle` (2k = n, exact), `none` (k next to an end: no pairs),
   * `nearly` or `lopsided` by the findings' rule, `pct` the largest gap as a percentage of mₖ.
   */
  s4Open: (n: number, k: number, kind: SymmetryKind, pct: string) =>
    `${
      kind === 'middle'
        ? 'This curve is open, and k is its middle knot: there the ends pull alike, so it is symmetric too.'
        : kind === 'none'
          ? `This curve is open and P${subscript(k)} is next to its end: on that side there is only Q${subscript(2 * k < n ? 0 : n)}, the copy of Q${subscript(k)} (Q₀ = Q₁, Qₙ = Qₙ₋₁), so there is no pair to compare.`
          : kind === 'nearly'
            ? `This curve is open: its pairs differ by at most ${pct} % of mₖ, nearly symmetric, as its two ends are not the same distance from k.`
            : `This curve is open: its pairs differ by up to ${pct} % of mₖ, not nearly symmetric, as its nearer end holds that side back.`
    } A closed curve with n = ${n} and k = ${k} gives the closed columns, symmetric for every k.`,
  fig3: 'Show the paper’s Fig. 3 (closed)',
};

// ----------------------------------------------------------------------------------------------

/** The influence matrix (src/view/teach/influenceMap.ts). */
const influence = {
  title: 'The influence matrix',
  intro:
    'Row k is a unit move of knot Pₖ, column i is control point Qᵢ, and each cell is its multiplier mᵢ (ΔQᵢ = mᵢ ΔPₖ) for the curve shown. Click or tap a row to select that knot; on the focused map ↑ and ↓ go from row to row, Home and End to the first and last, ← and → along the row. Point at a cell or tap it to read its value under the map; the plot under the colour bar draws the selected row.',
  mapLabel: (curve: 'open' | 'closed', knots: number) =>
    `Influence matrix of the ${curve} curve with ${knots} knots: rows are knots, columns control points`,
  row: (k: number, moved: boolean, selected: boolean) =>
    `Row P${subscript(k)}${moved ? ', the moved knot' : ''}${selected ? ', selected' : ''}`,
  full: (cells: number, smallest: string) =>
    `None of the ${cells} cells is zero (the smallest |mᵢ| is ${smallest}): the inverse is full, so every knot moves every control point.`,
  /**
   * `exact` cells are zeros of the end condition, not rounding: it sets each column of `pinned`
   * (natural Q₁ = P₁, not-a-knot Q₂ = (8P₂ − P₁ − P₃)/6, and their mirrors) from its own knots.
   */
  exactZeros: (exact: number, cells: number, end: End, pinned: number[]) =>
    `${exact} of the ${cells} cells are exactly zero, not rounded: the ${END_NAMES[end]} end condition makes ${pinned.map((i) => pinText(end, i)).join(' and ')}, so no other knot moves ${pinned.map((i) => `Q${subscript(i)}`).join(' or ')}.`,
  /** `count` cells are 0 only because their value is too small for a double. */
  zeros: (count: number, cells: number) =>
    `${count} of the ${cells} cells are zero to double precision (too far from the knot to be represented).`,
  /** After the zeros: every other cell is not zero. */
  others: (smallest: string) =>
    `Every other cell is non-zero (the smallest |mᵢ| is ${smallest}): apart from those, every knot moves every control point.`,
  band: (k: number, ratio: string, r: string) =>
    `Along row P${subscript(k)} one step away from the diagonal multiplies m by ${ratio} (r = √3 − 2 = ${r}): a band that decays exponentially.`,
  endsOpen: (
    first: [number, string] | null,
    last: [number, string] | null,
    k: number,
    mk: string,
  ) => {
    const own = (e: [number, string]) =>
      `P${subscript(e[0])} moves its Q${subscript(e[0])} by ${e[1]}`;
    const ends = [first, last].filter((e): e is [number, string] => e !== null);
    return ends.length === 0
      ? 'The end rows are outside the window.'
      : `At the ends the rows differ: ${ends.map(own).join(', ')}, against m${subscript(k)} = ${mk} at row P${subscript(k)}.`;
  },
  endsClosed: (mk: string) =>
    `A closed curve has no ends: each row is the one above moved one column on, round the loop (mₖ = ${mk} on the diagonal).`,
  window: (r0: number, r1: number, c0: number, c1: number, knots: number) =>
    `A long curve (${knots} knots): shown are the rows P${subscript(r0)} … P${subscript(r1)} and the columns Q${subscript(c0)} … Q${subscript(c1)} around the selected knot.`,
  legend: (top: string) =>
    `mᵢ: blue positive, red negative, grey exactly 0; the darker, the larger |mᵢ| (log scale, 10⁻⁴ … ${top}, its largest here)`,
  /** `largest`: the largest |mᵢ| of the `more` cells not read out, and its column. */
  live: (k: number, cells: string, more: number, largest: [number, string] | null) =>
    `Row P${subscript(k)}: ${cells}${more > 0 && largest ? `; ${more} more ${more === 1 ? 'cell' : 'cells'}, ${largest[1] === '0' ? `${more === 1 ? 'zero' : 'all zero'}` : `the largest in size |m${subscript(largest[0])}| = ${largest[1]}`}` : ''}.`,
  separator: ', ',
  none: 'No knot is selected: click or tap a row to read its multipliers here.',
  /** One cell's value; `zero`: an exact zero of the end condition, or one too small for a double. */
  readout: (k: number, i: number, value: string, zero: 'exact' | 'underflow' | null) =>
    `Cell P${subscript(k)}, Q${subscript(i)}: m${subscript(i)} = ${value}${
      zero === 'exact'
        ? ` exactly, by the end condition: P${subscript(k)} does not move Q${subscript(i)}`
        : zero === 'underflow'
          ? ' to double precision (too small to represent)'
          : `, so ΔQ${subscript(i)} = ${value} ΔP${subscript(k)}`
    }.`,
  readoutHint: 'Point at a cell, tap it, or use ← and → on the focused map to read its value here.',
  profileTitle: (k: number) =>
    `Row P${subscript(k)} as a plot: |mᵢ| on a log scale against i (▲ positive, ▼ negative, ○ exactly 0)`,
  profileLabel: (k: number, from: number, to: number) =>
    `Plot of row P${subscript(k)}: |mᵢ| on a log scale for i = ${from} … ${to}`,
  profileAxis: 'i',
};

// ----------------------------------------------------------------------------------------------

/** The decay in the figure: the segments' Dᵢ labels and the magnifier (src/view/teach/). */
const decay = {
  magnify: 'Magnify',
  /** A radio button's label: the factor the change is drawn at. */
  factor: (m: number) => `×${m}`,
  /** A segment's label: its Dᵢ as a percentage of the move's largest (the number is formatted). */
  percent: (value: string) => `${value} %`,
  /** The badge drawn in the figure while the change is magnified. */
  badge: (m: number) => `change ×${m}`,
  /** Under the switch, with the factor in force. */
  note: (m: number) =>
    m === 1
      ? 'On each segment: its largest move Dᵢ as a percentage of the largest of this move. The figure is true to scale.'
      : `The after-curve and its control points (green) show the change ×${m} beyond the moved knot’s neighbours, not to scale: Qₖ₋₁, Qₖ and Qₖ₊₁ are drawn true, so the curve still passes through the moved knot, and no control point is drawn farther from its place than Qₖ truly moved. The knots stay where they are, and every number is the true one.`,
};

// ----------------------------------------------------------------------------------------------

/** Predict, then reveal (src/view/teach/exercisePanel.ts, the guess marker guessMarker.ts). */
const exercise = {
  title: 'Predict, then reveal',
  intro:
    'Test your understanding: the page sets up a move and hides what it does; you predict, then reveal the answer on the figure. The score stays on this page: nothing is sent or stored.',
  setLabel: 'Exercise set',
  /** The built-in sets' names, by id (src/model/exercises.ts); an unnamed set shows its id. */
  sets: {
    basics: 'Basics: open curves',
    closed: 'Closed curves',
    beyond: 'Beyond the paper: degrees and spacing',
  } as Record<string, string>,
  start: 'Start exercises',
  leave: 'Leave exercises',
  again: 'Start again',
  progress: (set: string, i: number, total: number) => `${set}: question ${i} of ${total}`,
  move: (curve: 'open' | 'closed', n: number, k: number, dx: string, dy: string, end: End) =>
    `${curve === 'open' ? 'An open' : 'A closed'} curve${end === 'natural' ? ' with natural ends' : end === 'not-a-knot' ? ' with not-a-knot ends' : ''}, n = ${n}: knot P${subscript(k)} moves by ΔP = (${dx}, ${dy}). The after-curve, the tables and the plots are hidden until you reveal.`,
  ask: {
    where: (i: number) =>
      `Where will control point Q${subscript(i)} go? Drag the ring on the figure to your guess, or focus it and use the arrow keys (Shift: ×10); Enter reveals.`,
    sign: (i: number) => `Which sign will the multiplier m${subscript(i)} have?`,
    /** `next`: the knot after k (k + 1; a closed curve's P_n is followed by P_0); `limit`: "4". */
    segment: (k: number, next: number, limit: string) =>
      `Going on from knot P${subscript(k)} towards P${subscript(next)} (the index increasing), which is the first segment whose difference Dᵢ is below ${limit} % of the largest? Segment i runs from knot Pᵢ to Pᵢ₊₁; the figure numbers them (a tap on a number picks it).`,
    distance: (k: number) =>
      `How far does control point Q${subscript(k)} move, as a multiple of |ΔP|? (Within ±0.01 counts.)`,
    /** Beyond the paper (issue 27): degree 2, 3 and 5 through the same knots, the same move. */
    degree: (local: 'most' | 'least') =>
      `Draw this curve as a B-spline of degree 2, 3 (the paper’s) or 5 through the same knots, uniform spacing, and make the same move. Which degree is the ${local === 'most' ? 'most local: the move changes the fewest' : 'least local: the move changes the most'} segments by more than 1 % of |ΔP|?`,
    spacing: (k: number) =>
      `Give the knots chord-length parameters (steps as long as the chords |Pᵢ₊₁ − Pᵢ|) instead of the paper’s equal steps. Near P${subscript(k)}, does the ratio between successive ΔQ stay about √3 − 2 ≈ −0.268 (every ratio within ±0.02), or does it vary?`,
  },
  /** The choice questions' radio groups: the group's name and each choice's words. */
  choiceLabel: { degree: 'The degree', spacing: 'The ratio per step' },
  choices: {
    degree: (d: string): string => (d === '3' ? 'Degree 3 (the paper’s)' : `Degree ${d}`),
    spacing: (c: string): string =>
      c === 'stays' ? 'It stays about −0.268' : 'It varies from step to step',
  },
  pickChoice: 'Choose one of the answers first.',
  /** Beside the true choice once revealed. */
  theAnswer: '✓ the answer',
  /** The point guessed, after the move (maths only: the same in every language). */
  point: (i: number) => `Q${subscript(i)}′`,
  focusGuess: 'Go to the guess marker',
  marker: (label: string, x: string, y: string) =>
    `Your guess for ${label}: (${x}, ${y}). Drag it, or use the arrow keys (Shift: ×10); Enter reveals.`,
  truth: (label: string, x: string, y: string) => `The true ${label}: (${x}, ${y}).`,
  signLabel: 'The sign',
  plus: '+ positive',
  minus: '− negative',
  segmentLabel: (first: number, last: number) => `Segment number (${first} to ${last})`,
  distanceLabel: '|ΔQ| / |ΔP|',
  reveal: 'Reveal',
  next: 'Next question',
  finish: 'See the score',
  pickSign: 'Choose + or − first.',
  /** Reveal asked with the guess ring where it started (on the point before the move). */
  moveFirst: 'Move the ring to your guess first: drag it, or focus it and use the arrow keys.',
  /** Why the toolbar's edits are off while a question is open (and what a refused key says). */
  locked:
    'While a question is open, the controls that would change or show the hidden move are off: reveal the answer or leave the exercises to use them.',
  badSegment: (text: string, first: number, last: number) =>
    `“${text}” is not a segment number: give a whole number from ${first} to ${last}.`,
  badNumber: (text: string) => `“${text}” is not a number: give one such as 1.5.`,
  right: 'Right.',
  wrong: 'Not quite.',
  whereResult: (label: string, x: string, y: string, error: string, percent: string) =>
    `The true ${label} is (${x}, ${y}); your guess is ${error} units away, ${percent} % of how far it moved (within 20 % of it, or 12 pixels on the screen, counts).`,
  whereWhy: (k: number, i: number, m: string, against: boolean) =>
    `Why: ΔQ${subscript(i)} = m${subscript(i)} ΔP with m${subscript(i)} = ${m}: ${against ? `the neighbour of the most-moved point Q${subscript(k)} moves against ΔP, by about 0.268 of |ΔQ${subscript(k)}| (the ratio √3 − 2 per step).` : 'here it moves with ΔP.'}`,
  signResult: (i: number, m: string) => `m${subscript(i)} = ${m}.`,
  signWhy:
    'Why: away from k each multiplier is about √3 − 2 ≈ −0.268 times the one before, so the signs alternate: +, −, +, − …',
  segmentResult: (segment: number, D: string, previous: string, limit: string) =>
    `Segment ${segment} is the first below ${limit} %: D = ${D} % (the one before it, ${previous} %).`,
  /** `path`: the Dᵢ from segment k on, formatted ("100 %, 13.7 %, 3.7 %"); `first`, `then`: ratios. */
  /** Between the numbers of a list in a sentence. */
  separator: ', ',
  segmentWhy: (path: string, first: string, then: string, limit: string) =>
    `Why: from segment k on the differences are ${path}. The first step is ×${first}, not 0.268: segment k holds the moved knot itself, the next only the ripple between two knots that stay put; after it each is about 2 − √3 ≈ 0.268 times the one before (here ×${then}), so they soon fall below ${limit} %.`,
  distanceResult: (k: number, ratio: string, error: string) =>
    `|ΔQ${subscript(k)}| / |ΔP| = ${ratio}; your answer is ${error} off.`,
  /**
   * Why mₖ is what it is: `paperEnd` (k next to an open end with the paper's Q₀ = Q₁: `end` is
   * Q₀ or Qₙ), `otherEnd` (the same knot under another end condition) or `inner` (a neighbour on
   * both sides, a closed curve's every knot).
   */
  distanceWhy: {
    paperEnd: (k: number, end: number, other: number) =>
      `Why: at the end Q${subscript(end)} = Q${subscript(k)} turns row P${subscript(k)} into 5ΔQ${subscript(k)} + ΔQ${subscript(other)} = 6ΔP; with ΔQ${subscript(other)} ≈ (√3 − 2)ΔQ${subscript(k)} that gives m${subscript(k)} ≈ 6 / (3 + √3) = 3 − √3 ≈ 1.268 (the paper’s 90/71), less than the √3 ≈ 1.732 of an inner knot, which has a neighbour on both sides.`,
    otherEnd: (k: number) =>
      `Why: P${subscript(k)} is next to an end, where the end condition sets the end row instead of the paper’s doubled control point, so m${subscript(k)} is neither the paper end’s 3 − √3 ≈ 1.268 nor the √3 ≈ 1.732 of an inner knot.`,
    inner: (k: number, before: number, after: number) =>
      `Why: row P${subscript(k)} is ΔQ${subscript(before)} + 4ΔQ${subscript(k)} + ΔQ${subscript(after)} = 6ΔP; with both neighbours ≈ (√3 − 2)ΔQ${subscript(k)} that gives 2√3 ΔQ${subscript(k)} = 6ΔP, so m${subscript(k)} ≈ √3 ≈ 1.732.`,
  },
  /** One degree's count in degreeResult's list (joined with `separator`). */
  degreeCount: (d: number, changed: number) => `degree ${d}: ${changed}`,
  degreeResult: (d: string, local: 'most' | 'least', counts: string, segments: number) =>
    `Degree ${d} is the ${local} local. Segments (of ${segments}) that moved more than 1 % of |ΔP|: ${counts}.`,
  /** One degree's ratio per step in degreeWhy's list. */
  degreeRatio: (d: number, ratio: string) => `${ratio} at degree ${d}`,
  degreeWhy: (ratios: string) =>
    `Why: each step away from the moved knot multiplies the change by the degree’s own ratio (a root of its Euler–Frobenius polynomial): ${ratios}. A higher degree is smoother and keeps more of the change at each step, so it is less local; near an open end the end condition changes the counts.`,
  /** One measured ratio in spacingResult's list (maths only: the same in every language). */
  ratioItem: (to: number, from: number, ratio: string) =>
    `m${subscript(to)}/m${subscript(from)} = ${ratio}`,
  spacingResult: (k: number, stays: boolean, ratios: string, worst: string, tolerance: string) =>
    `With chord spacing the ratios near P${subscript(k)} are ${ratios}: at most ${worst} from √3 − 2 ≈ −0.268, ${stays ? `within ±${tolerance}: it stays` : `beyond ±${tolerance}: it varies`}.`,
  /** `end`: the chord-spaced cubic's open ends (natural for the paper's end), null when closed. */
  spacingWhy: (stays: boolean, end: 'natural' | 'not-a-knot' | null): string =>
    `${
      stays
        ? 'Why: these knots’ chords are equal, so chord-length parameters are equal steps — the paper’s uniform spacing — and each step is √3 − 2 again.'
        : 'Why: with chords of different lengths the parameter steps differ, so each knot’s row of the system differs and so does the ratio; √3 − 2 belongs to equal steps.'
    } (The multipliers are the linear response at the knots’ own parameters${stays ? '' : '; a real move also changes the parameters'}${end === 'natural' ? '; natural ends, as the paper’s end has no chord-spaced twin' : end === 'not-a-knot' ? '; not-a-knot ends' : ''}.)`,
  score: (correct: number, total: number) => `Score: ${correct} of ${total}`,
  done: (correct: number, total: number) =>
    `Done: ${correct} of ${total} right. Start again, try the other set, or leave to explore the figure.`,
  noQuestion: (set: string, i: number) =>
    `Question ${i} of the set “${set}” does not fit its curve and is skipped.`,
  /** The live classroom (docs/classroom.md): a room's questions, paced by the teacher. */
  room: {
    send: 'Send',
    sent: 'Sent. You can change your answer and send it again until your teacher reveals it.',
    waiting: 'Waiting for your teacher to open a question.',
    over: 'The set is over. Your teacher may start another.',
    unanswered: 'You sent no answer to this question.',
    distanceTruth: (k: number, ratio: string) => `|ΔQ${subscript(k)}| / |ΔP| = ${ratio}.`,
  },
  /** The exercise set file's sentences (src/formats/exerciseSet.ts): one per problem found. */
  file: {
    /** Where a problem is: the set itself, or question `i` (from 1). */
    set: 'the exercise set',
    question: (i: number) => `question ${i}`,
    tooLong: (length: string, max: string) =>
      `The exercise set is ${length} characters long; the most read is ${max}.`,
    notJson: 'The exercise set is not JSON: check its brackets, commas and quotes.',
    notObject:
      'The exercise set must be a JSON object: { "version": 1, "title": …, "questions": […] }.',
    badFormat: (got: string) =>
      `The exercise set’s format must be "knotshift-exercises" (got ${got}).`,
    badVersion: (got: string) => `The exercise set’s version must be 1 (got ${got}).`,
    badTitle: (max: number, got: string) =>
      `The exercise set needs a title: a text of 1 to ${max} characters (got ${got}).`,
    badId: (got: string) =>
      `The exercise set’s id must be 1 to 40 letters, digits, - or _ (got ${got}).`,
    badMastery: (got: string) =>
      `The exercise set’s mastery must be a per cent from 0 to 100 (got ${got}).`,
    badQuestions: (max: number, got: string) =>
      `The exercise set needs a list of 1 to ${max} questions in "questions" (got ${got}).`,
    unknownKey: (where: string, key: string, known: string) =>
      `${where}: there is no field “${key}”; the fields are ${known}.`,
    notQuestion: (where: string) => `${where} must be an object: { "kind": …, "figure": … }.`,
    badKind: (where: string, got: string, known: string) =>
      `${where}: kind must be one of ${known} (got ${got}).`,
    badFigure: (where: string) =>
      `${where}: figure must be { "preset": NAME } or { "curve": "open" or "closed", "knots": [[x, y], …] }.`,
    presetAndKnots: (where: string) =>
      `${where}: the figure gives a preset and knots; give one of them.`,
    unknownPreset: (where: string, got: string, known: string) =>
      `${where}: there is no preset ${got}; the presets are ${known}.`,
    badCurve: (where: string, got: string) =>
      `${where}: curve must be "open" or "closed" (got ${got}).`,
    badKnots: (where: string, min: number, max: number, got: string) =>
      `${where}: knots must be a list of ${min} to ${max} points [x, y] (got ${got}).`,
    badKnot: (where: string, j: number, got: string) =>
      `${where}: knot ${j} must be [x, y], two finite numbers (got ${got}).`,
    badEnd: (where: string, got: string, known: string) =>
      `${where}: end must be one of ${known} (got ${got}).`,
    tooFewForEnd: (where: string, end: string, min: number, count: number) =>
      `${where}: ${end} ends need at least ${min} knots (the figure has ${count}).`,
    noMove: (where: string) =>
      `${where}: a figure of its own needs its move: k (the knot) and d (ΔP, [dx, dy]).`,
    badK: (where: string, lo: number, hi: number, got: string) =>
      `${where}: k must be a knot of the curve, ${lo}…${hi} (got ${got}).`,
    badD: (where: string, got: string) =>
      `${where}: d must be ΔP as [dx, dy], two finite numbers, not both 0 (got ${got}).`,
    badLimit: (where: string, got: string) =>
      `${where}: limit must be a share between 0 and 1 of the largest Dᵢ, such as 0.04 (got ${got}).`,
    limitNotSegment: (where: string) => `${where}: only a segment question takes a limit.`,
    localNotDegree: (where: string) => `${where}: only a degree question takes local.`,
    badLocal: (where: string, got: string) =>
      `${where}: local must be "most" or "least" (the most or the least local degree; got ${got}).`,
    badWords: (where: string, max: number) =>
      `${where}: words must be a text of at most ${max} characters.`,
    unsolvable: (where: string, why: string) => `${where}: the figure cannot be solved (${why}).`,
    noAnswer: {
      where: (where: string) =>
        `${where}: a where question needs Q_{k+1} on the curve: choose another k (or a closed curve).`,
      sign: (where: string) =>
        `${where}: a sign question needs Q_{k+2} on the curve: choose a k further from the end.`,
      segment: (where: string, limit: string) =>
        `${where}: no segment after knot k falls below ${limit} % of the largest Dᵢ: choose another k, or a larger limit.`,
      distance: (where: string) => `${where}: this move has no answer.`,
      /** `counts`: each degree and its segments changed, [[2, 6], [3, 6], [5, 10]]. */
      degreeTie: (where: string, local: 'most' | 'least', counts: readonly [number, number][]) =>
        `${where}: two degrees tie for the ${local} local (segments changed by more than 1 %: ${counts.map(([d, c]) => `degree ${d}: ${c}`).join(', ')}), so the question has no single answer: ask for the ${local === 'most' ? 'least' : 'most'} local ("local": "${local === 'most' ? 'least' : 'most'}"), or move a knot nearer an open end.`,
      degreeFew: (where: string, degree: number, fewest: number) =>
        `${where}: degree ${degree} needs at least ${fewest} knots; give the figure more.`,
      spacingSteps: (where: string) =>
        `${where}: a spacing question measures two steps each side of k: choose a k with two knots each side before an open end (a closed curve needs 6 knots), and no two neighbouring knots in the same place.`,
      spacingEnd: (where: string, off: string) =>
        `${where}: k is so near an end that even uniform spacing’s ratios there are up to ${off} from −0.268: choose a k further from the end, so the question is about the spacing.`,
      spacingClose: (where: string, worst: string) =>
        `${where}: the chord ratios are at most ${worst} from −0.268, too near the tolerance 0.02 to call: choose knots whose chords are clearly equal or clearly uneven.`,
    },
    /** A warning, not a refusal: the set still runs. */
    repeats: (where: string, earlier: number) =>
      `${where} asks about the same move as question ${earlier}, whose reveal already shows its answer.`,
    fetchFailed: (url: string, why: string) =>
      `The exercise set ${url} could not be fetched (${why}).`,
    otherOrigin: (url: string) =>
      `The exercise set must come from this page’s own site; ${url} is on another.`,
  },
};

// ----------------------------------------------------------------------------------------------

/** Presentation mode's lesson, which a clicker steps through (PageDown, →, Space; PageUp, ←). */
const lesson = {
  lesson: 'Lesson',
  prev: 'Previous step',
  next: 'Next step',
  fullscreen: 'Full screen',
  fullscreenHelp: 'Full screen (F); Escape leaves it.',
  position: (step: number, of: number, name: string) => `Step ${step} of ${of}: ${name}`,
  keys: 'PageDown, → or Space: next step; PageUp or ←: back; F: full screen.',
  badStep: '“lesson=” takes a step number (0, 1, 2 …): the lesson starts at its first step.',
  badSteps: (text: string, known: string) =>
    text === ''
      ? `“lesson-steps” names no step; the steps are: ${known}.`
      : `There is no lesson step “${text}”; the steps are: ${known}.`,
  steps: {
    move: 'the paper’s move',
    x10: 'the change ×10',
    x100: 'the change ×100',
    why1: 'why, step 1: away from the moved knot',
    why2: 'why, step 2: forward elimination',
    why3: 'why, step 3: back substitution',
    why4: 'why, step 4: the closed curve',
    influence: 'the influence map',
    exercise: 'predict, then reveal',
  } as Record<string, string>,
};

/** The "Compare degrees" view (src/parts/degrees, issue 27): degree 2, 3 and 5 side by side. */
const degrees = {
  title: 'Compare degrees',
  intro:
    'The same knots and the same move as in the figure, as B-splines of degree 2, 3 (the paper’s) and 5 through the knots, uniform spacing. A higher degree is smoother and less local: each step away from the moved knot keeps more of the change.',
  none: 'Move a knot in the figure to see how far its change spreads at each degree.',
  control:
    'This view compares a knot’s move: choose “Drag: knot points” and move a knot to compare degrees.',
  panel: (d: number) => (d === 3 ? 'Degree 3 (the paper’s)' : `Degree ${d}`),
  ratio: (r: string) => `ratio per step ${r}`,
  changed: (count: number, of: number) =>
    `${count} of ${of} segment${of === 1 ? '' : 's'} changed by more than 1\u00a0%`,
  ends: (end: End) => `open ends: ${END_NAMES[end]}`,
  tooFew: (d: number, fewest: number) => `Degree ${d} needs at least ${fewest} knots.`,
  stretch: (from: number, to: number, of: number) =>
    `A long curve: knots P${subscript(from)} … P${subscript(to)} of ${of.toLocaleString('en')} round the knot, cut where no degree’s change reaches (below 1e−16).`,
  label: (d: number, changed: string) =>
    `Degree ${d}: the curve before (solid) and after the move (dashed)${changed ? `; ${changed}` : ''}.`,
  key: 'Solid: before the move; dashed: after; shaded: segments that moved more than 1 % of |ΔPₖ|.',
};

/** Every string of the teaching parts, in English. */
export const enTeach = { why, influence, decay, exercise, lesson, degrees };

/** The shape of the teaching parts' strings in every language. */
export type TeachMessages = typeof enTeach;
