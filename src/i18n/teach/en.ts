// The teaching parts' own strings (issue 12: why √3, the influence matrix, the decay in the
// figure, the exercises): page only, like the share dialog's, so the element does not carry them.
// One block per part, each its own const, so the parts can grow apart.
import { subscript } from '../en.ts';

/** The "Why √3 and 2 − √3?" panel (src/view/teach/whyPanel.ts). */
const why = {
  title: 'Why √3 and 2 − √3?',
};

// ----------------------------------------------------------------------------------------------

/** The influence matrix (src/view/teach/influenceMap.ts). */
const influence = {
  title: 'The influence matrix',
};

// ----------------------------------------------------------------------------------------------

/** The decay in the figure: the segments' Dᵢ labels and the magnifier (src/view/teach/). */
const decay = {
  magnify: 'Magnify the change',
};

// ----------------------------------------------------------------------------------------------

/** Predict, then reveal (src/view/teach/exercisePanel.ts, the guess marker guessMarker.ts). */
const exercise = {
  title: 'Predict, then reveal',
  intro:
    'Test your understanding: the page sets up a move and hides what it does; you predict, then reveal the answer on the figure. The score stays on this page: nothing is sent or stored.',
  setLabel: 'Exercise set',
  /** The built-in sets' names, by id (src/model/exercises.ts); an unnamed set shows its id. */
  sets: { basics: 'Basics: open curves', closed: 'Closed curves' } as Record<string, string>,
  start: 'Start exercises',
  leave: 'Leave exercises',
  again: 'Start again',
  progress: (set: string, i: number, total: number) => `${set}: question ${i} of ${total}`,
  move: (curve: 'open' | 'closed', n: number, k: number, dx: string, dy: string) =>
    `${curve === 'open' ? 'An open' : 'A closed'} curve, n = ${n}: knot P${subscript(k)} moves by ΔP = (${dx}, ${dy}). The after-curve, the tables and the plots are hidden until you reveal.`,
  ask: {
    where: (i: number) =>
      `Where will control point Q${subscript(i)} go? Drag the ring on the figure to your guess, or focus it and use the arrow keys (Shift: ×10); Enter reveals.`,
    sign: (i: number) => `Which sign will the multiplier m${subscript(i)} have?`,
    segment: (k: number) =>
      `Going right from knot P${subscript(k)}, which is the first segment whose difference Dᵢ is below 4 % of the largest?`,
    distance: (k: number) =>
      `How far does control point Q${subscript(k)} move, as a multiple of |ΔP|? (Within ±0.01 counts.)`,
  },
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
  badSegment: (text: string, first: number, last: number) =>
    `“${text}” is not a segment number: give a whole number from ${first} to ${last}.`,
  badNumber: (text: string) => `“${text}” is not a number: give one such as 1.5.`,
  right: 'Right.',
  wrong: 'Not quite.',
  whereResult: (label: string, x: string, y: string, error: string, percent: string) =>
    `The true ${label} is (${x}, ${y}); your guess is ${error} units away, ${percent} % of how far it moved (within 20 % counts).`,
  whereWhy: (k: number, i: number, m: string, against: boolean) =>
    `Why: ΔQ${subscript(i)} = m${subscript(i)} ΔP with m${subscript(i)} = ${m}: ${against ? `the neighbour of the most-moved point Q${subscript(k)} moves against ΔP, by about 0.268 of |ΔQ${subscript(k)}| (the ratio √3 − 2 per step).` : 'here it moves with ΔP.'}`,
  signResult: (i: number, m: string) => `m${subscript(i)} = ${m}.`,
  signWhy:
    'Why: away from k each multiplier is about √3 − 2 ≈ −0.268 times the one before, so the signs alternate: +, −, +, − …',
  segmentResult: (segment: number, D: string, previous: string) =>
    `Segment ${segment} is the first below 4 %: D = ${D} % (the one before it, ${previous} %).`,
  segmentWhy:
    'Why: the differences fall by about 2 − √3 ≈ 0.268 per segment (100 %, 14 %, 3.7 % …), so three segments away they are below 4 %.',
  distanceResult: (k: number, ratio: string, error: string) =>
    `|ΔQ${subscript(k)}| / |ΔP| = ${ratio}; your answer is ${error} off.`,
  distanceWhy:
    'Why: at the end Q₀ = Q₁ turns the first row into 5ΔQ₁ + ΔQ₂ = 6ΔP; with ΔQ₂ ≈ (√3 − 2)ΔQ₁ that gives m₁ ≈ 6 / (3 + √3) = 3 − √3 ≈ 1.268 (the paper’s 90/71), less than the √3 ≈ 1.732 of an inner knot, which has a neighbour on both sides.',
  score: (correct: number, total: number) => `Score: ${correct} of ${total}`,
  done: (correct: number, total: number) =>
    `Done: ${correct} of ${total} right. Start again, try the other set, or leave to explore the figure.`,
  noQuestion: (set: string, i: number) =>
    `Question ${i} of the set “${set}” does not fit its curve and is skipped.`,
};

// ----------------------------------------------------------------------------------------------

/** The link's teaching keys (step=, exercise=; src/formats/teachLink.ts). */
const link = {
  badStep: (text: string, max: number) =>
    `“step=${text}” is not a step: give a whole number from 1 to ${max}.`,
  badExercise: (text: string, known: string) =>
    `There is no exercise set “${text}”; the sets are: ${known}.`,
  twice: (key: string) => `The link gives “${key}” twice.`,
};

/** Every string of the teaching parts, in English. */
export const enTeach = { why, influence, decay, exercise, link };

/** The shape of the teaching parts' strings in every language. */
export type TeachMessages = typeof enTeach;
