import { maxAbsCubic } from './cubic.ts';
import {
  assertCurve,
  assertK,
  assertN,
  assertPoints,
  type Curve,
  firstIndex,
  minKnots,
  nFromKnotCount,
} from './indexing.ts';

/*
 * The uniform Catmull–Rom spline through the knots, exactly as d3-shape draws it with
 * `curveCatmullRom.alpha(0)` / `curveCatmullRomClosed.alpha(0)`: with alpha 0 d3 hands over to
 * `Cardinal(context, 0)` / `CardinalClosed(context, 0)` (its `k = (1 − tension)/6 = 1/6`), so the
 * segment from P_i to P_{i+1} is the Bézier curve
 *   B0 = P_i, B1 = P_i + (P_{i+1} − P_{i−1})/6, B2 = P_{i+1} − (P_{i+2} − P_i)/6, B3 = P_{i+1},
 * linear in the knots. Closed: indices wrap (d3 starts the path at P_1 and ends with P_0 → P_1).
 * Open ends: d3's `Cardinal.point` stores the second point as the previous one too, so the first
 * segment's B1 = P_1 + (P_2 − P_2)/6 = P_1; `lineEnd` draws the last segment with B2 = P_{n−1}
 * likewise. The curve leaves P_1 and reaches P_{n−1} with zero velocity — as if a phantom knot
 * P_0 = P_2 and P_n = P_{n−2} stood beyond the ends. With two knots d3 draws a straight line
 * (`lineTo`), the same points as the cubic with both handles on its ends, and the same D.
 */

/** `out`, or a new array, of `length` numbers. */
function sized(out: Float64Array | undefined, length: number): Float64Array {
  if (out && out.length !== length)
    throw new RangeError(`out must hold ${length} numbers, not ${out.length}`);
  return out ?? new Float64Array(length);
}

/** Knot slot j with d3's open-end phantoms (slot −1 is slot 1, slot c is slot c − 2) or wrapped. */
function slot(j: number, c: number, curve: Curve): number {
  if (curve === 'closed') return ((j % c) + c) % c;
  return j < 0 ? Math.min(1, c - 1) : j >= c ? Math.max(c - 2, 0) : j;
}

function knotTotal(knots: unknown, curve: Curve): number {
  assertCurve(curve);
  assertPoints(knots, 'knots', minKnots(curve), 'the fewest for a curve');
  return (knots as ArrayLike<number>).length / 2;
}

/**
 * Bézier control points of every Catmull–Rom segment through the knots (d3-shape's
 * `curveCatmullRom.alpha(0)`, see above): 8 numbers `[B0x, B0y, … B3x, B3y]` per segment, segment
 * array index as everywhere (`firstIndex`). Hermite tangents at the ends are `3(B1 − B0)`, `3(B3 − B2)`.
 */
export function catmullRomBezier(
  knots: ArrayLike<number>,
  curve: Curve,
  out?: Float64Array,
): Float64Array {
  const c = knotTotal(knots, curve);
  const segments = curve === 'open' ? c - 1 : c;
  const o = sized(out, 8 * segments);
  for (let s = 0; s < segments; s++) {
    const a = 2 * slot(s - 1, c, curve);
    const e = 2 * slot(s + 1, c, curve);
    const f = 2 * slot(s + 2, c, curve);
    for (let x = 0; x < 2; x++) {
      const p = knots[2 * s + x]!;
      const q = knots[e + x]!;
      const i = 8 * s + x;
      o[i] = p;
      o[i + 2] = p + (q - knots[a + x]!) / 6;
      o[i + 4] = q - (knots[f + x]! - p) / 6;
      o[i + 6] = q;
    }
  }
  return o;
}

/**
 * Exact Catmull–Rom segment differences for a unit move of knot k (paper indexing) of a curve with
 * `knotCount` knots: each Bézier point moves by a scalar weight times ΔP, so segment i changes by
 * ΔP times a scalar cubic, and D_i is the max of its absolute value on [0, 1] (`maxAbsCubic`).
 * Far from the ends exactly 4 segments change: the two next to P_k by 1, the next two by 2/27.
 */
export function catmullRomDifferences(
  knotCount: number,
  k: number,
  curve: Curve,
  out?: Float64Array,
): Float64Array {
  assertCurve(curve);
  const n = nFromKnotCount(knotCount, curve);
  assertN(n, curve);
  assertK(k, n, curve);
  const c = knotCount;
  const K = k - firstIndex(curve);
  const segments = curve === 'open' ? c - 1 : c;
  const d = sized(out, segments).fill(0);
  // Only segments K−2 … K+1 read slot K (the phantoms are slots 1 and c − 2, inside that window).
  for (let o = -2; o <= 1; o++) {
    let s = K + o;
    if (curve === 'closed') s = ((s % c) + c) % c;
    else if (s < 0 || s >= segments) continue;
    const w = (j: number) => (slot(j, c, curve) === K ? 1 : 0);
    const b0 = w(s);
    const b3 = w(s + 1);
    const b1 = b0 + (b3 - w(s - 1)) / 6;
    const b2 = b3 - (w(s + 2) - b0) / 6;
    // Bernstein to power basis.
    d[s] = maxAbsCubic(b0, 3 * (b1 - b0), 3 * (b0 - 2 * b1 + b2), b3 - b0 + 3 * (b1 - b2));
  }
  return d;
}

/**
 * `|C''(P_j⁺) − C''(P_j⁻)|` (in the segment parameter t) of the Catmull–Rom spline at every knot,
 * array indexed like the knots; an open curve's two end knots have one side only and get 0.
 * From the Bézier points above, `C''(0) = 6(B0 − 2B1 + B2)` and `C''(1) = 6(B1 − 2B2 + B3)`, the
 * jump at P_j is `P_{j−2} − 2P_{j−1} + 2P_{j+1} − P_{j+2}` (with d3's phantoms at open ends): not
 * 0, as Catmull–Rom is only C¹.
 */
export function catmullRomSecondJumps(
  knots: ArrayLike<number>,
  curve: Curve,
  out?: Float64Array,
): Float64Array {
  const c = knotTotal(knots, curve);
  const p = (j: number, x: number) => knots[2 * slot(j, c, curve) + x]!;
  const v = (j: number, x: number) => p(j - 2, x) - 2 * p(j - 1, x) + 2 * p(j + 1, x) - p(j + 2, x);
  const o = sized(out, c);
  for (let j = 0; j < c; j++)
    o[j] = curve === 'open' && (j === 0 || j === c - 1) ? 0 : Math.hypot(v(j, 0), v(j, 1));
  return o;
}
