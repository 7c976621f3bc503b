/** The most knots the page accepts from a link, a file or an attribute (the solver itself has no limit). */
export const MAX_KNOTS = 100_000;

/** The longest URL hash or attribute text the page parses (a 100,000-knot link fits comfortably). */
export const MAX_TEXT = 4_000_000;

/**
 * The longest URL the page writes (address bar, Copy link): below Firefox's 1 MiB
 * (`network.standard-url.max-length`, 1,048,576; a longer one makes `history.replaceState` throw)
 * and Chromium's 2 MiB (`url::kMaxURLChars`). Reading still accepts MAX_TEXT, so old links open.
 */
export const MAX_LINK = 1_000_000;

/**
 * From this many knots a state that comes in from outside (a link, an attribute, `el.state`,
 * postMessage, a state file, storage) is loaded in steps: read in one task, solved and drawn in
 * a later one, with a "Loading…" status between, so that no accepted input blocks the main
 * thread for more than a second (TASK_BUDGET).
 */
export const STEP_KNOTS = 5_000;

/**
 * Whether a state of `knots` knots is big: loaded in steps, its drawing time kept, asked before
 * it is restored (STEP_KNOTS or more). The one comparison with STEP_KNOTS.
 */
export function isBig(knots: number): boolean {
  return knots >= STEP_KNOTS;
}

/** Attribute text from which the element reads its state in a later task (about STEP_KNOTS knots). */
export const STEP_TEXT = 100_000;

/** What one task of a load may take, in ms: a stored figure expected to draw slower is not drawn unasked. */
export const TASK_BUDGET = 1_000;

/**
 * How many steps the "Why √3 and 2 − √3?" panel has (the link's step=1…WHY_STEPS): here, not in
 * why.ts, so the element's core that checks `step=` does not carry the derivation's model.
 */
export const WHY_STEPS = 4;
