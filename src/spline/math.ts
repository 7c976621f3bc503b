/**
 * knotshift/spline — the math alone (the package's `./spline` entry, within its 6 kB budget):
 * solve, transforms, evaluation, multipliers, segment differences, the incremental move and the
 * paper's closed forms. The paper's printed tables and errata are in `./paper-content.ts`.
 */
export { fromTuples, toTuples } from './adapters.ts';
export { basisWeights, powerCoefficients } from './basis.ts';
export {
  catmullRomBezier,
  catmullRomDifferences,
  catmullRomSecondJumps,
} from './catmullRom.ts';
export { WINDOW } from './constants.ts';
export { maxAbsCubic } from './cubic.ts';
export { differencesFromMultipliers, segmentDifferences } from './differences.ts';
export { SplineError } from './errors.ts';
export { evaluate, type SegmentPoint, sampleCurve, segmentControlIndices } from './evaluate.ts';
export { knotsFromControl } from './forward.ts';
export {
  type Curve,
  ENDS,
  type End,
  firstIndex,
  knotCount,
  knotRange,
  minKnots,
  nFromKnotCount,
  segmentCount,
} from './indexing.ts';
export { type MoveResult, moveKnot, moveWindow } from './moveKnot.ts';
export { openCentreLimit, shiftMultipliers } from './multipliers.ts';
export { type AsPrinted, paperMultipliers, paperSegmentDifferences } from './paper.ts';
export { controlFromKnots } from './solve.ts';
