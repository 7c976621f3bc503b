/**
 * What d3-scale imports from d3-interpolate, for scales with number ranges alone (vite.config.ts
 * resolves d3-scale's import here in builds). Every scale of the figure and the plots maps numbers
 * to pixels; d3-interpolate's module also holds the colour, date and string interpolators, whose
 * top-level code keeps d3-color (4 kB gzip) in any bundle that imports it.
 * tests/view/scaleNumbers.test.ts holds each of these to d3-interpolate's own.
 */

type Between = (a: number, b: number) => (t: number) => number;

/** d3-interpolate's `interpolateNumber`. */
export const interpolateNumber: Between = (a, b) => (t) => a * (1 - t) + b * t;

/** d3-interpolate's `interpolateRound`. */
export const interpolateRound: Between = (a, b) => (t) => Math.round(a * (1 - t) + b * t);

/** d3-scale's default interpolator, for numbers. */
export const interpolate = interpolateNumber;

/** d3-interpolate's `piecewise`, numbers only: `values` joined by `between`, t ∈ [0, 1]. */
export function piecewise(between: Between | number[], values?: number[]): (t: number) => number {
  const [f, v] =
    values === undefined ? [interpolateNumber, between as number[]] : [between as Between, values];
  const n = v.length - 1;
  const parts = Array.from({ length: Math.max(0, n) }, (_, i) => f(v[i]!, v[i + 1]!));
  return (t) => {
    const s = t * n;
    const i = Math.max(0, Math.min(n - 1, Math.floor(s)));
    return parts[i]!(s - i);
  };
}
