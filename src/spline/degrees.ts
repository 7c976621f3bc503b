/**
 * knotshift/spline/degrees — beyond the paper's uniform cubic (issue 27): B-splines of degree
 * 2 to 5 through the knots, uniform, chord-length or centripetal, open (scipy's not-a-knot, or
 * natural for odd degree) or closed (periodic), with their multipliers, the decay ratios
 * (Euler–Frobenius roots), the O(1) move and the re-solved move. A module of its own, so the
 * element and the `./spline` math (which never import it) stay the size they were.
 */
export { assertDegree, DEGREES, type Degree, SEAMS, type Seam } from './degree.ts';
export {
  curveDifferences,
  maxOnUnit,
  multiplierDifferences,
  segmentTotal,
} from './degreeDifferences.ts';
export { moveKnotDegree, type Respline, respline } from './degreeMove.ts';
export {
  assertKnot,
  circulant,
  knotLabels,
  splineMultipliers,
  uniformMultipliers,
} from './degreeMultipliers.ts';
export {
  cardinalBSpline,
  cardinalMultiplier,
  centreRow,
  DECAY_RATIOS,
  degreeWindow,
  eulerFrobeniusRoots,
} from './eulerFrobenius.ts';
export {
  type DegreeSpline,
  interpolate,
  minKnotsDegree,
  naturalOrders,
  resolveEnd,
  type SplineSpec,
} from './interpolate.ts';
export { centreOffset, cyclicKnotVector, openKnotVector } from './knotVectors.ts';
export { sampleSpline, splinePoint } from './sampleSpline.ts';
export { assertSpacing, knotParameters, SPACINGS, type Spacing } from './spacing.ts';

import type { Degree as D, Seam as S } from './degree.ts';
import { splineMultipliers as mult } from './degreeMultipliers.ts';
import type { Curve, End } from './indexing.ts';
import { type DegreeSpline as Built, interpolate as build } from './interpolate.ts';
import { sampleSpline as sample } from './sampleSpline.ts';
import type { Spacing as P } from './spacing.ts';

/** What a page's model asks for: the curve, its samples and, for knot k, the multipliers. */
export interface CurveModel {
  spline: Built;
  /** Interleaved control points (the spline's own array). */
  control: Float64Array;
  /** `samples` points along the curve (sampleSpline). */
  points: Float64Array;
  /** The multipliers of knot k, when asked for. */
  multipliers: Float64Array | null;
}

/**
 * One call for a page: `{degree, spacing, curve, knots}` (and an end or seam) to the control
 * points, `samples` points along the curve and, with `k`, that knot's multipliers.
 */
export function curveModel(
  spec: {
    degree: D;
    curve: Curve;
    knots: ArrayLike<number>;
    spacing?: P;
    end?: End;
    seam?: S;
  },
  samples: number,
  k?: number,
): CurveModel {
  const spline = build(spec);
  return {
    spline,
    control: spline.control,
    points: sample(spline, samples),
    multipliers: k === undefined ? null : mult(spline, k),
  };
}
