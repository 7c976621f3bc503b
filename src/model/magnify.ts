import type { Model } from './model.ts';

/** The magnifications the figure offers for the change of a move (×1 is the true figure). */
export const MAGNIFY_FACTORS = [1, 10, 100] as const;

/** One of MAGNIFY_FACTORS. */
export type MagnifyFactor = (typeof MAGNIFY_FACTORS)[number];

/**
 * Control points `before + M·(after − before)` (interleaved x, y), for the control points
 * `indices` only (every one when omitted) into `out` (a new array when omitted): the change of a
 * move drawn M times as large, so a far segment's 0.3 % shows. Linear, so the magnified curve
 * is the B-spline of these points.
 */
export function magnify(
  before: Float64Array,
  after: Float64Array,
  factor: number,
  out: Float64Array = new Float64Array(before.length),
  indices?: Iterable<number>,
): Float64Array {
  if (after.length !== before.length || out.length !== before.length)
    throw new RangeError('before, after and out must hold the same control points');
  const at = (i: number) => {
    for (const c of [2 * i, 2 * i + 1]) out[c] = before[c]! + factor * (after[c]! - before[c]!);
  };
  if (indices) for (const i of indices) at(i);
  else for (let i = 0; i < before.length / 2; i++) at(i);
  return out;
}

/** The largest |mᵢ| of a move, kept per m array (a drag keeps its multipliers: O(n) once a move). */
const largest = new WeakMap<Float64Array, number>();

/** The largest |mᵢ| of `m` (0 for none): how far the farthest-moving control point moves per unit. */
export function largestMultiplier(m: Float64Array): number {
  let max = largest.get(m);
  if (max === undefined) {
    max = 0;
    for (const v of m) if (Math.abs(v) > max) max = Math.abs(v);
    largest.set(m, max);
  }
  return max;
}

/** What the per-point factor reads of the model: the move's knot and multipliers, the curve. */
export type MagnifyModel = Pick<Model, 'k' | 'exact' | 'curve' | 'n'>;

/**
 * The factor control point Q_i's change is drawn at under ×`factor`. Q_{k−1}, Q_k and Q_{k+1}
 * are drawn true (1): the moved knot P_k = (Q_{k−1} + 4Q_k + Q_{k+1})/6 stays on the drawn curve,
 * under the pointer. Beyond them the change is magnified ×factor, but no magnified control point
 * moves farther than the farthest true one (|ΔQ_k| ≈ √3 |ΔP|), so the nearer ripple (Q_{k±2}'s
 * 12 % is 12 |ΔP| at ×100) stays in the figure instead of flying out of it; never below 1 (true).
 * An open curve's end copies (Q_0 of Q_1, Q_n of Q_{n−1}) take their twin's factor, so the end
 * condition still holds in the drawing. O(1) (the largest |m| is found once per move).
 */
export function pointFactor(model: MagnifyModel, factor: number, i: number): number {
  const { k, exact, n } = model;
  if (k === null || !exact || factor <= 1) return 1;
  let gap: number;
  if (model.curve === 'closed') {
    const d = Math.abs(i - k) % (n + 1);
    gap = Math.min(d, n + 1 - d);
  } else gap = Math.abs(Math.min(Math.max(i, 1), n - 1) - k);
  if (gap <= 1) return 1;
  const m = Math.abs(exact.m[i]!);
  if (!(m > 0)) return factor;
  return Math.max(1, Math.min(factor, largestMultiplier(exact.m) / m));
}

/**
 * The control points the figure draws under ×`factor` (interleaved x, y):
 * `before + fᵢ·(after − before)` with fᵢ = pointFactor, for `indices` only (every one when
 * omitted) into `out` (a new array when omitted). Linear in ΔP, so a drag step updates only the
 * window it changed.
 */
export function magnifyMove(
  model: MagnifyModel & Pick<Model, 'controlBefore' | 'controlAfter'>,
  factor: number,
  out: Float64Array = new Float64Array(model.controlBefore.length),
  indices?: Iterable<number>,
): Float64Array {
  const { controlBefore: before, controlAfter: after } = model;
  if (after.length !== before.length || out.length !== before.length)
    throw new RangeError('before, after and out must hold the same control points');
  const at = (i: number) => {
    const f = pointFactor(model, factor, i);
    for (const c of [2 * i, 2 * i + 1]) out[c] = before[c]! + f * (after[c]! - before[c]!);
  };
  if (indices) for (const i of indices) at(i);
  else for (let i = 0; i < before.length / 2; i++) at(i);
  return out;
}
