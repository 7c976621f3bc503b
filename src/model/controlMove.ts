import { applyEndRows } from '../spline/ends.ts';
import {
  type Curve,
  differencesFromMultipliers,
  type End,
  knotsFromControl,
  segmentDifferences,
  shiftMultipliers,
} from '../spline/index.ts';

/**
 * Control mode, the local case: the person drags control point Q_k by ΔQ_k and the knots follow
 * from the forward transform P_i = (Q_{i−1} + 4Q_i + Q_{i+1})/6, no solve needed.
 */

/** The handles of control mode (paper indices): open Q_1…Q_{n−1}, closed Q_0…Q_n. */
export function controlRange(n: number, curve: Curve): [number, number] {
  return curve === 'open' ? [1, n - 1] : [0, n];
}

/**
 * ΔQ of a unit move of control point Q_k: 1 at k and, on an open curve, Q_0 and Q_n as the end
 * condition's rows give them (spline/ends.ts, END_ROWS).
 */
export function unitControlMove(
  n: number,
  k: number,
  curve: Curve,
  end: End = 'paper',
): Float64Array {
  const [lo, hi] = controlRange(n, curve);
  if (!Number.isInteger(k) || k < lo || k > hi)
    throw new RangeError(`control point Q_${k}: the handles are Q_${lo}…Q_${hi}`);
  const m = new Float64Array(n + 1);
  m[k] = 1;
  return curve === 'open' ? applyEndRows(m, end) : m;
}

/**
 * How far each knot moves per unit ΔQ_k: the forward transform of the unit move, one entry per
 * knot (knot array order). Away from the ends (1, 4, 1)/6 at P_{k−1}, P_k, P_{k+1}, 0 elsewhere.
 */
export function knotWeights(m: Float64Array, curve: Curve): Float64Array {
  const xy = new Float64Array(2 * m.length);
  for (let i = 0; i < m.length; i++) xy[2 * i] = m[i]!;
  const p = knotsFromControl(xy, curve);
  const w = new Float64Array(p.length / 2);
  for (let j = 0; j < w.length; j++) w[j] = p[2 * j]!;
  return w;
}

/** The move of a control point and, beside it, the knot move it is compared with. */
export interface ControlMove {
  /** ΔQ_i / ΔQ_k (index 0…n). */
  m: Float64Array;
  /** D_i / |ΔQ_k| (segment array index). */
  D: Float64Array;
  /** ΔP_i / ΔQ_k per knot (knot array index). */
  w: Float64Array;
  /** The knot slots that move (w ≠ 0), ascending. */
  moved: number[];
  /** The control points that move (m ≠ 0), ascending, and their range for the redraw. */
  changed: number[];
  range: { from: number; count: number };
  /** The knot move of P_k as far as this move moved it: |ΔP_k| = scale · |ΔQ_k|. */
  knot: { m: Float64Array; D: Float64Array; scale: number };
}

/** Everything control mode derives from n, k and the curve (O(n), once per move). */
export function controlMove(n: number, k: number, curve: Curve, end: End = 'paper'): ControlMove {
  const m = unitControlMove(n, k, curve, end);
  const w = knotWeights(m, curve);
  const moved: number[] = [];
  for (let j = 0; j < w.length; j++) if (w[j] !== 0) moved.push(j);
  const changed: number[] = [];
  for (let i = 0; i < m.length; i++) if (m[i] !== 0) changed.push(i);
  const range =
    curve === 'closed'
      ? { from: k, count: 1 }
      : { from: changed[0]!, count: changed[changed.length - 1]! - changed[0]! + 1 };
  const slot = curve === 'open' ? k - 1 : k;
  return {
    m,
    D: differencesFromMultipliers(m, curve),
    w,
    moved,
    changed,
    range,
    knot: {
      m: shiftMultipliers(n, k, curve, undefined, end),
      D: segmentDifferences(n, k, curve, undefined, end),
      scale: Math.abs(w[slot]!),
    },
  };
}
