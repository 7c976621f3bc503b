import { pinnedMultiplier } from '../spline/ends.ts';
import { type Curve, type End, knotRange, shiftMultipliers } from '../spline/index.ts';
import { indexRun } from '../spline/moveKnot.ts';
import { multiplierAt } from '../spline/multiplierAt.ts';

/**
 * The influence matrix of a curve: row k is a unit move of knot P_k, column i is
 * control point Q_i, the cell is m_i (`ΔQ_i = m_i ΔP_k`, `m = 6 A⁻¹ e_k`, so the rows are the
 * columns of 6 A⁻¹). Paper indexing throughout (src/spline/indexing.ts); an open curve's columns
 * include Q_0 and Q_n (its end rows copy or extrapolate them).
 *
 * It depends on n, the curve and the end condition only — not on where the knots are: A is the
 * same matrix for every knot position (a uniform spline), so a drag, which moves knots and keeps
 * n, curve and end, never changes it. Only the window (above INFLUENCE_FULL knots) follows k.
 */

/** Curves with at most this many knots show every row and column; longer ones a window this size. */
export const INFLUENCE_FULL = 60;

/** Which rows (knots) and columns (control points) are shown, paper indices, first … last. */
export interface InfluenceWindow {
  rows: [number, number];
  cols: [number, number];
  /** True when every knot and every control point is shown. */
  full: boolean;
}

/** The shown part of the influence matrix and what it is of. */
export interface InfluenceMatrix extends InfluenceWindow {
  curve: Curve;
  n: number;
  end: End;
  /** Row-major, one row per shown knot: cell (k, i) at `(k − rows[0]) · width + (i − cols[0])`. */
  values: Float64Array;
  /** Columns per row. */
  width: number;
}

/** `size` consecutive indices of lo … hi centred on c, slid inside (all of them if fewer). */
function span(lo: number, hi: number, c: number, size: number): [number, number] {
  const from = Math.round(c) - Math.floor(size / 2);
  const run = indexRun(lo, hi, from, from + size - 1, 'slide');
  return [run.from, run.from + run.count - 1];
}

/**
 * The window of a curve's influence matrix around knot `centre`: everything up to `size` knots,
 * else `size` rows and `size` columns centred on it, clamped at the index range's ends (on a
 * closed curve too: the window does not wrap round, so its columns read left to right).
 */
export function influenceWindow(
  n: number,
  curve: Curve,
  centre: number,
  size = INFLUENCE_FULL,
): InfluenceWindow {
  const [lo, hi] = knotRange(n, curve);
  if (hi - lo + 1 <= size) return { rows: [lo, hi], cols: [0, n], full: true };
  return { rows: span(lo, hi, centre, size), cols: span(0, n, centre, size), full: false };
}

/**
 * The influence matrix of a curve with the paper's n, its end condition, in the window around
 * knot `centre`: exact multipliers, each row by shiftMultipliers when the matrix is shown whole,
 * else each cell by the same closed forms (O(size²) at any n instead of O(size · n)).
 */
export function influenceMatrix(
  n: number,
  curve: Curve,
  end: End,
  centre: number,
  size = INFLUENCE_FULL,
): InfluenceMatrix {
  return influenceCells(n, curve, end, influenceWindow(n, curve, centre, size));
}

/** The cells of a given window of the influence matrix (one influenceWindow returned). */
export function influenceCells(
  n: number,
  curve: Curve,
  end: End,
  w: InfluenceWindow,
): InfluenceMatrix {
  const width = w.cols[1] - w.cols[0] + 1;
  const values = new Float64Array((w.rows[1] - w.rows[0] + 1) * width);
  for (let k = w.rows[0]; k <= w.rows[1]; k++) {
    const at = (k - w.rows[0]) * width;
    if (w.full) shiftMultipliers(n, k, curve, values.subarray(at, at + width), end);
    else
      for (let i = w.cols[0]; i <= w.cols[1]; i++)
        values[at + i - w.cols[0]] = multiplierAt(n, k, i, curve, end);
  }
  return { rows: w.rows, cols: w.cols, full: w.full, curve, n, end, values, width };
}

/** Cell m_i of row k, or NaN outside the window. */
export function cellOf(m: InfluenceMatrix, k: number, i: number): number {
  if (k < m.rows[0] || k > m.rows[1] || i < m.cols[0] || i > m.cols[1]) return Number.NaN;
  return m.values[(k - m.rows[0]) * m.width + i - m.cols[0]]!;
}

/**
 * Why cell (k, i) is 0, or null when it is not: 'exact' where the end condition makes it so (a
 * pinned column, natural Q_1 = P_1 or not-a-knot Q_2 = (8P_2 − P_1 − P_3)/6 and their mirrors, on
 * the row of a knot the pin does not use), else 'underflow' (a value too small for a double).
 */
export function zeroKind(m: InfluenceMatrix, k: number, i: number): 'exact' | 'underflow' | null {
  if (cellOf(m, k, i) !== 0) return null;
  return m.curve === 'open' && pinnedMultiplier(m.n, k, i, m.end) === 0 ? 'exact' : 'underflow';
}

/** What the caption says, computed from the shown cells. */
export interface InfluenceSummary {
  /** Cells shown, and how many of them are 0 (a full inverse with the paper's ends: none). */
  cells: number;
  zeros: number;
  /**
   * Of the zeros, those the end condition makes: cells of a pinned column (natural Q_1 = P_1,
   * not-a-knot Q_2 = (8P_2 − P_1 − P_3)/6, and their mirrors) on a row of a knot the pin does not
   * use — exact zeros, not rounding. The rest (`zeros − exact`) are values too small for a double.
   */
  exact: number;
  /** The pinned columns shown that hold those exact zeros, ascending. */
  pinned: number[];
  /** The smallest non-zero |m_i| shown. */
  smallest: number;
  /** The row the ratio and the diagonal are read from. */
  row: number;
  /** Its m_k (the diagonal cell). */
  diagonal: number;
  /** m_{k±1} / m_k on that row, towards its longer side: the band's decay per step. */
  ratio: number;
  /** The open curve's end rows, when shown: the first and last knot's own m (m_1 at P_1, …). */
  ends: { first: [number, number] | null; last: [number, number] | null } | null;
}

/** The caption's numbers: the zeros, the band's decay along `row`, the end rows' diagonals. */
export function influenceSummary(m: InfluenceMatrix, row: number): InfluenceSummary {
  const k = Math.max(m.rows[0], Math.min(m.rows[1], row));
  let zeros = 0;
  let exact = 0;
  const pinned = new Set<number>();
  let smallest = Number.POSITIVE_INFINITY;
  for (let r = m.rows[0]; r <= m.rows[1]; r++)
    for (let i = m.cols[0]; i <= m.cols[1]; i++) {
      const v = cellOf(m, r, i);
      if (v !== 0) {
        smallest = Math.min(smallest, Math.abs(v));
        continue;
      }
      zeros++;
      if (zeroKind(m, r, i) === 'exact') {
        exact++;
        pinned.add(i);
      }
    }
  const diagonal = cellOf(m, k, k);
  // Towards the longer side of the row: an end row's outer neighbour is its copy (Q_0 = Q_1).
  const next = k - m.cols[0] > m.cols[1] - k ? k - 1 : k + 1;
  let ends: InfluenceSummary['ends'] = null;
  if (m.curve === 'open') {
    const [lo, hi] = knotRange(m.n, m.curve);
    const own = (j: number): [number, number] | null =>
      j >= m.rows[0] && j <= m.rows[1] ? [j, cellOf(m, j, j)] : null;
    ends = { first: own(lo), last: own(hi) };
  }
  return {
    cells: m.values.length,
    zeros,
    exact,
    pinned: [...pinned].sort((a, b) => a - b),
    smallest,
    row: k,
    diagonal,
    ratio: cellOf(m, k, next) / diagonal,
    ends,
  };
}

/** What the live line reads of one row: the cells near the diagonal and the rest in one number. */
export interface RowReadout {
  /** The cells read out, [i, m_i], i ascending (k ± reach, inside the window). */
  shown: [number, number][];
  /** How many of the row's shown cells are not read out. */
  more: number;
  /** The largest |m_i| among those, and its column (null when there are none). */
  largest: [number, number] | null;
}

/** Row k's cells k − reach … k + reach, and the largest of the others in size (not signed). */
export function rowReadout(m: InfluenceMatrix, k: number, reach: number): RowReadout {
  const shown: [number, number][] = [];
  let largest: [number, number] | null = null;
  for (let i = m.cols[0]; i <= m.cols[1]; i++) {
    const v = cellOf(m, k, i);
    if (Math.abs(i - k) <= reach) shown.push([i, v]);
    else if (largest === null || Math.abs(v) > Math.abs(largest[1])) largest = [i, v];
  }
  return { shown, more: m.width - shown.length, largest };
}
