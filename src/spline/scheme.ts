import { SQRT3 } from './constants.ts';
import { assertCurve, assertK, assertN, type Curve } from './indexing.ts';

/**
 * The paper's own way to its closed forms, as an oracle for them: the linear system written out
 * (matrix (1) or (35)) and solved by Gaussian elimination with the paper's approximation. A
 * faithful transcription of a closed form matches this to rounding (~1e-15) for every n, while it
 * differs from the exact solve by the approximation (up to ~1e-4 for the smallest open curves):
 * measured against the scheme, a misprint stands out from the approximation at any n.
 */

/** The system `A ΔQ = 6 ΔP` as the paper writes it: the matrix, and the paper index of each unknown. */
export interface LinearSystem {
  /** The coefficient matrix, dense, row by row: eq. (1) for an open curve, eq. (35) for a closed one. */
  matrix: number[][];
  /** Paper index of the unknown `ΔQ_j` of each column: `1 … n−1` (open), `0 … n` (closed). */
  unknowns: number[];
}

/**
 * Eq. (1) (open: `Q_1 … Q_{n−1}`, 4 on the diagonal, 5 in the corners, the end conditions folded
 * in) or eq. (35) (closed: `Q_0 … Q_n`, cyclic, 1 in the two corners), for the paper's n.
 */
export function linearSystem(n: number, curve: Curve): LinearSystem {
  assertCurve(curve);
  assertN(n, curve);
  const first = curve === 'open' ? 1 : 0;
  const size = curve === 'open' ? n - 1 : n + 1;
  const matrix = Array.from({ length: size }, (_, i) => {
    const row = new Array<number>(size).fill(0);
    row[i] = 4;
    // Cyclic neighbours for the closed curve (Q_{−1} = Q_n, Q_{n+1} = Q_0); size ≥ 3, so distinct.
    if (curve === 'closed') {
      row[(i + size - 1) % size] = 1;
      row[(i + 1) % size] = 1;
    } else {
      if (i > 0) row[i - 1] = 1;
      if (i < size - 1) row[i + 1] = 1;
    }
    return row;
  });
  if (curve === 'open') {
    // Q_0 = Q_1 and Q_n = Q_{n−1} fold into the corners: 4 + 1 = 5.
    matrix[0]![0]! += 1;
    matrix[size - 1]![size - 1]! += 1;
  }
  return { matrix, unknowns: Array.from({ length: size }, (_, j) => first + j) };
}

/**
 * Row of the open system from which the paper takes the eliminated diagonal's second term
 * `b_{i−1}/b_i` as its limit `2 − √3` (Sec. 3.1, below eq. (5)): rows 1–3 keep 5, 19/5, 71/19.
 */
const FIRST_APPROXIMATE_ROW = 4;

/**
 * Multipliers `m_i`, `i = 0 … n`, by the paper's elimination: for an open curve forward
 * elimination with the pivots of eq. (6) — 5, 19/5, 71/19, then `2 + √3` from row 4 on and
 * `3 + √3` in the last row — and back substitution (App. 2); null for n < 5, where those rows
 * overlap and the paper gives no formula. For a closed curve the paper makes no approximation
 * (eqs. (37)–(40) are exact), so its scheme is plain Gaussian elimination of eq. (35).
 */
export function schemeMultipliers(n: number, k: number, curve: Curve): Float64Array | null {
  assertCurve(curve);
  assertN(n, curve);
  assertK(k, n, curve);
  if (curve === 'open' && n < 5) return null;
  const { matrix: a, unknowns } = linearSystem(n, curve);
  const size = unknowns.length;
  const rhs = unknowns.map((j) => (j === k ? 6 : 0)); // 6ΔP of eqs. (2)/(36), per unit ΔP_k
  const m = new Float64Array(n + 1);
  const x = curve === 'open' ? openScheme(a, rhs) : gauss(a, rhs);
  for (let j = 0; j < size; j++) m[unknowns[j]!] = x[j]!;
  if (curve === 'open') {
    m[0] = m[1]!; // end conditions Q_0 = Q_1, Q_n = Q_{n−1}
    m[n] = m[n - 1]!;
  }
  return m;
}

/**
 * Forward elimination and back substitution of the tridiagonal open system with the paper's
 * pivots: exact for rows 1–3 (eq. (4): 5, 19/5, 71/19), `a_ii − (2 − √3)` from row 4 on, which is
 * `2 + √3` and, in the last row (a = 5, eq. (5)), `3 + √3`. The right-hand side is carried
 * through with the same pivots, so ΔP′_i = (√3 − 2)^{i−k} ΔP_k from row 4 on (Sec. 3.1; the print
 * drops the sign, see errata.ts).
 */
function openScheme(a: number[][], rhs: number[]): number[] {
  const size = rhs.length;
  const d = new Array<number>(size);
  const g = rhs.slice();
  for (let j = 0; j < size; j++) {
    const row = j + 1; // the paper's row number
    if (j === 0) d[j] = a[0]![0]!;
    else {
      const l = a[j]![j - 1]! / d[j - 1]!;
      d[j] = row >= FIRST_APPROXIMATE_ROW ? a[j]![j]! - (2 - SQRT3) : a[j]![j]! - l * a[j - 1]![j]!;
      g[j] = g[j]! - l * g[j - 1]!;
    }
  }
  const q = new Array<number>(size);
  for (let j = size - 1; j >= 0; j--) {
    const next = j + 1 < size ? a[j]![j + 1]! * q[j + 1]! : 0;
    q[j] = (g[j]! - next) / d[j]!;
  }
  return q;
}

/**
 * Gaussian elimination without pivoting (the matrix of eq. (35) is strictly diagonally dominant,
 * so none is needed) on a dense copy; O(size³), fine for the sizes the tests use.
 */
function gauss(matrix: number[][], rhs: number[]): number[] {
  const a = matrix.map((row) => row.slice());
  const b = rhs.slice();
  const size = b.length;
  for (let p = 0; p < size; p++) {
    for (let i = p + 1; i < size; i++) {
      const l = a[i]![p]! / a[p]![p]!;
      if (l === 0) continue;
      for (let j = p; j < size; j++) a[i]![j]! -= l * a[p]![j]!;
      b[i]! -= l * b[p]!;
    }
  }
  const x = new Array<number>(size);
  for (let i = size - 1; i >= 0; i--) {
    let s = b[i]!;
    for (let j = i + 1; j < size; j++) s -= a[i]![j]! * x[j]!;
    x[i] = s / a[i]![i]!;
  }
  return x;
}
