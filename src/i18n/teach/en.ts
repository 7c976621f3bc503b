// The teaching parts' own strings (issue 12: why √3, the influence matrix, the decay in the
// figure, the exercises): page only, like the share dialog's, so the element does not carry them.
// One block per part, each its own const, so the parts can grow apart.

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
      : `The after-curve and its control points (green) show the change ×${m}, not to scale; the knots stay where they are, and every number is the true one.`,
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
