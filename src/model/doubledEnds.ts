import type { Model } from './model.ts';

/**
 * The control points drawn as one, at each end: [0, 1] when Q_0 = Q_1 and [n, n − 1] when
 * Q_n = Q_{n−1}, exactly, before and after the move — what the paper's end condition makes of an
 * open curve, and what natural or not-a-knot ends and a closed curve in general do not. The
 * legend says "Q₀ = Q₁: two in one place" only for the pairs this returns.
 */
export function doubledEnds(model: Model): [number, number][] {
  const n = model.n;
  const same = (q: Float64Array, a: number, b: number) =>
    q[2 * a] === q[2 * b] && q[2 * a + 1] === q[2 * b + 1];
  const out: [number, number][] = [];
  for (const [a, b] of [
    [0, 1],
    [n, n - 1],
  ] as const)
    if (same(model.controlBefore, a, b) && same(model.controlAfter, a, b)) out.push([a, b]);
  return out;
}
