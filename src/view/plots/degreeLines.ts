import { DEGREES, type Degree } from '../../spline/degree.ts';
import { cardinalMultiplier, DECAY_RATIOS } from '../../spline/eulerFrobenius.ts';

/** One degree's line on the decay plot: |m| at each index shown, and its ratio per step. */
export interface DegreeLine {
  degree: Degree;
  /** The ratio per step (the Euler–Frobenius root of largest modulus < 1). */
  ratio: number;
  /** |c_j| at each index shown, j its distance from k (cyclic on a closed curve). */
  values: number[];
}

/**
 * Each degree's line on the decay plot (issue 27), from knotshift/spline/degrees: the multiplier
 * of a uniform curve at distance j from the moved knot, far from any end (the bi-infinite row's
 * inverse; a closed curve's own circulant of `count` control points), so degree 3's is the
 * paper's √3 (2 − √3)^|i−k|. A chunk of its own: the decay plot fetches it when its switch is on.
 */
export function degreeLines(
  curve: 'open' | 'closed',
  count: number,
  k: number,
  idx: readonly number[],
): DegreeLine[] {
  const N = curve === 'closed' ? count : Number.POSITIVE_INFINITY;
  const dist = (i: number) => {
    const a = Math.abs(i - k);
    return curve === 'closed' ? Math.min(a, count - a) : a;
  };
  return DEGREES.map((degree) => ({
    degree,
    ratio: DECAY_RATIOS[degree][0]!,
    values: idx.map((i) => Math.abs(cardinalMultiplier(degree, N, dist(i)))),
  }));
}
