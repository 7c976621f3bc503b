// Figure handlers that ignore every gesture: for tests that only look at what is drawn.
export { NO_HANDLERS } from '../../src/view/figure/figure.ts';
