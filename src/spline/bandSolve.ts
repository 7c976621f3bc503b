/**
 * A banded matrix and its LU factorisation with partial pivoting (LAPACK's gbtrf/gbtrs, which
 * scipy's make_interp_spline calls): O(size · kl · (kl + ku)). Row i keeps the columns
 * `i − kl … i + kl + ku` (room for the fill-in a row swap brings).
 */
export interface Band {
  size: number;
  kl: number;
  ku: number;
  /** Row-major, `width = 2·kl + ku + 1` per row; entry (i, j) at `i·width + j − i + kl`. */
  data: Float64Array;
  /** The row swapped with row i at step i (after factorBand). */
  pivots: Int32Array;
}

/** An empty band matrix. */
export function band(size: number, kl: number, ku: number): Band {
  const width = 2 * kl + ku + 1;
  return { size, kl, ku, data: new Float64Array(size * width), pivots: new Int32Array(size) };
}

const width = (b: Band) => 2 * b.kl + b.ku + 1;

/** Sets entry (i, j); j must lie within `i − kl … i + ku`. */
export function setEntry(b: Band, i: number, j: number, v: number): void {
  b.data[i * width(b) + j - i + b.kl] = v;
}

function at(b: Band, i: number, j: number): number {
  const o = j - i + b.kl;
  return o < 0 || o >= width(b) ? 0 : b.data[i * width(b) + o]!;
}

function put(b: Band, i: number, j: number, v: number): void {
  b.data[i * width(b) + j - i + b.kl] = v;
}

/** Factors `b` in place (PA = LU); returns false when a pivot is exactly zero (singular). */
export function factorBand(b: Band): boolean {
  const { size, kl, ku } = b;
  for (let c = 0; c < size; c++) {
    const last = Math.min(size - 1, c + kl);
    let p = c;
    for (let r = c + 1; r <= last; r++) if (Math.abs(at(b, r, c)) > Math.abs(at(b, p, c))) p = r;
    b.pivots[c] = p;
    if (at(b, p, c) === 0) return false;
    const hi = Math.min(size - 1, c + kl + ku);
    if (p !== c) {
      for (let j = c; j <= hi; j++) {
        const v = at(b, c, j);
        put(b, c, j, at(b, p, j));
        put(b, p, j, v);
      }
    }
    const d = at(b, c, c);
    for (let r = c + 1; r <= last; r++) {
      const f = at(b, r, c) / d;
      put(b, r, c, f); // the multiplier, kept for solveBand
      if (f === 0) continue;
      for (let j = c + 1; j <= hi; j++) put(b, r, j, at(b, r, j) - f * at(b, c, j));
    }
  }
  return true;
}

/** Solves `A X = B` in place in `rhs` (size rows × cols, row-major) with a factored band. */
export function solveBand(b: Band, rhs: Float64Array, cols: number): Float64Array {
  const { size, kl, ku } = b;
  for (let c = 0; c < size; c++) {
    const p = b.pivots[c]!;
    if (p !== c)
      for (let q = 0; q < cols; q++) {
        const v = rhs[c * cols + q]!;
        rhs[c * cols + q] = rhs[p * cols + q]!;
        rhs[p * cols + q] = v;
      }
    const last = Math.min(size - 1, c + kl);
    for (let r = c + 1; r <= last; r++) {
      const f = at(b, r, c);
      if (f !== 0) for (let q = 0; q < cols; q++) rhs[r * cols + q]! -= f * rhs[c * cols + q]!;
    }
  }
  for (let c = size - 1; c >= 0; c--) {
    const hi = Math.min(size - 1, c + kl + ku);
    const d = at(b, c, c);
    for (let q = 0; q < cols; q++) {
      let s = rhs[c * cols + q]!;
      for (let j = c + 1; j <= hi; j++) s -= at(b, c, j) * rhs[j * cols + q]!;
      rhs[c * cols + q] = s / d;
    }
  }
  return rhs;
}
