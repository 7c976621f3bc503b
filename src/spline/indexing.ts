import { SplineError, showValue } from './errors.ts';

/**
 * Open or closed uniform cubic B-spline, as in the paper's Sec. 3.1 and 3.2.
 *
 * How array indices map to the paper's (the one place that says it):
 * - `n` is the paper's n: control points are always `Q_0 … Q_n`, stored at array index `i`.
 * - Open curve: knots `P_1 … P_{n-1}` (n − 1 of them), knot `P_j` at array index `j − 1`;
 *   segments `i = 1 … n−2`, segment `i` at array index `i − 1`.
 * - Closed curve: knots `P_0 … P_n` (n + 1 of them), knot `P_j` at array index `j`;
 *   segments `i = 0 … n`, segment `i` at array index `i`.
 * So an array of knots or segments starts at `firstIndex(curve)`, one of control points at 0.
 */
export type Curve = 'open' | 'closed';

/**
 * The end condition of an open curve: the paper's `Q_0 = Q_1, Q_n = Q_{n−1}`; natural (zero
 * second derivative at the end knots); not-a-knot (third derivative continuous at P_2, P_{n−2}).
 */
export type End = 'paper' | 'natural' | 'not-a-knot';

/** The end conditions, the paper's first. */
export const ENDS: readonly End[] = ['paper', 'natural', 'not-a-knot'];

/** The paper index of the first knot and of the first segment: 1 for open, 0 for closed. */
export function firstIndex(curve: Curve): 0 | 1 {
  return curve === 'open' ? 1 : 0;
}

/**
 * The fewest knots a curve may have: 3 for closed (a triangle-like loop); open, 2 (one segment)
 * with the paper's or natural ends, 4 with not-a-knot ends (at 3 knots its two conditions, at P_2
 * and P_{n−2}, are the same row, so the (n+1)×(n+1) system is singular). Found by a dense solve
 * (tests/spline/ends.test.ts). A non-paper end on a closed curve throws.
 */
export function minKnots(curve: Curve, end: End = 'paper'): number {
  assertCurveEnd(curve, end);
  return curve === 'closed' ? 3 : end === 'not-a-knot' ? 4 : 2;
}

/** Throws unless `end` is one of ENDS. */
export function assertEnd(end: unknown): asserts end is End {
  if (!ENDS.includes(end as End)) {
    throw new SplineError('end', '"paper", "natural" or "not-a-knot"', showValue(end));
  }
}

/** Throws unless `end` is one of ENDS and, if not the paper's, the curve is open. */
export function assertCurveEnd(curve: Curve, end: unknown): asserts end is End {
  assertEnd(end);
  if (end !== 'paper' && curve === 'closed') {
    throw new SplineError(
      'end',
      '"paper" for a closed curve (other ends are only for an open curve)',
      showValue(end),
    );
  }
}

/** "an open curve", "an open curve with natural ends", "a closed curve", for messages. */
function curveWords(curve: Curve, end: End): string {
  return `${article(curve)} curve${end === 'paper' ? '' : ` with ${end} ends`}`;
}

/** Number of knots of a curve with the paper's `n`: n − 1 open, n + 1 closed. */
export function knotCount(n: number, curve: Curve): number {
  return curve === 'open' ? n - 1 : n + 1;
}

/** The paper's `n` for a curve with the given number of knots. */
export function nFromKnotCount(count: number, curve: Curve): number {
  return curve === 'open' ? count + 1 : count - 1;
}

/** Number of segments of a curve with the paper's `n`: n − 2 open, n + 1 closed. */
export function segmentCount(n: number, curve: Curve): number {
  return curve === 'open' ? n - 2 : n + 1;
}

/** Range of valid knot indices `[first, last]` in paper indexing. */
export function knotRange(n: number, curve: Curve): [number, number] {
  return curve === 'open' ? [1, n - 1] : [0, n];
}

/** Throws unless `curve` is `'open'` or `'closed'`. */
export function assertCurve(curve: unknown): asserts curve is Curve {
  if (curve !== 'open' && curve !== 'closed') {
    throw new SplineError('curve', '"open" or "closed"', showValue(curve));
  }
}

/**
 * Throws unless `n` is an integer large enough for the curve and its end condition (n ≥ 3 open,
 * n ≥ 5 open with not-a-knot ends, n ≥ 2 closed).
 */
export function assertN(
  n: unknown,
  curve: Curve,
  max = Number.MAX_SAFE_INTEGER,
  end: End = 'paper',
): asserts n is number {
  const fewest = minKnots(curve, end);
  const min = nFromKnotCount(fewest, curve);
  if (typeof n !== 'number' || !Number.isInteger(n) || n < min || n > max) {
    throw new SplineError(
      'n',
      `an integer from ${min} to ${max} for ${curveWords(curve, end)} (at least ${fewest} knots)`,
      showValue(n),
    );
  }
}

/** The reason for a knot array's minimum length, for messages: "the fewest for an open curve …". */
export function fewestWhy(curve: Curve, end: End): string {
  return `the fewest for ${curveWords(curve, end)}`;
}

/** Throws unless `k` is a valid knot index (paper indexing) for this `n` and curve. */
export function assertK(k: unknown, n: number, curve: Curve): asserts k is number {
  const [lo, hi] = knotRange(n, curve);
  if (typeof k !== 'number' || !Number.isInteger(k) || k < lo || k > hi) {
    throw new SplineError(
      'k',
      `an integer from ${lo} to ${hi} for ${article(curve)} curve with n = ${n}`,
      showValue(k),
    );
  }
}

/** Throws unless `points` is an even-length array of finite numbers with at least `minPoints` points. */
export function assertPoints(
  points: unknown,
  argument: string,
  minPoints: number,
  why: string,
): asserts points is ArrayLike<number> {
  assertPointShape(points, argument, minPoints, why);
  for (let i = 0; i < points.length; i++) assertCoordinate(points, argument, i);
}

/**
 * The O(1) part of `assertPoints`: an even-length array of at least `minPoints` points; the
 * values are not scanned (a caller that reads a few of them checks those with assertCoordinate).
 */
export function assertPointShape(
  points: unknown,
  argument: string,
  minPoints: number,
  why: string,
): asserts points is ArrayLike<number> {
  if (!(Array.isArray(points) || points instanceof Float64Array || ArrayBuffer.isView(points))) {
    throw new SplineError(
      argument,
      'an array of coordinates [x0, y0, x1, y1, …]',
      showValue(points),
    );
  }
  const a = points as ArrayLike<number>;
  if (a.length % 2 !== 0) {
    throw new SplineError(
      argument,
      'an even number of coordinates [x0, y0, x1, y1, …]',
      `${a.length} coordinates`,
    );
  }
  if (a.length / 2 < minPoints) {
    throw new SplineError(argument, `at least ${minPoints} points (${why})`, `${a.length / 2}`);
  }
}

/** Throws unless coordinate `i` of `points` is a finite number, naming it. */
export function assertCoordinate(points: ArrayLike<unknown>, argument: string, i: number): void {
  const v = points[i];
  if (typeof v !== 'number' || !Number.isFinite(v)) {
    throw new SplineError(
      argument,
      'finite numbers',
      `${showValue(v)} at coordinate ${i} (point ${i >> 1}, ${i % 2 === 0 ? 'x' : 'y'})`,
    );
  }
}

/** "an open" or "a closed", for messages. */
export function article(curve: Curve): string {
  return curve === 'open' ? 'an open' : 'a closed';
}

/**
 * Cheap check for hot paths (O(1)): a Float64Array of whole points, at least `minPoints` of them.
 * It does not scan the values; the full solve that produced the buffer did.
 */
export function assertBuffer(
  points: unknown,
  argument: string,
  minPoints: number,
): asserts points is Float64Array {
  if (!(points instanceof Float64Array)) {
    throw new SplineError(argument, 'a Float64Array [x0, y0, x1, y1, …]', showValue(points));
  }
  if (points.length % 2 !== 0 || points.length / 2 < minPoints) {
    throw new SplineError(
      argument,
      `an even number of coordinates, at least ${minPoints} points`,
      `${points.length} coordinates`,
    );
  }
}
