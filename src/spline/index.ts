/**
 * knotshift/spline — the math of Yamasaki & Aizawa (1987), "Variation of Control Vertices and Curve
 * of Uniform Cubic B-Spline with Shifting a Knot Point". Pure TypeScript: no DOM, no d3.
 * Indexing follows the paper; `indexing.ts` says how array indices map to it. Everything: the
 * math (`math.ts`), the paper's printed content (`paper-content.ts`) and the Catmull–Rom
 * comparison (`catmullRom.ts`, the package's `./spline/catmull-rom`).
 */
export * from './catmullRom.ts';
export * from './math.ts';
export * from './paper-content.ts';
