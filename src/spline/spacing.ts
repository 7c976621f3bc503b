import { SplineError, showValue } from './errors.ts';
import { assertPoints, type Curve } from './indexing.ts';

/**
 * The parameter values of the knots: `uniform`, equal steps (the paper); `chord`, steps as long
 * as the chords |P_{i+1} − P_i|; `centripetal`, their square roots (Lee 1989).
 */
export type Spacing = 'uniform' | 'chord' | 'centripetal';

/** The spacings, the paper's first. */
export const SPACINGS: readonly Spacing[] = ['uniform', 'chord', 'centripetal'];

/** Throws unless `spacing` is one of SPACINGS. */
export function assertSpacing(spacing: unknown): asserts spacing is Spacing {
  if (!SPACINGS.includes(spacing as Spacing))
    throw new SplineError('spacing', '"uniform", "chord" or "centripetal"', showValue(spacing));
}

/**
 * The knots' parameters x_0 … x_{count−1}, and for a closed curve x_count, where the loop returns
 * to P_0: uniform `x_i = i`; chord and centripetal the cumulative (square-rooted) chord lengths
 * divided by their total, so x runs from 0 to 1 (scripts/spline-fixtures.py computes the same).
 * Two equal neighbouring knots have no chord to measure and throw.
 */
export function knotParameters(
  knots: ArrayLike<number>,
  curve: Curve,
  spacing: Spacing,
): Float64Array {
  assertSpacing(spacing);
  assertPoints(knots, 'knots', 2, 'the fewest for a curve');
  const count = knots.length / 2;
  const size = curve === 'closed' ? count + 1 : count;
  const x = new Float64Array(size);
  if (spacing === 'uniform') {
    for (let i = 0; i < size; i++) x[i] = i;
    return x;
  }
  for (let i = 1; i < size; i++) {
    const a = i - 1;
    const b = i % count;
    let d = Math.hypot(knots[2 * b]! - knots[2 * a]!, knots[2 * b + 1]! - knots[2 * a + 1]!);
    if (!(d > 0))
      throw new SplineError(
        'knots',
        `distinct neighbours for ${spacing} spacing`,
        `P_${a} = P_${b} (array indices ${a}, ${b})`,
      );
    if (spacing === 'centripetal') d = Math.sqrt(d);
    x[i] = x[i - 1]! + d;
  }
  const total = x[size - 1]!;
  for (let i = 1; i < size; i++) x[i] = x[i]! / total;
  return x;
}
