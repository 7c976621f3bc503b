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

/** `count` knots spaced evenly in the curve's parameter along the curve through `knots`. */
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
