import {
  differencesFromMultipliers,
  ENDS,
  type End,
  type MoveResult,
  minKnots,
  shiftMultipliers,
} from '../spline/index.ts';
import { indexRun } from '../spline/moveKnot.ts';

/** One row of the ends view: a paper index and its value under each end condition (null: too few knots). */
export interface EndsRow {
  i: number;
  values: Record<End, number | null>;
}

/** The three end conditions' m and D for a move of knot k of an open curve, near k. */
export interface EndsCompared {
  k: number;
  /** m_i for i = k − reach … k + reach, within 0 … n. */
  m: EndsRow[];
  /** D_i for segments k − reach … k + reach − 1, within 1 … n − 2. */
  D: EndsRow[];
}

/**
 * The multipliers and segment differences of a unit move of knot k of an open curve under each
 * end condition, in the rows within `reach` of k (near an end is where they differ). Each comes
 * from its condition's exact O(n) solve; a condition the curve has too few knots for gives null.
 */
export function endsCompared(n: number, k: number, reach = 4): EndsCompared {
  const solved = ENDS.map((end) => {
    if (n - 1 < minKnots('open', end)) return null;
    const m = shiftMultipliers(n, k, 'open', undefined, end);
    return { m, D: differencesFromMultipliers(m, 'open') };
  });
  const rows = (run: MoveResult, value: (j: number, i: number) => number | null) => {
    const out: EndsRow[] = [];
    for (let i = run.from; i < run.from + run.count; i++) {
      const values = {} as Record<End, number | null>;
      ENDS.forEach((end, j) => {
        values[end] = value(j, i);
      });
      out.push({ i, values });
    }
    return out;
  };
  return {
    k,
    m: rows(indexRun(0, n, k - reach, k + reach, 'clamp'), (j, i) => solved[j]?.m[i] ?? null),
    // Segment i is at array index i − 1 (open curve).
    D: rows(
      indexRun(1, n - 2, k - reach, k + reach - 1, 'clamp'),
      (j, i) => solved[j]?.D[i - 1] ?? null,
    ),
  };
}
