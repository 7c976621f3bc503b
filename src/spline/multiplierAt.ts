import { endMultiplier } from './ends.ts';
import type { Curve, End } from './indexing.ts';
import { closedAt, openCentre, openRatio } from './multipliers.ts';

/**
 * One exact multiplier m_i of knot k (paper indexing), O(1): the same closed forms, in the same
 * order of operations, as one entry of `shiftMultipliers(n, k, curve, out, end)` — so a window of
 * a long curve's influence matrix costs its cells, not n per row (60 rows of shiftMultipliers at
 * 100,000 knots take 0.3–1.4 s). Not exported from index.ts (the math bundle's budget); the caller
 * checks n, k and i (shiftMultipliers' own checks).
 */
export function multiplierAt(n: number, k: number, i: number, curve: Curve, end: End): number {
  if (curve === 'closed') {
    const count = n + 1;
    return closedAt(count, (i - k + count) % count);
  }
  return end === 'paper' ? openCentre(n, k) * openRatio(n, k, i) : endMultiplier(n, k, i, end);
}
