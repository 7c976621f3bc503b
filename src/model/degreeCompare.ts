import {
  DECAY_RATIOS,
  type Degree,
  interpolate,
  minKnotsDegree,
  multiplierDifferences,
  resolveEnd,
  sampleSpline,
  splineMultipliers,
} from '../spline/degrees.ts';
import type { Curve, End } from '../spline/index.ts';
import { knotSlot } from './state.ts';

/** The degrees the "Compare degrees" view sets side by side (issue 27): less, the paper's, more. */
export const COMPARED_DEGREES: readonly Degree[] = [2, 3, 5];

/** A segment "changed" when D_i, its largest move per unit |ΔP_k|, is above this (1 %). */
export const CHANGED = 0.01;

/** Curve samples per segment in a panel (equal parameter steps: uniform spacing). */
const PER_SEGMENT = 12;
/** At most this many samples per curve, so a long curve's panel stays a cheap path. */
const MOST_SAMPLES = 4001;

/** One degree's panel: its curve before and after the move, its control polygons and its D_i. */
export interface DegreePanel {
  degree: Degree;
  /** The open curve's end condition this degree used (closed: 'paper', i.e. none). */
  end: End;
  /** Interleaved points along the curve before the move (sampleSpline). */
  before: Float64Array;
  /** The same after the move (the moved knots' curve); equal to `before` with no move. */
  after: Float64Array;
  /** Interleaved control points before and after. */
  controlBefore: Float64Array;
  controlAfter: Float64Array;
  /** Samples per segment in `before`/`after` (segment i is samples i·s … (i+1)·s), or 0 when thinned. */
  perSegment: number;
  /** D_i of the move (segment array index), or null with no move. */
  D: Float64Array | null;
  /** How many segments moved by more than CHANGED · |ΔP_k|; null with no move. */
  changed: number | null;
  /** The degree's decay ratio per step (the Euler–Frobenius root of largest modulus < 1). */
  ratio: number;
}

/** A degree the curve has too few knots for: the fewest it needs. */
export interface TooFew {
  degree: Degree;
  fewest: number;
}

/** The view's data: each compared degree's panel (or why it has none) and the move, if any. */
export interface DegreeComparison {
  curve: Curve;
  /** Segments of the curve (open: knots − 1, closed: knots). */
  segments: number;
  /** The moved knot (paper index), or null. */
  k: number | null;
  panels: (DegreePanel | TooFew)[];
}

/**
 * The end condition an open curve of `degree` takes in the comparison: the page's own at degree
 * 3; natural at another odd degree when the page's is natural; else not-a-knot (scipy's default).
 */
export function comparedEnd(degree: Degree, curve: Curve, end: End): End {
  if (curve === 'closed') return 'paper';
  if (degree === 3) return end;
  return end === 'natural' && degree % 2 === 1 ? 'natural' : resolveEnd(degree, curve, 'uniform');
}

/**
 * The same knots and the same move (knot k by d; k null: no move) at each of `degrees`, uniform
 * spacing: the curves from the degrees library (degree 3 with the paper's end is the paper's
 * path), D_i from its multipliers, and how many segments changed by more than 1 %. O(n) per
 * degree: for a settled change, never a drag frame.
 */
export function compareDegrees(
  knots: Float64Array,
  curve: Curve,
  end: End,
  k: number | null,
  d: readonly [number, number],
  degrees: readonly Degree[] = COMPARED_DEGREES,
): DegreeComparison {
  const count = knots.length / 2;
  const segments = curve === 'open' ? count - 1 : count;
  const moved = knots.slice();
  if (k !== null) {
    const j = knotSlot(curve, k);
    moved[2 * j] = moved[2 * j]! + d[0];
    moved[2 * j + 1] = moved[2 * j + 1]! + d[1];
  }
  const perSegment = segments * PER_SEGMENT + 1 <= MOST_SAMPLES ? PER_SEGMENT : 0;
  const samples = perSegment ? segments * PER_SEGMENT + 1 : MOST_SAMPLES;
  const panels = degrees.map((degree): DegreePanel | TooFew => {
    const e = comparedEnd(degree, curve, end);
    const fewest = minKnotsDegree(degree, curve, e);
    if (count < fewest) return { degree, fewest };
    const spline = interpolate({ degree, curve, knots, end: e });
    const before = sampleSpline(spline, samples);
    const controlBefore = spline.control.slice();
    let after = before;
    let controlAfter = controlBefore;
    let D: Float64Array | null = null;
    let changed: number | null = null;
    if (k !== null) {
      const m = splineMultipliers(spline, k);
      D = multiplierDifferences(spline, m);
      changed = 0;
      for (let i = 0; i < D.length; i++) if (D[i]! > CHANGED) changed++;
      controlAfter = controlBefore.slice();
      for (let i = 0; i < m.length; i++) {
        controlAfter[2 * i] = controlAfter[2 * i]! + m[i]! * d[0];
        controlAfter[2 * i + 1] = controlAfter[2 * i + 1]! + m[i]! * d[1];
      }
      after = sampleSpline(interpolate({ degree, curve, knots: moved, end: e }), samples);
    }
    return {
      degree,
      end: e,
      before,
      after,
      controlBefore,
      controlAfter,
      perSegment,
      D,
      changed,
      ratio: DECAY_RATIOS[degree]![0]!,
    };
  });
  return { curve, segments, k, panels };
}

/** True for a degree the curve has knots enough for. */
export const hasPanel = (p: DegreePanel | TooFew): p is DegreePanel => 'before' in p;

/** From this many knots on, the view compares a stretch round the knot, not the whole curve. */
export const LONG = 161;
/** The stretch's half-width in knots: past degreeWindow(5) = 45, where a cut changes D_i by < 1e-16. */
export const HALF = 60;

/** The knots the view compares: the whole curve, or on a long one the stretch round a knot. */
export interface Stretch {
  knots: Float64Array;
  curve: Curve;
  /** The end condition of the stretch (a closed curve's stretch is open: a cut each side). */
  end: End;
  /** The moved knot in the stretch's own paper indexing, or null. */
  k: number | null;
  /** The paper indices of its first and last knot on the curve, and the curve's knot count; null: all. */
  shown: { from: number; to: number; of: number } | null;
}

/**
 * What the view compares for a curve of `knots`: all of it, or from LONG knots on the 2·HALF + 1
 * knots round `k` (or round `centre` with no move), so a settled change costs O(1), not O(n), on
 * a 100,000-knot curve. The cut is HALF knots from k: the multipliers have decayed below 1e-16
 * by then at every degree (degreeWindow), so D_i > 1 % and the count are those of the whole
 * curve. An open curve's stretch keeps the curve's own end where it reaches one.
 */
export function comparedStretch(
  knots: Float64Array,
  curve: Curve,
  end: End,
  k: number | null,
  centre: number,
): Stretch {
  const count = knots.length / 2;
  if (count < LONG) return { knots, curve, end, k, shown: null };
  const first = curve === 'open' ? 1 : 0;
  const at = k ?? centre;
  let from = at - HALF;
  let to = at + HALF;
  if (curve === 'open') {
    from = Math.max(first, from);
    to = Math.min(first + count - 1, to);
  }
  const out = new Float64Array(2 * (to - from + 1));
  for (let p = from; p <= to; p++) {
    const slot = (((p - first) % count) + count) % count;
    out[2 * (p - from)] = knots[2 * slot]!;
    out[2 * (p - from) + 1] = knots[2 * slot + 1]!;
  }
  const wrap = (p: number) => (((p % count) + count) % count) + first;
  return {
    knots: out,
    curve: 'open',
    // A closed curve's stretch has two cuts: the paper's end there, like any other far away.
    end: curve === 'open' ? end : 'paper',
    k: k === null ? null : k - from + 1,
    shown: {
      from: curve === 'open' ? from : wrap(from),
      to: curve === 'open' ? to : wrap(to),
      of: count,
    },
  };
}
