import {
  type DegreeSpline,
  interpolate,
  multiplierDifferences,
  respline,
  type SplineSpec,
  sampleSpline,
  segmentTotal,
  splineMultipliers,
} from '../spline/degrees.ts';
import type { Curve, End } from '../spline/index.ts';
import {
  type AppState,
  type Degree,
  degreeOf,
  knotsAfter,
  type Spacing,
  solvedEnd,
  spacingOf,
} from './state.ts';

/**
 * The figure beyond the paper's case (issue 27): a B-spline of the state's degree and spacing
 * through the same knots, before and after the same move of knot k. The after-curve is the
 * re-solved one (respline: the parameters recomputed from the moved knots, as a CAD tool does),
 * so with chord or centripetal spacing it is not linear in ΔP; `multipliers` are the linear
 * response at the before-parameters and `departure` says how far the true move is from it.
 *
 * Indexing. Knots keep the paper's labels (open P_1 … P_{n−1}, closed P_0 … P_n) and segments
 * theirs (array index + `first`). Control points are the spline's own: array index j is Q_{j +
 * firstLabel}. The paper's open cubic has n + 1 of them (Q_0 … Q_n, ends doubled, firstLabel 0);
 * every other open curve has scipy's not-a-knot ends and as many control points as knots, the
 * one at array index j centred near knot P_{j+1}, so it is labelled Q_{j+1} (firstLabel 1): Q_i
 * belongs to P_i, as in the paper's middle. A closed curve has one per knot, Q_i on P_i.
 */
export interface BeyondModel {
  degree: Degree;
  spacing: Spacing;
  curve: Curve;
  /** The end condition the curve is solved with (an open curve's; 'paper' when closed). */
  end: End;
  k: number | null;
  d: [number, number];
  /** Paper index of knot slot 0 and of segment 0 (1 open, 0 closed). */
  first: 0 | 1;
  before: DegreeSpline;
  /** The re-solved curve through the moved knots (the before-curve itself with no move). */
  after: DegreeSpline;
  /** Points along each curve (sampleSpline), interleaved, for drawing. */
  pointsBefore: Float64Array;
  pointsAfter: Float64Array;
  /** The linear response at the before-parameters, ΔQ ≈ m ΔP_k (array index j: Q_{j+firstLabel}); null with no k. */
  multipliers: Float64Array | null;
  /**
   * D_i per segment (array index i: segment i + first): max over the segment of |after − before|
   * / |ΔP_k| at the same fraction of each one's parameters; of the linear response when ΔP = 0.
   * Null with no k, or built without measures.
   */
  D: Float64Array | null;
  /**
   * How far the true move departs from the linear one, `max |after − linear| / |ΔP_k|` (respline);
   * 0 with uniform spacing to rounding; null without a move, or built without measures.
   */
  departure: number | null;
}

/** Points drawn per segment of a curve (a cubic piece needs ~12 for a smooth path at any zoom). */
export const SAMPLES_PER_SEGMENT = 12;

/** How many samples a curve of `count` knots gets. */
export function beyondSamples(curve: Curve, count: number): number {
  return SAMPLES_PER_SEGMENT * (curve === 'open' ? count - 1 : count) + 1;
}

/** The end an open curve is solved with (state.ts's solvedEnd: not-a-knot where the degree has not the state's). */
export const beyondEnd = solvedEnd;

/** The spline spec of a state's knots before the move. */
export function beyondSpec(s: AppState, knots: Float64Array = s.knots): SplineSpec {
  const end = beyondEnd(s);
  return {
    degree: degreeOf(s),
    curve: s.curve,
    knots,
    spacing: spacingOf(s),
    ...(end === undefined ? {} : { end }),
  };
}

/**
 * The beyond model of a state (knot mode: the paper's move of one knot), O(count): two solves,
 * the multipliers' column and, with `measures` (the default), the differences and respline's
 * departure. Those two sample every segment many times (about 140 ms at 1,000 knots, 1.2 s at
 * 10,000, where the rest takes 15 and 60 ms): the figure, which draws neither, asks without
 * them (D and departure null). Throws the library's SplineError where the state cannot be
 * solved (too few knots for the degree, equal neighbours under chord spacing, before or after
 * the move).
 */
export function buildBeyond(s: AppState, measures = true): BeyondModel {
  const spec = beyondSpec(s);
  const moved = s.k !== null && (s.d[0] !== 0 || s.d[1] !== 0);
  const count = s.knots.length / 2;
  const samples = beyondSamples(s.curve, count);
  let before: DegreeSpline;
  let after: DegreeSpline;
  let multipliers: Float64Array | null = null;
  let D: Float64Array | null = null;
  let departure: number | null = null;
  if (moved && measures) {
    const r = respline(spec, s.k!, s.d[0], s.d[1]);
    before = r.before;
    after = r.after;
    multipliers = r.multipliers;
    D = r.differences;
    departure = r.departure;
  } else {
    before = interpolate(spec);
    after = moved ? interpolate({ ...spec, knots: knotsAfter(s) }) : before;
    if (s.k !== null) {
      multipliers = splineMultipliers(before, s.k);
      if (measures && !moved) D = multiplierDifferences(before, multipliers);
    }
  }
  const pointsBefore = sampleSpline(before, samples);
  return {
    degree: degreeOf(s),
    spacing: spacingOf(s),
    curve: s.curve,
    end: before.end,
    k: s.k,
    d: [s.d[0], s.d[1]],
    first: s.curve === 'open' ? 1 : 0,
    before,
    after,
    pointsBefore,
    pointsAfter: after === before ? pointsBefore : sampleSpline(after, samples),
    multipliers,
    D,
    departure,
  };
}

/**
 * A drag frame's after-curve: the curve re-solved through `knotsAfter` (the moved knots) and
 * sampled into `out`, O(count); no multipliers, differences or departure (they come with the
 * release, buildBeyond). The caller bounds how often it runs (BEYOND_FRAME_LIMIT).
 */
export function beyondFrame(
  s: AppState,
  knots: Float64Array,
  out?: Float64Array,
): { after: DegreeSpline; points: Float64Array } {
  const after = interpolate(beyondSpec(s, knots));
  const points = sampleSpline(after, beyondSamples(s.curve, knots.length / 2), out);
  return { after, points };
}

/**
 * The most knots whose after-curve a drag frame re-solves: an O(count) banded solve and sampling,
 * measured (Node, this machine, degree 5 chord) at 1.7 ms a frame for 100 knots and 11 ms for
 * 1,000 (68 ms at 10,000). Above it the after-curve is hidden during the drag and drawn when it
 * ends; the frame moves only the knot.
 */
export const BEYOND_FRAME_LIMIT = 1000;

/** How many segments the beyond curve has (count − 1 open, count closed). */
export const beyondSegments = (m: BeyondModel): number => segmentTotal(m.before);
