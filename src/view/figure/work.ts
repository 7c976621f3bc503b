/**
 * What the figure has done, counted (never timed): the tests of a drag frame's budget reset it,
 * draw a frame and read it, so a frame whose work grows with n fails on any machine.
 */
export const work = {
  /** Label candidates scored by placeLabels (each one a pass over the obstacles). */
  candidates: 0,
  /** Points written into path data (a PathWriter command or Bézier segment). */
  points: 0,
  /** Values the view computes from the model itself: curve points evaluated, points magnified. */
  values: 0,
};

/** Sets every count back to 0. */
export function resetWork(): void {
  work.candidates = 0;
  work.points = 0;
  work.values = 0;
}
