import {
  type Curve,
  controlFromKnots,
  differencesFromMultipliers,
  differencesFromPrinted,
  type End,
  firstIndex,
  moveKnot,
  nFromKnotCount,
  type PrintedTable,
  type Provenance,
  paperMultipliers,
  paperSegmentDifferences,
  printedMultipliers,
  printedTable,
  reproduces,
  shiftMultipliers,
  table2Provenance,
} from '../spline/index.ts';
import { type ControlMove, controlMove } from './controlMove.ts';
import { type AppState, endOf, knotSlot, knotsAfter, type Mode, modeOf } from './state.ts';

/**
 * Everything the view draws, derived from the state by the spline module. The view reads it and
 * never solves; during a shift `shiftKnot()` updates it in O(1) with the incremental moveKnot.
 */
export interface Model {
  curve: Curve;
  /** The paper's n: control points Q_0…Q_n. */
  n: number;
  /** What a drag moves: in control mode k and d are the moved control point Q_k and ΔQ_k. */
  mode: Mode;
  /** The end condition in force (an open curve's; 'paper' for a closed one). */
  end: End;
  /** The moved knot (control mode: control point), or null. */
  k: number | null;
  /** ΔP_k (control mode: ΔQ_k). */
  d: [number, number];
  /** Control mode's move of Q_k (its ΔQ, D and knot weights) and the knot move beside it; else null. */
  control: ControlMove | null;
  /** Paper index of knot array slot 0 (1 open, 0 closed); segments likewise. */
  first: 0 | 1;
  knotsBefore: Float64Array;
  knotsAfter: Float64Array;
  controlBefore: Float64Array;
  controlAfter: Float64Array;
  /**
   * The multipliers and differences of a unit move of knot k; null with no k. In control mode
   * the unit move of Q_k: m_i = ΔQ_i / ΔQ_k and D_i normalised by |ΔQ_k|.
   */
  exact: Multipliers | null;
  /** The paper's corrected closed forms; null with no k or where the paper has none. */
  paper: Multipliers | null;
  /** The printed tables, for the paper's own n and k only. */
  printed: PrintedTable | null;
  /**
   * Table 2's provenance, with `printed`: m is the printed Table 1 completed to i = 0…n (end
   * conditions, symmetry about k) and D the differences computed from it, which round to Table 2.
   */
  fromPrinted: FromPrinted | null;
}

/** Table 2 recomputed from the printed Table 1, and how many printed D_i each candidate reproduces. */
export interface FromPrinted extends Multipliers {
  /** This table: D from the printed Table 1 (`fromPrinted`) and the exact D (`exact`). */
  here: Provenance;
  /** Tables 2(a) and 2(b) together. */
  both: Provenance;
}

/** m_i (index i = 0…n) and D_i (segment array index, see firstIndex). */
export interface Multipliers {
  m: Float64Array;
  D: Float64Array;
}

/** Builds the model of a state: two solves and, with a move, the exact and paper multipliers. */
export function buildModel(s: AppState): Model {
  const n = nFromKnotCount(s.knots.length / 2, s.curve);
  const end = endOf(s);
  const controlBefore = controlFromKnots(s.knots, s.curve, undefined, end);
  const knotsAfter = s.knots.slice();
  const controlAfter = controlBefore.slice();
  const model: Model = {
    curve: s.curve,
    n,
    mode: modeOf(s),
    end,
    k: null,
    d: [0, 0],
    control: null,
    first: firstIndex(s.curve),
    knotsBefore: s.knots,
    knotsAfter,
    controlBefore,
    controlAfter,
    exact: null,
    paper: null,
    printed: null,
    fromPrinted: null,
  };
  if (s.k !== null) {
    setMovedKnot(model, s.k);
    shiftKnot(model, s.d[0], s.d[1]);
    resolveAfter(model);
  }
  return model;
}

/** Starts (or switches) the move to knot k: computes its multipliers; d stays as it is (0 for a new move). */
export function setMovedKnot(model: Model, k: number): void {
  model.k = k;
  if (model.mode === 'control') {
    const c = controlMove(model.n, k, model.curve, model.end);
    model.control = c;
    model.exact = { m: c.m, D: c.D };
    model.paper = model.printed = model.fromPrinted = null;
    return;
  }
  model.control = null;
  const m = shiftMultipliers(model.n, k, model.curve, undefined, model.end);
  model.exact = { m, D: differencesFromMultipliers(m, model.curve) };
  // The paper's formulas and tables are for its own ends: none under another condition.
  const paperEnds = model.end === 'paper';
  const pm = paperEnds ? paperMultipliers(model.n, k, model.curve) : null;
  model.paper = pm && { m: pm, D: paperSegmentDifferences(model.n, k, model.curve)! };
  model.printed = paperEnds ? printedTable(model.n, k, model.curve) : null;
  const t = model.printed;
  if (t) {
    const D = differencesFromPrinted(t);
    const here = { fromPrinted: reproduces(t, D), exact: reproduces(t, model.exact.D) };
    model.fromPrinted = { m: printedMultipliers(t), D, here, both: table2Provenance() };
  } else model.fromPrinted = null;
}

/**
 * Shifts knot k further by (ddx, ddy), the paper's verb: moves the knot and updates the control
 * points in O(1) with the incremental moveKnot. Returns the changed control-point range.
 */
export function shiftKnot(model: Model, ddx: number, ddy: number): { from: number; count: number } {
  if (model.k === null) throw new Error('shiftKnot() needs a moved knot: call setMovedKnot first');
  if (model.control) return shiftControl(model, model.control, ddx, ddy);
  const j = knotSlot(model.curve, model.k);
  model.knotsAfter[2 * j] = model.knotsAfter[2 * j]! + ddx;
  model.knotsAfter[2 * j + 1] = model.knotsAfter[2 * j + 1]! + ddy;
  model.d = [model.d[0] + ddx, model.d[1] + ddy];
  return moveKnot(model.controlAfter, model.curve, model.k, ddx, ddy, model.end);
}

/**
 * Re-solves the after-curve from its knots (O(n)), ending any rounding drift of many incremental
 * updates: called when a gesture ends. The knot after the move is set to before + d exactly.
 */
export function resolveAfter(model: Model): void {
  if (model.control) {
    // ΔQ and ΔP are linear in d: before + d·m and before + d·w, exactly 0 where m and w are.
    const { m, w } = model.control;
    const [dx, dy] = model.d;
    for (let i = 0; i < m.length; i++) {
      model.controlAfter[2 * i] = model.controlBefore[2 * i]! + m[i]! * dx;
      model.controlAfter[2 * i + 1] = model.controlBefore[2 * i + 1]! + m[i]! * dy;
    }
    for (let j = 0; j < w.length; j++) {
      model.knotsAfter[2 * j] = model.knotsBefore[2 * j]! + w[j]! * dx;
      model.knotsAfter[2 * j + 1] = model.knotsBefore[2 * j + 1]! + w[j]! * dy;
    }
    return;
  }
  model.knotsAfter.set(model.knotsBefore);
  if (model.k !== null) {
    const j = knotSlot(model.curve, model.k);
    model.knotsAfter[2 * j] = model.knotsBefore[2 * j]! + model.d[0];
    model.knotsAfter[2 * j + 1] = model.knotsBefore[2 * j + 1]! + model.d[1];
  }
  controlFromKnots(model.knotsAfter, model.curve, model.controlAfter, model.end);
}

/**
 * Control mode's shift, O(1): Q_k (and the end copy that follows it) by (ddx, ddy), and the
 * knots the forward transform moves, only P_{k−1}, P_k, P_{k+1}. Returns the changed range.
 */
function shiftControl(
  model: Model,
  c: ControlMove,
  ddx: number,
  ddy: number,
): { from: number; count: number } {
  for (const i of c.changed) {
    model.controlAfter[2 * i] = model.controlAfter[2 * i]! + c.m[i]! * ddx;
    model.controlAfter[2 * i + 1] = model.controlAfter[2 * i + 1]! + c.m[i]! * ddy;
  }
  for (const j of c.moved) {
    model.knotsAfter[2 * j] = model.knotsAfter[2 * j]! + c.w[j]! * ddx;
    model.knotsAfter[2 * j + 1] = model.knotsAfter[2 * j + 1]! + c.w[j]! * ddy;
  }
  model.d = [model.d[0] + ddx, model.d[1] + ddy];
  return c.range;
}

/** Is there a move: a moved knot and a non-zero ΔP? */
export function hasMove(model: Pick<Model, 'k' | 'd'>): boolean {
  return model.k !== null && (model.d[0] !== 0 || model.d[1] !== 0);
}

/**
 * Why a state cannot be drawn (the solver's SplineError message), or null when it can: what
 * buildModel would throw. Only the two solves and the checks of k and d can throw (the
 * multipliers and D_i depend on n and k alone), so it runs just those: a few ms at 100,000
 * knots, where a whole buildModel takes ~150 ms, and every reader of a link, a file or a
 * message asks this before anything is drawn, within the second a task may take (TASK_BUDGET).
 */
export function unsolvable(s: AppState): string | null {
  try {
    const end = endOf(s);
    const q = controlFromKnots(s.knots, s.curve, undefined, end);
    if (s.k !== null) {
      // The same checks of k and d as buildModel's, in the same order.
      shiftMultipliers(nFromKnotCount(s.knots.length / 2, s.curve), s.k, s.curve, undefined, end);
      moveKnot(q, s.curve, s.k, s.d[0], s.d[1], end);
      controlFromKnots(knotsAfter(s), s.curve, q, end);
    }
    return null;
  } catch (e) {
    return (e as Error).message;
  }
}
