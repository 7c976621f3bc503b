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
