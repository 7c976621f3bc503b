/**
 * knotshift/spline — the math of Yamasaki & Aizawa (1987), "Variation of Control Vertices and Curve
 * of Uniform Cubic B-Spline with Shifting a Knot Point". Pure TypeScript: no DOM, no d3.
 * Indexing follows the paper; `indexing.ts` says how array indices map to it.
 */
export { fromTuples, toTuples } from './adapters.ts';
export { basisWeights, powerCoefficients } from './basis.ts';
export { maxAbsCubic } from './cubic.ts';
export { differencesFromMultipliers, segmentDifferences } from './differences.ts';
export { type Erratum, type ErratumCheck, errata } from './errata.ts';
export { SplineError } from './errors.ts';
export { evaluate, type SegmentPoint, sampleCurve, segmentControlIndices } from './evaluate.ts';
export { knotsFromControl } from './forward.ts';
export {
  type Curve,
  firstIndex,
  knotCount,
  knotRange,
  minKnots,
  nFromKnotCount,
  segmentCount,
} from './indexing.ts';
export { type MoveResult, moveKnot } from './moveKnot.ts';
export { openCentreLimit, shiftMultipliers } from './multipliers.ts';
export { type AsPrinted, paperMultipliers, paperSegmentDifferences } from './paper.ts';
export { type PrintedTable, printedTable } from './printed.ts';
export { controlFromKnots } from './solve.ts';
