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
