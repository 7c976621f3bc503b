/** The pick radius around a knot or the curve, in px: a 44 px touch target. */
export const TOUCH_RADIUS = 22;
