import {
  type Curve,
  catmullRomDifferences,
  catmullRomSecondJumps,
  evaluate,
  firstIndex,
  segmentCount,
} from '../spline/index.ts';
import type { Model } from './model.ts';

/** Catmull–Rom's D by the model's multipliers (they change with k): computed once per move. */
const cache = new WeakMap<Float64Array, Float64Array>();

/**
 * The exact D_i of the uniform Catmull–Rom spline through the same knots for the model's move
 * (segment array index as `exact.D`), or null with no moved knot. Depends on n, k and the curve.
 */
export function catmullRomD(model: Model): Float64Array | null {
  if (model.k === null || !model.exact) return null;
  let d = cache.get(model.exact.D);
  if (!d) {
    d = catmullRomDifferences(model.knotsBefore.length / 2, model.k, model.curve);
    cache.set(model.exact.D, d);
  }
  return d;
}

/** What the comparison's paragraph says, every number computed from the model. */
export interface CompareFacts {
  /** Catmull–Rom's D of the segments it changes (D > 0), largest first. */
  crChanged: number[];
  /** Segments of the curve, and how many of them the B-spline's move changes (D > 0). */
  segments: number;
  bChanged: number;
  /**
   * The B-spline's D three segments away from k (the larger side: segments k − 3 and k + 2, as
   * the findings count), or null on a curve too short for one.
   */
  third: { i: number; d: number } | null;
  /** The largest |C''⁺ − C''⁻| at a knot of the current (after) curve: Catmull–Rom's, and where. */
  crJump: { k: number; jump: number };
  /** The B-spline's largest jump (0 but for rounding: it is C²). */
  bJump: number;
}

/** The facts of the comparison for the model's move, or null with no moved knot. */
export function compareFacts(model: Model): CompareFacts | null {
  const cr = catmullRomD(model);
  if (!cr || model.k === null || !model.exact) return null;
  const { first, curve, k } = model;
  const D = model.exact.D;
  const crChanged = [...cr].filter((d) => d > 0).sort((a, b) => b - a);
  let bChanged = 0;
  for (const d of D) if (d > 0) bChanged++;
  const segments = segmentCount(model.n, curve);
  let third: CompareFacts['third'] = null;
  for (const s of [k - 3, k + 2]) {
    if (curve === 'closed' && segments < 5) break;
    const i = curve === 'closed' ? ((s % segments) + segments) % segments : s;
    const j = i - first;
    if (j < 0 || j >= segments) continue;
    if (!third || D[j]! > third.d) third = { i, d: D[j]! };
  }
  const jumps = catmullRomSecondJumps(model.knotsAfter, curve);
  let at = 0;
  for (let j = 1; j < jumps.length; j++) if (jumps[j]! > jumps[at]!) at = j;
  const bJump = bsplineSecondJump(model.controlAfter, curve);
  return {
    crChanged,
    segments,
    bChanged,
    third,
    crJump: { k: at + first, jump: jumps[at]! },
    bJump,
  };
}

/**
 * The B-spline's largest `|C''(P_j⁺) − C''(P_j⁻)|` over its interior knots (every knot when
 * closed), from `evaluate()`'s second derivatives at the ends of the two segments meeting there:
 * 0 within rounding, since the uniform cubic B-spline is C².
 */
export function bsplineSecondJump(control: Float64Array, curve: Curve): number {
  const segments = segmentCount(control.length / 2 - 1, curve);
  const first = firstIndex(curve);
  let worst = 0;
  // Knot slot j joins segment j − 1 (at t = 1) and segment j (at t = 0), array indices.
  for (let j = curve === 'open' ? 1 : 0; j < segments; j++) {
    const a = evaluate(control, curve, j + first, 0);
    const b = evaluate(control, curve, ((j - 1 + segments) % segments) + first, 1);
    worst = Math.max(worst, Math.hypot(a.ddx - b.ddx, a.ddy - b.ddy));
  }
  return worst;
}
