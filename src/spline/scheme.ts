import { SQRT3 } from './constants.ts';
import { assertCurve, assertK, assertN, type Curve } from './indexing.ts';

/**
 * The paper's own way to its closed forms, as an oracle for them: the linear system written out
 * (matrix (1) or (35)) and solved by Gaussian elimination with the paper's approximation. A
 * faithful transcription of a closed form matches this to rounding (~1e-15) for every n, while it
 * differs from the exact solve by the approximation (up to 1.7e-4 for an open curve): measured
 * against the scheme, a misprint stands out from the approximation however small its effect.
 */

/** The system `A ΔQ = 6 ΔP` as the paper writes it: the matrix, and the paper index of each unknown. */
export interface LinearSystem {
  /** The coefficient matrix, dense, row by row: eq. (1) for an open curve, eq. (35) for a closed one. */
  matrix: number[][];
  /** Paper index of the unknown `ΔQ_j` of each column: `1 … n−1` (open), `0 … n` (closed). */
  unknowns: number[];
}

/**
 * Eq. (1) or (35) by its bands: row j (0-based) has `sub[j]` in column j − 1, `diag[j]` and
 * `sup[j]` in column j + 1, where column −1 and column `size` wrap round to the other end: the
 * corners, 0 for an open curve and 1 for a closed one (Q_{−1} = Q_n, Q_{n+1} = Q_0).
 */
interface Bands {
  sub: number[];
  diag: number[];
  sup: number[];
}

/** The bands of the system for the paper's n (n already checked). */
function bands(n: number, curve: Curve): Bands {
  const size = curve === 'open' ? n - 1 : n + 1;
  const corner = curve === 'open' ? 0 : 1;
  const diag = new Array<number>(size).fill(4);
  if (curve === 'open') {
    // Q_0 = Q_1 and Q_n = Q_{n−1} fold into the corners of the diagonal: 4 + 1 = 5.
    diag[0] = 5;
    diag[size - 1] = 5;
  }
  const sub = diag.map((_, j) => (j === 0 ? corner : 1));
  const sup = diag.map((_, j) => (j === size - 1 ? corner : 1));
  return { sub, diag, sup };
}

/**
 * Eq. (1) (open: `Q_1 … Q_{n−1}`, 4 on the diagonal, 5 in the corners, the end conditions folded
 * in) or eq. (35) (closed: `Q_0 … Q_n`, cyclic, 1 in the two corners), for the paper's n.
 */
export function linearSystem(n: number, curve: Curve): LinearSystem {
  assertCurve(curve);
  assertN(n, curve);
  const { sub, diag, sup } = bands(n, curve);
  const size = diag.length;
  const matrix = diag.map((v, i) => {
    const row = new Array<number>(size).fill(0);
    // A closed curve has size ≥ 3, so the wrapped neighbours never land on one column.
    row[(i + size - 1) % size]! += sub[i]!;
    row[(i + 1) % size]! += sup[i]!;
    row[i] = v;
    return row;
  });
  const first = curve === 'open' ? 1 : 0;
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
  const a = bands(n, curve);
  const first = curve === 'open' ? 1 : 0;
  const rhs = a.diag.map((_, j) => (j + first === k ? 6 : 0)); // 6ΔP of eqs. (2)/(36), per unit ΔP_k
  const x = curve === 'open' ? openScheme(a, rhs) : cyclicGauss(a, rhs);
  const m = new Float64Array(n + 1);
  for (let j = 0; j < x.length; j++) m[j + first] = x[j]!;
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
 * through with the same pivots, so for k ≥ 4 it is ΔP′_i = (√3 − 2)^{i−k} ΔP_k for i ≥ k
 * (Sec. 3.1; the print drops the sign, see errata.ts).
 */
function openScheme({ sub, diag, sup }: Bands, rhs: number[]): number[] {
  const size = rhs.length;
  const d = new Array<number>(size);
  const g = rhs.slice();
  d[0] = diag[0]!;
  for (let j = 1; j < size; j++) {
    const row = j + 1; // the paper's row number
    const l = sub[j]! / d[j - 1]!;
    d[j] = row >= FIRST_APPROXIMATE_ROW ? diag[j]! - (2 - SQRT3) : diag[j]! - l * sup[j - 1]!;
    g[j] = g[j]! - l * g[j - 1]!;
  }
  const q = new Array<number>(size);
  q[size - 1] = g[size - 1]! / d[size - 1]!;
  for (let j = size - 2; j >= 0; j--) q[j] = (g[j]! - sup[j]! * q[j + 1]!) / d[j]!;
  return q;
}

/**
 * Gaussian elimination of the cyclic system (35), row by row, without pivoting (the matrix is
 * strictly diagonally dominant) and without approximation. Its only fill-in is the last column
 * (`e`) and the last row, so it runs in O(n): rows 0 … size − 2 keep pivot `d`, the entry `s` right
 * of it and `e`; the last row keeps the entry under the current pivot (`low`) and its diagonal.
 */
function cyclicGauss({ sub, diag, sup }: Bands, rhs: number[]): number[] {
  const size = rhs.length; // ≥ 3
  const last = size - 1;
  const d = new Array<number>(last);
  const s = new Array<number>(last);
  const e = new Array<number>(last).fill(0);
  const g = rhs.slice();
  d[0] = diag[0]!;
  s[0] = sup[0]!;
  e[0] = sub[0]!; // the corner a[0][last]
  let low = sup[last]!; // the corner a[last][0]
  let lastDiag = diag[last]!;
  for (let p = 0; p < last; p++) {
    if (p + 1 < last) {
      // Row p + 1 minus l times row p: its sub-diagonal entry goes, the last column fills in.
      const l = sub[p + 1]! / d[p]!;
      d[p + 1] = diag[p + 1]! - l * s[p]!;
      s[p + 1] = sup[p + 1]!;
      e[p + 1] = -l * e[p]!;
      g[p + 1] = g[p + 1]! - l * g[p]!;
      if (p + 1 === last - 1) {
        s[p + 1]! += e[p + 1]!; // for row last − 1, "right of the pivot" is the last column
        e[p + 1] = 0;
      }
    }
    // The last row minus l times row p: its entry under pivot p goes, the next one fills in.
    const l = low / d[p]!;
    lastDiag -= l * (p + 1 < last ? e[p]! : s[p]!);
    g[last] = g[last]! - l * g[p]!;
    if (p + 1 < last) low = (p + 1 === last - 1 ? sub[last]! : 0) - l * s[p]!;
  }
  const x = new Array<number>(size);
  x[last] = g[last]! / lastDiag;
  for (let j = last - 1; j >= 0; j--) {
    x[j] = (g[j]! - s[j]! * (j + 1 === last ? x[last]! : x[j + 1]!) - e[j]! * x[last]!) / d[j]!;
  }
  return x;
}
