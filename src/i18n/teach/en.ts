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
  intro:
    'Row k is a unit move of knot Pₖ, column i is control point Qᵢ, and each cell is its multiplier mᵢ (ΔQᵢ = mᵢ ΔPₖ) for the curve shown. Click or tap a row to select that knot; on the focused map ↑ and ↓ go from row to row, Home and End to the first and last.',
  mapLabel: (curve: 'open' | 'closed', knots: number) =>
    `Influence matrix of the ${curve} curve with ${knots} knots: rows are knots, columns control points`,
  row: (k: number, moved: boolean, selected: boolean) =>
    `Row P${subscript(k)}${moved ? ', the moved knot' : ''}${selected ? ', selected' : ''}`,
  full: (cells: number, smallest: string) =>
    `None of the ${cells} cells is zero (the smallest |mᵢ| is ${smallest}): the inverse is full, so every knot moves every control point.`,
  zeros: (zeros: number, cells: number) =>
    `${zeros} of the ${cells} cells are zero to double precision (too far from the knot to be represented).`,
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
  legend: 'mᵢ: blue positive, red negative; the darker, the larger |mᵢ| (log scale, 10⁻⁶ … √3)',
  live: (k: number, cells: string, more: number) =>
    `Row P${subscript(k)}: ${cells}${more > 0 ? `; ${more} more cells, each smaller in size` : ''}.`,
  separator: ', ',
  none: 'No knot is selected: click or tap a row to read its multipliers here.',
};

// ----------------------------------------------------------------------------------------------

/** The decay in the figure: the segments' Dᵢ labels and the magnifier (src/view/teach/). */
const decay = {
  magnify: 'Magnify the change',
};

// ----------------------------------------------------------------------------------------------

/** Predict, then reveal (src/view/teach/exercisePanel.ts). */
const exercise = {
  title: 'Predict, then reveal',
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
