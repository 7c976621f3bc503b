import {
  type Curve,
  controlFromKnots,
  differencesFromMultipliers,
  firstIndex,
  maxAbsCubic,
  moveKnot,
  nFromKnotCount,
  type PrintedTable,
  paperMultipliers,
  paperSegmentDifferences,
  powerCoefficients,
  printedTable,
  segmentControlIndices,
  shiftMultipliers,
} from '../spline/index.ts';
import { type AppState, knotSlot } from './state.ts';

/**
 * Everything the view draws, derived from the state by the spline module. The view reads it and
 * never solves; during a drag `drag()` updates it in O(1) with the incremental moveKnot.
 */
export interface Model {
  curve: Curve;
  /** The paper's n: control points Q_0…Q_n. */
  n: number;
  /** The moved knot, or null. */
  k: number | null;
  /** ΔP_k. */
  d: [number, number];
  /** Paper index of knot array slot 0 (1 open, 0 closed); segments likewise. */
  first: 0 | 1;
  knotsBefore: Float64Array;
  knotsAfter: Float64Array;
  controlBefore: Float64Array;
  controlAfter: Float64Array;
  /** The multipliers and differences of a unit move of knot k; null with no k. */
  exact: Multipliers | null;
  /** The paper's corrected closed forms; null with no k or where the paper has none. */
  paper: Multipliers | null;
  /** The printed tables, for the paper's own n and k only. */
  printed: PrintedTable | null;
}

/** m_i (index i = 0…n) and D_i (segment array index, see firstIndex). */
export interface Multipliers {
  m: Float64Array;
  D: Float64Array;
}

/** Builds the model of a state: two solves and, with a move, the exact and paper multipliers. */
export function buildModel(s: AppState): Model {
  const n = nFromKnotCount(s.knots.length / 2, s.curve);
  const controlBefore = controlFromKnots(s.knots, s.curve);
  const knotsAfter = s.knots.slice();
  const controlAfter = controlBefore.slice();
  const model: Model = {
    curve: s.curve,
    n,
    k: null,
    d: [0, 0],
    first: firstIndex(s.curve),
    knotsBefore: s.knots,
    knotsAfter,
    controlBefore,
    controlAfter,
    exact: null,
    paper: null,
    printed: null,
  };
  if (s.k !== null) {
    setMovedKnot(model, s.k);
    drag(model, s.d[0], s.d[1]);
    resolveAfter(model);
  }
  return model;
}

/** Starts (or switches) the move to knot k: computes its multipliers; d stays as it is (0 for a new move). */
export function setMovedKnot(model: Model, k: number): void {
  model.k = k;
  const m = shiftMultipliers(model.n, k, model.curve);
  model.exact = { m, D: differencesFromMultipliers(m, model.curve) };
  const pm = paperMultipliers(model.n, k, model.curve);
  model.paper = pm && { m: pm, D: paperSegmentDifferences(model.n, k, model.curve)! };
  model.printed = printedTable(model.n, k, model.curve);
}

/**
 * Adds (ddx, ddy) to the move in progress: moves knot k and updates the control points in O(1)
 * with the incremental moveKnot. Returns the changed control-point range.
 */
export function drag(model: Model, ddx: number, ddy: number): { from: number; count: number } {
  if (model.k === null) throw new Error('drag() needs a moved knot: call setMovedKnot first');
  const j = knotSlot(model.curve, model.k);
  model.knotsAfter[2 * j] = model.knotsAfter[2 * j]! + ddx;
  model.knotsAfter[2 * j + 1] = model.knotsAfter[2 * j + 1]! + ddy;
  model.d = [model.d[0] + ddx, model.d[1] + ddy];
  return moveKnot(model.controlAfter, model.curve, model.k, ddx, ddy);
}

/**
 * Re-solves the after-curve from its knots (O(n)), ending any rounding drift of many incremental
 * updates: called when a gesture ends. The knot after the move is set to before + d exactly.
 */
export function resolveAfter(model: Model): void {
  model.knotsAfter.set(model.knotsBefore);
  if (model.k !== null) {
    const j = knotSlot(model.curve, model.k);
    model.knotsAfter[2 * j] = model.knotsBefore[2 * j]! + model.d[0];
    model.knotsAfter[2 * j + 1] = model.knotsBefore[2 * j + 1]! + model.d[1];
  }
  controlFromKnots(model.knotsAfter, model.curve, model.controlAfter);
}

/** Is there a move to measure: a moved knot and a non-zero ΔP? */
function moving(model: Model): boolean {
  return model.k !== null && (model.d[0] !== 0 || model.d[1] !== 0);
}

/**
 * The measured multiplier of control point i: the signed ratio ΔQ_i·ΔP_k / |ΔP_k|² from the
 * figure's before and after control points; null with no move or a zero move.
 */
export function measuredMultiplier(model: Model, i: number): number | null {
  const [dx, dy] = model.d;
  const d2 = dx * dx + dy * dy;
  if (model.k === null || d2 === 0) return null;
  const qx = model.controlAfter[2 * i]! - model.controlBefore[2 * i]!;
  const qy = model.controlAfter[2 * i + 1]! - model.controlBefore[2 * i + 1]!;
  return (qx * dx + qy * dy) / d2;
}

/**
 * Measured multipliers for every control point (O(n)), or only for the indices `only` (NaN
 * elsewhere: what a drag frame's plot shows); null with no or a zero move.
 */
export function measuredMultipliers(model: Model, only?: readonly number[]): Float64Array | null {
  if (!moving(model)) return null;
  if (only) {
    const out = new Float64Array(model.n + 1).fill(Number.NaN);
    for (const i of only) out[i] = measuredMultiplier(model, i)!;
    return out;
  }
  const out = new Float64Array(model.n + 1);
  for (let i = 0; i <= model.n; i++) out[i] = measuredMultiplier(model, i)!;
  return out;
}

/**
 * Measured D_i from the figure: the max of |Σ x_j(t) μ_j| with the measured μ (segment array
 * index j); with `only` (paper segment indices), just those, NaN elsewhere.
 */
export function measuredDifferences(model: Model, only?: readonly number[]): Float64Array | null {
  if (!only) {
    const mu = measuredMultipliers(model);
    return mu && differencesFromMultipliers(mu, model.curve);
  }
  if (!moving(model)) return null;
  const out = new Float64Array(model.exact?.D.length ?? 0).fill(Number.NaN);
  for (const i of only) out[i - model.first] = measuredDifference(model, i - model.first)!;
  return out;
}

/** Measured D of one segment (array index j) from the figure's control points; null with no move. */
export function measuredDifference(model: Model, j: number): number | null {
  if (!moving(model)) return null;
  const count = model.n + 1;
  const i = j + model.first;
  const mu = segmentControlIndices(count, model.curve, i).map((c) => measuredMultiplier(model, c)!);
  const [c0, c1, c2, c3] = powerCoefficients(mu[0]!, mu[1]!, mu[2]!, mu[3]!);
  return maxAbsCubic(c0, c1, c2, c3);
}

/** Why a state cannot be drawn (the solver's SplineError message), or null when it can. */
export function unsolvable(s: AppState): string | null {
  try {
    buildModel(s);
    return null;
  } catch (e) {
    return (e as Error).message;
  }
}
