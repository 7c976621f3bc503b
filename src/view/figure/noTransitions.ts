/**
 * d3-transition's `interrupt`, for d3-zoom alone (vite.config.ts resolves d3-zoom's import of
 * d3-transition here in builds). d3-zoom interrupts the zoom transitions it may have started on
 * the figure before each gesture; the figure starts none (no double-click zoom, no transition
 * passed to zoom.transform), so there is nothing to interrupt, and the bundle is spared
 * d3-transition, d3-timer and d3-ease (4.4 kB gzip).
 */
export function interrupt(): void {}

/**
 * d3-interpolate's `interpolateZoom`, for d3-zoom alone: d3-zoom uses it only to animate a zoom
 * transition, which the figure never starts. Importing d3-interpolate itself would keep d3-color
 * (4 kB gzip) in the bundle.
 */
export function interpolateZoom(): never {
  throw new Error('knotshift starts no zoom transitions (src/view/figure/noTransitions.ts)');
}
