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
