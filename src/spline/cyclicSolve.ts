import { band, factorBand, solveBand } from './bandSolve.ts';

/**
 * A cyclic banded system: row i has `width` entries at columns `(start[i] + j) mod size`,
 * j < width, in `values[i·width + j]` — a closed curve's collocation matrix.
 */
export interface CyclicRows {
  size: number;
  width: number;
  start: Int32Array;
  values: Float64Array;
}

/**
 * A solver for a cyclic banded system, O(size · width²) to set up and per solve: the matrix is
 * its band A plus the entries that wrap round the corners, `A + U Vᵀ` with U the few rows that
 * wrap, so Woodbury's identity needs one banded factorisation and a small dense solve
 * (scipy's `_woodbury_algorithm` does the same). A loop too short for a band (size ≤ 2·width)
 * is solved densely. Returns null when the matrix is singular.
 */
export function cyclicSolver(
  rows: CyclicRows,
): ((rhs: Float64Array, cols: number) => Float64Array) | null {
  const { size, width, start, values } = rows;
  if (size <= 2 * width) {
    const dense = band(size, size - 1, size - 1);
    const w = 3 * size - 2;
    for (let i = 0; i < size; i++)
      for (let j = 0; j < width; j++) {
        const c = (((start[i]! + j) % size) + size) % size;
        dense.data[i * w + c - i + size - 1]! += values[i * width + j]!;
      }
    if (!factorBand(dense)) return null;
    return (rhs, cols) => solveBand(dense, rhs, cols);
  }
  let kl = 0;
  let ku = 0;
  for (let i = 0; i < size; i++) {
    kl = Math.max(kl, i - start[i]!);
    ku = Math.max(ku, start[i]! + width - 1 - i);
  }
  const a = band(size, kl, ku);
  const aw = 2 * kl + ku + 1;
  const wrapRows: number[] = [];
  const wrapped: { row: number; col: number; v: number }[] = [];
  for (let i = 0; i < size; i++) {
    let wraps = false;
    for (let j = 0; j < width; j++) {
      const c = start[i]! + j;
      const v = values[i * width + j]!;
      if (c >= 0 && c < size) a.data[i * aw + c - i + kl] = v;
      else if (v !== 0) {
        wraps = true;
        wrapped.push({ row: wrapRows.length, col: (c + size) % size, v });
      }
    }
    if (wraps) wrapRows.push(i);
  }
  if (!factorBand(a)) return null;
  const p = wrapRows.length;
  // Z = A⁻¹ U, and S = I + Vᵀ Z (p × p), factored once.
  const z = new Float64Array(size * p);
  wrapRows.forEach((r, q) => {
    z[r * p + q] = 1;
  });
  solveBand(a, z, p);
  const s = band(Math.max(p, 1), Math.max(p - 1, 0), Math.max(p - 1, 0));
  const sw = 3 * Math.max(p, 1) - 2;
  for (let q = 0; q < p; q++) s.data[q * sw + Math.max(p - 1, 0)] = 1;
  for (const { row, col, v } of wrapped)
    for (let q = 0; q < p; q++) s.data[row * sw + q - row + p - 1]! += v * z[col * p + q]!;
  if (p > 0 && !factorBand(s)) return null;
  return (rhs, cols) => {
    solveBand(a, rhs, cols);
    if (p === 0) return rhs;
    const t = new Float64Array(p * cols);
    for (const { row, col, v } of wrapped)
      for (let q = 0; q < cols; q++) t[row * cols + q]! += v * rhs[col * cols + q]!;
    solveBand(s, t, cols);
    for (let i = 0; i < size; i++)
      for (let q = 0; q < p; q++) {
        const f = z[i * p + q]!;
        if (f !== 0) for (let c = 0; c < cols; c++) rhs[i * cols + c]! -= f * t[q * cols + c]!;
      }
    return rhs;
  };
}
