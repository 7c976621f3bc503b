import { basisWeights } from './basis.ts';
import { SplineError, showValue } from './errors.ts';
import {
  article,
  assertCoordinate,
  assertCurve,
  assertPointShape,
  assertPoints,
  type Curve,
  firstIndex,
  segmentCount,
} from './indexing.ts';

/** A point of a segment with its first and second derivatives in t. */
export interface SegmentPoint {
  x: number;
  y: number;
  dx: number;
  dy: number;
  ddx: number;
  ddy: number;
}

/** Control-point indices `[i−1, i, i+1, i+2]` of segment i (cyclic for closed curves). */
export function segmentControlIndices(
  count: number,
  curve: Curve,
  segment: number,
): [number, number, number, number] {
  if (curve === 'open') return [segment - 1, segment, segment + 1, segment + 2];
  const m = (j: number) => ((j % count) + count) % count;
  return [m(segment - 1), m(segment), m(segment + 1), m(segment + 2)];
}

function assertSegment(segment: unknown, n: number, curve: Curve): asserts segment is number {
  const lo = firstIndex(curve);
  const hi = lo + segmentCount(n, curve) - 1;
  if (typeof segment !== 'number' || !Number.isInteger(segment) || segment < lo || segment > hi) {
    throw new SplineError(
      'segment',
      `an integer from ${lo} to ${hi} for ${article(curve)} curve with n = ${n}`,
      showValue(segment),
    );
  }
}

/**
 * Point, first and second derivative of segment `i` at `t ∈ [0, 1]` (paper indexing: open
 * `i = 1 … n−2`, closed `i = 0 … n`): `P_i(t) = x0 Q_{i−1} + x1 Q_i + x2 Q_{i+1} + x3 Q_{i+2}`.
 * O(1): only the four control points the segment uses are read, and checked. No end condition
 * is needed: `Q_0 … Q_n` from controlFromKnots already satisfy the one it was given.
 */
export function evaluate(
  control: ArrayLike<number>,
  curve: Curve,
  segment: number,
  t: number,
): SegmentPoint {
  assertCurve(curve);
  assertPointShape(control, 'control', curve === 'open' ? 4 : 3, 'the fewest for a curve');
  const count = control.length / 2;
  const n = count - 1;
  assertSegment(segment, n, curve);
  if (typeof t !== 'number' || !(t >= 0 && t <= 1))
    throw new SplineError('t', 'a number from 0 to 1', showValue(t));
  const [a, b, c, d] = segmentControlIndices(count, curve, segment);
  for (const j of [a, b, c, d]) {
    assertCoordinate(control, 'control', 2 * j);
    assertCoordinate(control, 'control', 2 * j + 1);
  }
  const s = 1 - t;
  const t2 = t * t;
  // Basis (Sec. 2) and its first and second derivatives.
  const w = new Float64Array(4);
  basisWeights(t, w);
  const [w0, w1, w2, w3] = w as unknown as [number, number, number, number];
  const v0 = -(s * s) / 2;
  const v1 = (3 * t2 - 4 * t) / 2;
  const v2 = (-3 * t2 + 2 * t + 1) / 2;
  const v3 = t2 / 2;
  const u0 = s;
  const u1 = 3 * t - 2;
  const u2 = -3 * t + 1;
  const u3 = t;
  const X = (j: number) => control[2 * j]!;
  const Y = (j: number) => control[2 * j + 1]!;
  return {
    x: w0 * X(a) + w1 * X(b) + w2 * X(c) + w3 * X(d),
    y: w0 * Y(a) + w1 * Y(b) + w2 * Y(c) + w3 * Y(d),
    dx: v0 * X(a) + v1 * X(b) + v2 * X(c) + v3 * X(d),
    dy: v0 * Y(a) + v1 * Y(b) + v2 * Y(c) + v3 * Y(d),
    ddx: u0 * X(a) + u1 * X(b) + u2 * X(c) + u3 * X(d),
    ddy: u0 * Y(a) + u1 * Y(b) + u2 * Y(c) + u3 * Y(d),
  };
}

/**
 * Samples the whole curve: `perSegment` points per segment at `t = j / perSegment`, plus the end
 * point for an open curve, written interleaved into `out` (allocated when not given). Like
 * evaluate it takes no end condition: the control points carry it.
 */
export function sampleCurve(
  control: ArrayLike<number>,
  curve: Curve,
  perSegment: number,
  out?: Float64Array,
): Float64Array {
  assertCurve(curve);
  assertPoints(control, 'control', curve === 'open' ? 4 : 3, 'the fewest for a curve');
  if (!Number.isInteger(perSegment) || perSegment < 1) {
    throw new SplineError('perSegment', 'a positive integer', showValue(perSegment));
  }
  const count = control.length / 2;
  const segments = segmentCount(count - 1, curve);
  const total = segments * perSegment + (curve === 'open' ? 1 : 0);
  const o = out ?? new Float64Array(2 * total);
  if (o.length !== 2 * total)
    throw new RangeError(`out must hold ${total} points, not ${o.length / 2}`);
  const first = firstIndex(curve);
  const w = new Float64Array(4);
  let k = 0;
  for (let s = 0; s < segments; s++) {
    const [a, b, c, d] = segmentControlIndices(count, curve, s + first);
    const last = curve === 'open' && s === segments - 1 ? perSegment : perSegment - 1;
    for (let j = 0; j <= last; j++) {
      basisWeights(j / perSegment, w);
      const w0 = w[0]!;
      const w1 = w[1]!;
      const w2 = w[2]!;
      const w3 = w[3]!;
      o[k++] =
        w0 * control[2 * a]! + w1 * control[2 * b]! + w2 * control[2 * c]! + w3 * control[2 * d]!;
      o[k++] =
        w0 * control[2 * a + 1]! +
        w1 * control[2 * b + 1]! +
        w2 * control[2 * c + 1]! +
        w3 * control[2 * d + 1]!;
    }
  }
  return o;
}
