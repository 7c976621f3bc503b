import type { STRINGS } from './KnotShiftDemo.ts';

/** The element's own message in Japanese: the twin of `STRINGS` in KnotShiftDemo.ts. */
export const STRINGS_JA: typeof STRINGS = {
  unchanged: (error) => `${error}図はそのままです。`,
};
