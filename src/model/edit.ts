import {
  type Curve,
  controlFromKnots,
  evaluate,
  firstIndex,
  segmentCount,
} from '../spline/index.ts';

/**
 * Edits of the knot list that the page offers: resample to a count, insert, remove. Knots are in
 * paper order (see indexing.ts); every function returns a new array and leaves its input alone.
 */

/**
 * Resampled knots keep this many significant digits of the spacing between them (the curve's size
 * over the knot count): 0.01 for 5 knots on a curve 100 units across, 0.000001 for 100,000. The
 * evaluated points carry float noise (55.32000000000001) that would reach the tables and every
 * link; a thousandth of the spacing is far below a pixel and keeps the knots distinct.
 */
export const RESAMPLE_DIGITS = 3;

/** The decimal step that `RESAMPLE_DIGITS` digits of `spacing` round to, as a power of ten. */
function decimalExponent(spacing: number): number {
  return Math.floor(Math.log10(spacing)) - RESAMPLE_DIGITS + 1;
}

/**
 * Rounds `v` to a multiple of 10^e, as the nearest double to that decimal (so it prints as short
 * as it reads: dividing by an exact power of ten, never multiplying by an inexact one like 0.01).
 */
function roundTo(v: number, e: number): number {
  const r = e >= 0 ? Math.round(v / 10 ** e) * 10 ** e : Math.round(v * 10 ** -e) / 10 ** -e;
  return Number.isFinite(r) ? r : v;
}

/**
 * `count` knots spaced evenly in the curve's parameter along the curve through `knots`, rounded to
 * `RESAMPLE_DIGITS` significant digits of their spacing.
 */
export function resample(knots: Float64Array, curve: Curve, count: number): Float64Array {
  const q = controlFromKnots(knots, curve);
  const n = q.length / 2 - 1;
  const segs = segmentCount(n, curve);
  const first = firstIndex(curve);
  const out = new Float64Array(2 * count);
  for (let j = 0; j < count; j++) {
    // Open curves keep both end knots; closed ones space `count` knots around the loop.
    const s = curve === 'open' ? (j * segs) / (count - 1) : (j * segs) / count;
    const seg = Math.min(segs - 1, Math.floor(s));
    const p = evaluate(q, curve, seg + first, Math.min(1, s - seg));
    out[2 * j] = p.x;
    out[2 * j + 1] = p.y;
  }
  let x0 = Number.POSITIVE_INFINITY;
  let x1 = Number.NEGATIVE_INFINITY;
  let y0 = x0;
  let y1 = x1;
  for (let i = 0; i < out.length; i += 2) {
    x0 = Math.min(x0, out[i]!);
    x1 = Math.max(x1, out[i]!);
    y0 = Math.min(y0, out[i + 1]!);
    y1 = Math.max(y1, out[i + 1]!);
  }
  const spacing = Math.max(x1 - x0, y1 - y0) / count;
  // A curve shrunk to a point (or a non-finite one, which the solve refuses anyway) stays as it is.
  if (!(spacing > 0) || !Number.isFinite(spacing)) return out;
  const e = decimalExponent(spacing);
  for (let i = 0; i < out.length; i++) out[i] = roundTo(out[i]!, e);
  return out;
}

/**
 * Inserts a knot on the curve after array slot `slot`, at parameter t of the segment that starts
 * there; after the last knot of an open curve (no segment follows) it extends the last chord.
 */
export function insertAfter(
  knots: Float64Array,
  curve: Curve,
  slot: number,
  t = 0.5,
): Float64Array {
  const count = knots.length / 2;
  let x: number;
  let y: number;
  if (curve === 'open' && slot === count - 1) {
    x = 2 * knots[2 * slot]! - knots[2 * slot - 2]!;
    y = 2 * knots[2 * slot + 1]! - knots[2 * slot - 1]!;
    x = knots[2 * slot]! + (x - knots[2 * slot]!) / 2;
    y = knots[2 * slot + 1]! + (y - knots[2 * slot + 1]!) / 2;
  } else {
    const q = controlFromKnots(knots, curve);
    const p = evaluate(q, curve, curve === 'open' ? slot + 1 : slot, t);
    x = p.x;
    y = p.y;
  }
  const out = new Float64Array(knots.length + 2);
  out.set(knots.subarray(0, 2 * slot + 2));
  out[2 * slot + 2] = x;
  out[2 * slot + 3] = y;
  out.set(knots.subarray(2 * slot + 2), 2 * slot + 4);
  return out;
}

/** Inserts a knot before the first knot of an open curve, extending the first chord by half. */
export function insertAtStart(knots: Float64Array): Float64Array {
  const out = new Float64Array(knots.length + 2);
  out[0] = knots[0]! + (knots[0]! - knots[2]!) / 2;
  out[1] = knots[1]! + (knots[1]! - knots[3]!) / 2;
  out.set(knots, 2);
  return out;
}

/** Removes the knot at array slot `slot`; the caller keeps the count at least `minKnots(curve)`. */
export function removeAt(knots: Float64Array, slot: number): Float64Array {
  const out = new Float64Array(knots.length - 2);
  out.set(knots.subarray(0, 2 * slot));
  out.set(knots.subarray(2 * slot + 2), 2 * slot);
  return out;
}
