// Types only: the element does not load the degree library until a degree is chosen (the lists
// below are the library's DEGREES and SPACINGS, tested equal in tests/model/state.test.ts).
import type { Degree } from '../spline/degree.ts';
import { type Curve, type End, minKnots, nFromKnotCount } from '../spline/index.ts';
import type { Spacing } from '../spline/spacing.ts';
import { knotWeights, unitControlMove } from './controlMove.ts';

/** What a drag moves: a knot point (the paper's case) or a control point (the local case). */
export type Mode = 'knot' | 'control';

/** A comparison curve through the same knots: none, or the uniform Catmull–Rom spline. */
export type Compare = 'none' | 'catmull-rom';

export type { Degree, Spacing };

/** The degrees a state may have (issue 27), lowest first: the library's DEGREES. */
export const DEGREES: readonly Degree[] = [2, 3, 4, 5];
/** The spacings a state may have, the paper's first: the library's SPACINGS. */
export const SPACINGS: readonly Spacing[] = ['uniform', 'chord', 'centripetal'];

export const MODES: readonly Mode[] = ['knot', 'control'];
export const COMPARES: readonly Compare[] = ['none', 'catmull-rom'];

/**
 * The page's whole state, as in the URL hash: the knots before the move (paper order: open
 * P_1…P_{n−1}, closed P_0…P_n, model units, y up) and the move in progress, one knot k by d (in
 * control mode: control point Q_k by d). `mode`, `end` and `compare` are left out at their
 * defaults (knot, paper, none), so every state from before them means what it meant.
 */
export interface AppState {
  curve: Curve;
  /**
   * Knots before the move, interleaved [x, y, …]. Never written once the state is made (an edit
   * makes a new array): the link and state-file writers keep each array's text.
   */
  knots: Float64Array;
  /** The moved knot (paper index; in control mode the moved control point), or null. */
  k: number | null;
  /** The move ΔP_k (in control mode ΔQ_k) in model units ([0, 0] when none). */
  d: [number, number];
  /** What a drag moves; absent: 'knot'. */
  mode?: Mode;
  /** The open curve's end condition; absent: 'paper' (a closed curve has none). */
  end?: End;
  /** The comparison curve; absent: 'none'. */
  compare?: Compare;
  /** The B-spline's degree (issue 27); absent: 3, the paper's. */
  degree?: Degree;
  /** The knots' parameter spacing (issue 27); absent: 'uniform', the paper's. */
  spacing?: Spacing;
}

/** The choices a state leaves out at their defaults. */
export type Choices = Pick<AppState, 'mode' | 'end' | 'compare' | 'degree' | 'spacing'>;

/** The state's mode, default 'knot'. */
export const modeOf = (s: Pick<AppState, 'mode'>): Mode => s.mode ?? 'knot';
/** The end condition in force: the state's for an open curve, 'paper' for a closed one. */
export const endOf = (s: Pick<AppState, 'end' | 'curve'>): End =>
  s.curve === 'open' ? (s.end ?? 'paper') : 'paper';
/** The state's comparison curve, default 'none'. */
export const compareOf = (s: Pick<AppState, 'compare'>): Compare => s.compare ?? 'none';

/** The state's degree, default 3 (the paper's cubic). */
export const degreeOf = (s: Pick<AppState, 'degree'>): Degree => s.degree ?? 3;
/** The state's parameter spacing, default 'uniform' (the paper's). */
export const spacingOf = (s: Pick<AppState, 'spacing'>): Spacing => s.spacing ?? 'uniform';
/** True when the state is the paper's own case: degree 3, uniform spacing. */
export const isPaperCubic = (s: Pick<AppState, 'degree' | 'spacing'>): boolean =>
  degreeOf(s) === 3 && spacingOf(s) === 'uniform';

/**
 * The ends an open curve can be solved with at the state's degree and spacing: all three for the
 * paper's uniform cubic; beyond it scipy's not-a-knot and, for odd degree, natural (the paper's
 * Q₀ = Q₁ is the uniform cubic's own; an even degree has no natural ends). Empty when closed.
 */
export function endsFor(s: Pick<AppState, 'curve' | 'degree' | 'spacing'>): readonly End[] {
  if (s.curve === 'closed') return [];
  if (isPaperCubic(s)) return ['paper', 'natural', 'not-a-knot'];
  return degreeOf(s) % 2 === 1 ? ['natural', 'not-a-knot'] : ['not-a-knot'];
}

/**
 * The end an open curve is solved with: the state's own where the degree and spacing allow it,
 * else not-a-knot (the state keeps its choice, which comes back with the paper's cubic).
 * Undefined for a closed curve, which has none.
 */
export function solvedEnd(
  s: Pick<AppState, 'curve' | 'end' | 'degree' | 'spacing'>,
): End | undefined {
  if (s.curve === 'closed') return undefined;
  const e = endOf(s);
  return endsFor(s).includes(e) ? e : 'not-a-knot';
}

/** The choices, written only where they differ from the defaults. */
export function choices(s: AppState): Choices {
  const out: Choices = {};
  if (modeOf(s) !== 'knot') out.mode = modeOf(s);
  if (s.end !== undefined && s.end !== 'paper') out.end = s.end;
  if (compareOf(s) !== 'none') out.compare = compareOf(s);
  if (degreeOf(s) !== 3) out.degree = degreeOf(s);
  if (spacingOf(s) !== 'uniform') out.spacing = spacingOf(s);
  return out;
}

/** A deep copy, so history snapshots never share buffers with the live state. */
export function cloneState(s: AppState): AppState {
  return { curve: s.curve, knots: s.knots.slice(), k: s.k, d: [s.d[0], s.d[1]], ...choices(s) };
}

/** True when two states describe the same figure. */
export function sameState(a: AppState, b: AppState): boolean {
  if (a.curve !== b.curve || a.k !== b.k || a.d[0] !== b.d[0] || a.d[1] !== b.d[1]) return false;
  if (modeOf(a) !== modeOf(b) || compareOf(a) !== compareOf(b)) return false;
  if (degreeOf(a) !== degreeOf(b) || spacingOf(a) !== spacingOf(b)) return false;
  if ((a.end ?? 'paper') !== (b.end ?? 'paper')) return false;
  if (a.knots.length !== b.knots.length) return false;
  for (let i = 0; i < a.knots.length; i++) if (a.knots[i] !== b.knots[i]) return false;
  return true;
}

/** Array index of knot P_k in a knots array (open curves start at P_1). */
export function knotSlot(curve: Curve, k: number): number {
  return curve === 'open' ? k - 1 : k;
}

/**
 * The knots after the move: `knots` with `d` added to knot k; in control mode `d` moves Q_k and
 * the knots follow from the forward transform (P_{k−1}, P_k, P_{k+1} by (1, 4, 1)/6 · d).
 */
export function knotsAfter(s: AppState, out?: Float64Array): Float64Array {
  const a = out ?? new Float64Array(s.knots.length);
  a.set(s.knots);
  if (s.k !== null && modeOf(s) === 'control') {
    const n = nFromKnotCount(s.knots.length / 2, s.curve);
    const w = knotWeights(unitControlMove(n, s.k, s.curve, endOf(s)), s.curve);
    for (let j = 0; j < w.length; j++) {
      if (w[j] === 0) continue;
      a[2 * j] = a[2 * j]! + w[j]! * s.d[0];
      a[2 * j + 1] = a[2 * j + 1]! + w[j]! * s.d[1];
    }
  } else if (s.k !== null) {
    const j = knotSlot(s.curve, s.k);
    a[2 * j] = a[2 * j]! + s.d[0];
    a[2 * j + 1] = a[2 * j + 1]! + s.d[1];
  }
  return a;
}

/** The fewest knots a curve takes with its end condition (a closed curve has none). */
export function fewestKnots(curve: Curve, end: End | undefined): number {
  return curve === 'open' ? minKnots(curve, end ?? 'paper') : minKnots(curve);
}

/**
 * The fewest knots a curve takes at a degree other than the paper's (interpolate.ts's
 * minKnotsDegree, without its module: the element does not load it until a degree is chosen).
 * An open curve beyond the uniform cubic has scipy's not-a-knot ends (natural ones when the
 * state asks for them and the degree is odd); at degree 3 uniform this is fewestKnots.
 */
export function fewestKnotsAt(
  curve: Curve,
  end: End | undefined,
  degree: Degree,
  spacing: Spacing,
): number {
  if (degree === 3 && spacing === 'uniform') return fewestKnots(curve, end);
  if (curve === 'closed') return 3;
  return end === 'natural' && degree % 2 === 1 ? 2 : degree + 1;
}

/**
 * The first pair of equal neighbouring knots (array slots j, j + 1, cyclic when closed), which
 * chord and centripetal spacing cannot measure, or null. Uniform spacing needs no such check.
 */
export function equalNeighbours(knots: Float64Array, curve: Curve): [number, number] | null {
  const count = knots.length / 2;
  const last = curve === 'closed' ? count : count - 1;
  for (let j = 0; j < last; j++) {
    const b = (j + 1) % count;
    if (knots[2 * j] === knots[2 * b] && knots[2 * j + 1] === knots[2 * b + 1]) return [j, b];
  }
  return null;
}
