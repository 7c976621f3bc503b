/** The most knots the page accepts from a link, a file or an attribute (the solver itself has no limit). */
export const MAX_KNOTS = 100_000;

/** The longest URL hash or attribute text the page parses (a 100,000-knot link fits comfortably). */
export const MAX_TEXT = 4_000_000;
