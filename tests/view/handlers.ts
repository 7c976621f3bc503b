import type { FigureHandlers } from '../../src/view/figure/figure.ts';

const noop = () => {};

/** Figure handlers that ignore every gesture: for tests that only look at what is drawn. */
export const NO_HANDLERS: FigureHandlers = {
  shifting: () => null,
  shiftStart: noop,
  shift: noop,
  shiftEnd: noop,
  focusKnot: noop,
  keydown: noop,
  insert: noop,
};
