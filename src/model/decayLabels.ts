import { segmentCount } from '../spline/index.ts';
import type { Model } from './model.ts';

/** Segments labelled on each side of the moved knot: enough to see Dᵢ fall by 2 + √3 ≈ 3.73 a step after the first (100, 14, 3.7, 0.99, 0.28 %). */
export const DECAY_WINDOW = 5;

/** One segment's label: its paper index, its Dᵢ (of a unit move) and Dᵢ / D_max of the move. */
export interface DecayLabel {
  segment: number;
  value: number;
  ratio: number;
}

/** The largest Dᵢ of a move, kept per D array (a drag keeps its multipliers: O(n) once a move). */
const maxima = new WeakMap<Float64Array, number>();

/** The largest segment difference of `D` (0 for none). */
export function maxDifference(D: Float64Array): number {
  let max = maxima.get(D);
  if (max === undefined) {
    max = 0;
    for (const v of D) if (v > max) max = v;
    maxima.set(D, max);
  }
  return max;
}

/**
 * The segments whose Dᵢ the figure shows: those within `window` of knot k on
 * each side (segments k − window … k + window − 1, the knot sits between k − 1 and k; around
 * the loop on a closed curve), nearest first, each with Dᵢ / D_max of the current move. A
 * segment the move leaves exactly in place (Dᵢ = 0, control mode away from Q_k) gets none.
 */
export function decayLabels(
  model: Pick<Model, 'k' | 'exact' | 'curve' | 'n' | 'first'>,
  window = DECAY_WINDOW,
): DecayLabel[] {
  const { k, exact, first } = model;
  if (k === null || !exact) return [];
  const D = exact.D;
  const max = maxDifference(D);
  if (!(max > 0)) return [];
  const segments = segmentCount(model.n, model.curve);
  const closed = model.curve === 'closed';
  const out: DecayLabel[] = [];
  const seen = new Set<number>();
  // Nearest first: k − 1 and k (the knot's own two), then k − 2 and k + 1, …
  for (let d = 0; d < window; d++)
    for (const raw of [k - 1 - d, k + d]) {
      const j = closed ? (((raw - first) % segments) + segments) % segments : raw - first;
      if (j < 0 || j >= segments || seen.has(j)) continue;
      seen.add(j);
      const value = D[j]!;
      if (value > 0) out.push({ segment: j + first, value, ratio: value / max });
    }
  return out;
}
