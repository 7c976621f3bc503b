import { differencesFromMultipliers, segmentDifferences } from './differences.ts';
import type { Curve } from './indexing.ts';

/** The paper's Tables 1 and 2 as printed (4 decimals), for its two examples only. */
export interface PrintedTable {
  curve: Curve;
  n: number;
  k: number;
  /** Printed m_i by paper index i (0…n); null where the table has no entry. */
  multipliers: (number | null)[];
  /** Printed D_i by segment array index (see indexing.ts); null where the table has no entry. */
  segments: (number | null)[];
}

const T1A = [
  -0.0018, 0.0088, -0.0333, 0.1244, -0.4643, 1.7321, -0.4641, 0.1243, -0.0333, 0.0088, -0.0018,
];
const T1B = [0.0013, -0.0026, 0.009, -0.0333, 0.1244, -0.4641, 1.7321];
const T2A = [0.0028, 0.0098, 0.0367, 0.1368, 1.0, 1.0, 0.1367, 0.0366, 0.0099, 0.0028];
const T2B = [0.0006, 0.0026, 0.0098, 0.0367, 0.1367, 1.0];

const pad = (values: number[], before: number, length: number): (number | null)[] =>
  Array.from({ length }, (_, i) =>
    i >= before && i - before < values.length ? values[i - before]! : null,
  );

/**
 * Table 1(a)/2(a) (open, n = 12, k = 6) or 1(b)/2(b) (closed, n = 11, k = 6), else null. The closed
 * tables print only i ≤ 6 (resp. ≤ 5): the paper relies on the symmetry about k for the rest.
 */
export function printedTable(n: number, k: number, curve: Curve): PrintedTable | null {
  if (curve === 'open' && n === 12 && k === 6) {
    return { curve, n, k, multipliers: pad(T1A, 1, 13), segments: pad(T2A, 0, 10) };
  }
  if (curve === 'closed' && n === 11 && k === 6) {
    return { curve, n, k, multipliers: pad(T1B, 0, 12), segments: pad(T2B, 0, 12) };
  }
  return null;
}

/**
 * Table 1 completed to every control point, as the paper would have used it: the printed m_i,
 * with the open curve's m_0 = m_1 and m_n = m_{n−1} (end conditions) and the closed curve's
 * m_{k+d} = m_{k−d} (the symmetry the paper relies on to print only i ≤ 6).
 */
export function printedMultipliers(table: PrintedTable): Float64Array {
  const { n, k, curve, multipliers: p } = table;
  const count = n + 1;
  const m = new Float64Array(count);
  for (let i = 0; i < count; i++) {
    const mirror =
      curve === 'open' ? (i === 0 ? 1 : i === n ? n - 1 : i) : (2 * k - i + count) % count;
    const v = p[i] ?? p[mirror];
    if (v === null || v === undefined) throw new RangeError(`Table 1 has no m_${i} nor its mirror`);
    m[i] = v;
  }
  return m;
}

/**
 * D_i computed from the printed, 4-decimal Table 1 (by segment array index, like `segments`):
 * where Table 2 really comes from, since these round to every printed D_i, slips of Table 1
 * (its m_5 = −0.4643) included, which the exact values do not.
 */
export function differencesFromPrinted(table: PrintedTable): Float64Array {
  return differencesFromMultipliers(printedMultipliers(table), table.curve);
}

/** How many printed Table 2 entries a set of D values reproduces when rounded to 4 decimals. */
export interface Reproduced {
  /** Printed entries whose value the candidate rounds to. */
  matches: number;
  /** Printed entries compared. */
  total: number;
}

/** The 4-decimal rounding the paper prints. */
export const round4 = (v: number): number => Math.round(v * 1e4) / 1e4;

/** Counts the printed D_i that `d` (segment array index) rounds to, to 4 decimals. */
export function reproduces(table: PrintedTable, d: ArrayLike<number>): Reproduced {
  let matches = 0;
  let total = 0;
  table.segments.forEach((p, j) => {
    if (p === null) return;
    total++;
    // Compared to a tolerance: the printed values are decimals, their binary doubles inexact.
    if (Math.abs(round4(d[j]!) - p) < 1e-9) matches++;
  });
  return { matches, total };
}

/** Both printed examples (Tables 2(a) and 2(b)), for a count over the whole paper. */
export const PRINTED_EXAMPLES = [
  printedTable(12, 6, 'open')!,
  printedTable(11, 6, 'closed')!,
] as const;

/** Table 2's provenance over both examples: what D from the printed Table 1 and the exact D reproduce. */
export interface Provenance {
  /** D from the printed Table 1 (all 16 printed entries, computed). */
  fromPrinted: Reproduced;
  /** The exact D_i of the linear system (12 of the 16, computed). */
  exact: Reproduced;
}

/** Counts, over Tables 2(a) and 2(b) together, the printed D_i each candidate reproduces. */
export function table2Provenance(): Provenance {
  const sum = (parts: Reproduced[]): Reproduced => ({
    matches: parts.reduce((a, p) => a + p.matches, 0),
    total: parts.reduce((a, p) => a + p.total, 0),
  });
  return {
    fromPrinted: sum(PRINTED_EXAMPLES.map((t) => reproduces(t, differencesFromPrinted(t)))),
    exact: sum(PRINTED_EXAMPLES.map((t) => reproduces(t, segmentDifferences(t.n, t.k, t.curve)))),
  };
}
