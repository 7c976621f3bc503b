import { maxAbsCubic } from './cubic.ts';
import { SplineError, showValue } from './errors.ts';
import { evaluate } from './evaluate.ts';
import {
  assertCurve,
  assertK,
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

/** Knot slot j with d3's open-end phantoms (slot −1 is slot 1, slot c is slot c − 2) or wrapped. */
function slot(j: number, c: number, curve: Curve): number {
  if (curve === 'closed') return ((j % c) + c) % c;
  return j < 0 ? Math.min(1, c - 1) : j >= c ? Math.max(c - 2, 0) : j;
}

function knotTotal(knots: unknown, curve: Curve): number {
  assertCurve(curve);
  assertPoints(knots, 'knots', minKnots(curve), `the fewest for ${curve} Catmull–Rom`);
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
  const o = out ?? new Float64Array(8 * segments);
  if (o.length !== 8 * segments)
    throw new RangeError(`out must hold ${segments} segments, not ${o.length / 8}`);
  for (let s = 0; s < segments; s++) {
    const [a, b, e, f] = [s - 1, s, s + 1, s + 2].map((j) => slot(j, c, curve)) as number[];
    for (let x = 0; x < 2; x++) {
      const p = knots[2 * b! + x]!;
      const q = knots[2 * e! + x]!;
      o[8 * s + x] = p;
      o[8 * s + 2 + x] = p + (q - knots[2 * a! + x]!) / 6;
      o[8 * s + 4 + x] = q - (knots[2 * f! + x]! - p) / 6;
      o[8 * s + 6 + x] = q;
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
  if (!Number.isInteger(knotCount) || knotCount < minKnots(curve))
    throw new SplineError('knotCount', `an integer ≥ ${minKnots(curve)}`, showValue(knotCount));
  assertK(k, nFromKnotCount(knotCount, curve), curve);
  const c = knotCount;
  const K = k - firstIndex(curve);
  const segments = curve === 'open' ? c - 1 : c;
  const d = out ?? new Float64Array(segments);
  if (d.length !== segments)
    throw new RangeError(`out must hold ${segments} differences, not ${d.length}`);
  d.fill(0);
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
 * Catmull–Rom is only C¹, so these are not 0.
 */
export function catmullRomSecondJumps(
  knots: ArrayLike<number>,
  curve: Curve,
  out?: Float64Array,
): Float64Array {
  const c = knotTotal(knots, curve);
  const b = catmullRomBezier(knots, curve);
  return jumps(c, curve, out, (s, end, x) => {
    // C''(0) = 6(B0 − 2B1 + B2), C''(1) = 6(B1 − 2B2 + B3).
    const o = 8 * s + x + (end ? 2 : 0);
    return 6 * (b[o]! - 2 * b[o + 2]! + b[o + 4]!);
  });
}

/**
 * The same jumps for the B-spline with control points `control` (Q_0…Q_n), from `evaluate()`'s
 * second derivatives: 0 within rounding, since the uniform cubic B-spline is C².
 */
export function bsplineSecondJumps(
  control: ArrayLike<number>,
  curve: Curve,
  out?: Float64Array,
): Float64Array {
  assertCurve(curve);
  const n = control.length / 2 - 1;
  const c = curve === 'open' ? n - 1 : n + 1;
  const first = firstIndex(curve);
  return jumps(c, curve, out, (s, end, x) => {
    const p = evaluate(control, curve, s + first, end ? 1 : 0);
    return x === 0 ? p.ddx : p.ddy;
  });
}

/** The jump at each knot slot j between segment j (t = 0) and segment j − 1 (t = 1). */
function jumps(
  c: number,
  curve: Curve,
  out: Float64Array | undefined,
  dd: (segment: number, end: boolean, x: number) => number,
): Float64Array {
  const o = out ?? new Float64Array(c);
  if (o.length !== c) throw new RangeError(`out must hold ${c} jumps, not ${o.length}`);
  for (let j = 0; j < c; j++) {
    if (curve === 'open' && (j === 0 || j === c - 1)) {
      o[j] = 0;
      continue;
    }
    const before = curve === 'closed' ? (j + c - 1) % c : j - 1;
    o[j] = Math.hypot(dd(j, false, 0) - dd(before, true, 0), dd(j, false, 1) - dd(before, true, 1));
  }
  return o;
}
