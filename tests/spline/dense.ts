import type { End } from '../../src/spline/index.ts';

/** The end rows of an open curve over Q_0 … Q_n: coefficients from Q_0 (left) and mirrored. */
const END_ROWS: Record<End, number[]> = {
  paper: [1, -1], // Q_0 − Q_1 = 0
  natural: [1, -2, 1], // Q_0 − 2Q_1 + Q_2 = 0
  'not-a-knot': [1, -4, 6, -4, 1], // Q_0 − 4Q_1 + 6Q_2 − 4Q_3 + Q_4 = 0
};

/**
 * The full (n+1)×(n+1) matrix of an open curve with the given ends, row-major: row 0 is the left
 * end row, rows 1 … n−1 are `Q_{i−1} + 4Q_i + Q_{i+1}`, row n the mirrored end row. Null when an
 * end row does not fit in Q_0 … Q_n.
 */
export function denseMatrix(n: number, end: End): Float64Array | null {
  const size = n + 1;
  const rowEnd = END_ROWS[end];
  if (rowEnd.length > size) return null;
  const a = new Float64Array(size * size);
  rowEnd.forEach((c, j) => {
    a[j] = c;
    a[n * size + (n - j)] = c;
  });
  for (let i = 1; i < n; i++) {
    a[i * size + i - 1] = 1;
    a[i * size + i] = 4;
    a[i * size + i + 1] = 1;
  }
  return a;
}

/**
 * Solves `A X = B` by Gaussian elimination with partial pivoting (A: size×size, B: size×cols,
 * row-major, both copied). Returns null when a pivot is below 1e-12 (singular).
 */
export function gaussSolve(
  matrix: Float64Array,
  rhs: Float64Array,
  size: number,
  cols: number,
): Float64Array | null {
  const a = Float64Array.from(matrix);
  const b = Float64Array.from(rhs);
  for (let c = 0; c < size; c++) {
    let p = c;
    for (let r = c + 1; r < size; r++)
      if (Math.abs(a[r * size + c]!) > Math.abs(a[p * size + c]!)) p = r;
    if (Math.abs(a[p * size + c]!) < 1e-12) return null;
    if (p !== c) {
      for (let j = 0; j < size; j++) {
        const t = a[c * size + j]!;
        a[c * size + j] = a[p * size + j]!;
        a[p * size + j] = t;
      }
      for (let j = 0; j < cols; j++) {
        const t = b[c * cols + j]!;
        b[c * cols + j] = b[p * cols + j]!;
        b[p * cols + j] = t;
      }
    }
    const d = a[c * size + c]!;
    for (let r = c + 1; r < size; r++) {
      const f = a[r * size + c]! / d;
      if (f === 0) continue; // banded: most rows have nothing to eliminate
      for (let j = c; j < size; j++) a[r * size + j] = a[r * size + j]! - f * a[c * size + j]!;
      for (let j = 0; j < cols; j++) b[r * cols + j] = b[r * cols + j]! - f * b[c * cols + j]!;
    }
  }
  for (let c = size - 1; c >= 0; c--) {
    for (let j = 0; j < cols; j++) {
      let s = b[c * cols + j]!;
      for (let k = c + 1; k < size; k++) s -= a[c * size + k]! * b[k * cols + j]!;
      b[c * cols + j] = s / a[c * size + c]!;
    }
  }
  return b;
}

/** Control points Q_0 … Q_n (interleaved) of knots P_1 … P_{n−1} by the dense solve, or null. */
export function denseControl(knots: ArrayLike<number>, end: End): Float64Array | null {
  const n = knots.length / 2 + 1;
  const a = denseMatrix(n, end);
  if (!a) return null;
  const b = new Float64Array(2 * (n + 1));
  for (let i = 0; i < knots.length; i++) b[i + 2] = 6 * knots[i]!;
  return gaussSolve(a, b, n + 1, 2);
}

/** Multipliers m_0 … m_n of knot k (`6 A⁻¹ e_k`) by the dense solve, or null. */
export function denseMultipliers(n: number, k: number, end: End): Float64Array | null {
  const a = denseMatrix(n, end);
  if (!a) return null;
  const b = new Float64Array(n + 1);
  b[k] = 6;
  return gaussSolve(a, b, n + 1, 1);
}

/** All multipliers at once: column k − 1 of the result holds m for knot k (n+1 rows, n−1 columns). */
export function denseAllMultipliers(n: number, end: End): Float64Array | null {
  const a = denseMatrix(n, end);
  if (!a) return null;
  const cols = n - 1;
  const b = new Float64Array((n + 1) * cols);
  for (let k = 1; k < n; k++) b[k * cols + k - 1] = 6;
  return gaussSolve(a, b, n + 1, cols);
}
