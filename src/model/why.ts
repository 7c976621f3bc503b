import { SQRT3 } from '../spline/constants.ts';
import type { Curve, End } from '../spline/indexing.ts';
import { multiplierAt } from '../spline/multiplierAt.ts';
import { openCentre, openCentreLimit } from '../spline/multipliers.ts';
import { paperMultipliers } from '../spline/paper.ts';
import { linearSystem } from '../spline/scheme.ts';
import type { Model } from './model.ts';
import { type SymmetryGap, symmetryGap } from './rules.ts';

export { WHY_STEPS } from './limits.ts';

/** The largest n whose elimination is drawn as a matrix (n − 1 unknowns: Fig. 2's n = 12 fits). */
export const WHY_MATRIX_MAX_N = 12;

/** One ratio of neighbouring multipliers, going away from k: m_i / m_{i∓1}. */
export interface WhyRatio {
  /** Paper index i of the numerator. */
  i: number;
  /** Paper index of the denominator (i − 1 right of k, i + 1 left of it). */
  from: number;
  ratio: number;
}

/** One row of a symmetry check: m_{k+j} and m_{k−j} (cyclic on a closed curve). */
export interface WhyPair {
  j: number;
  plus: number;
  minus: number;
}

/** The open system's forward elimination for the paper's n and a unit move of knot k. */
export interface WhyElimination {
  n: number;
  k: number;
  /** a′_ii, i = 1 … n − 1 (index i − 1). */
  pivots: number[];
  /** What the paper takes each pivot for: 5, 19/5, 71/19, then 2 + √3, the last 3 + √3. */
  approx: number[];
  /** ΔP′_i / ΔP_k after the elimination, i = 1 … n − 1 (index i − 1). */
  rhs: number[];
  /** ΔQ_i / ΔP_k by back substitution on A′ ΔQ = 6 ΔP′, i = 0 … n (end conditions copied). */
  back: Float64Array;
}

/** Everything the why panel shows, computed from the current curve. */
export interface WhyNumbers {
  curve: Curve;
  n: number;
  /** The knot the steps use: the moved one, or (none moved yet) the middle one. */
  k: number;
  /** True when no knot is moved and k is the middle knot. */
  assumedK: boolean;
  /** True when the curve's own end condition is not the paper's (the steps use the paper's). */
  otherEnds: boolean;
  /** The curve's own end condition, and its own m_k (under `otherEnds` not the steps' `mk`). */
  end: End;
  ownMk: number;
  /** Step 1: ratios going away from k on both sides, m_k, and m_k's long-curve limit at this k. */
  ratios: WhyRatio[];
  mk: number;
  mkLimit: number;
  /** Step 2: b_1 … b_10, the footnote (i = 2 … 6), and the open system's elimination (null if n < 3). */
  b: number[];
  footnote: { i: number; ratio: number; error: number }[];
  elimination: WhyElimination | null;
  /** Step 3: the paper's corrected closed forms for this open curve (null: closed, or n < 5). */
  paper: Float64Array | null;
  /**
   * Step 3's rows: i = from … from + exact.length − 1 around the elimination's k (k ± 5 inside
   * 0 … n), with the open system's exact m_i from the closed form (not the back substitution).
   */
  rows: { from: number; exact: number[] } | null;
  /** Step 3: exact m_1 (k = 1) and m_2 (k = 2) for an open curve of this n, and their limits. */
  ends: { m1: number; m2: number; limit1: number; limit2: number } | null;
  /** Step 4: m_{k±j} of a closed curve of this n and k (this one, if closed); R_1 … R_6. */
  closedPairs: WhyPair[];
  openPairs: WhyPair[] | null;
  /**
   * Step 4, an open curve: how far its pairs are from symmetric, over every pair (not only the
   * five shown), by the findings' rule (rules.ts): what its sentence says.
   */
  openSymmetry: SymmetryGap | null;
  R: number[];
}

/**
 * Pairs step 4 compares at most: beyond 600 steps from k the paper ends' |m_i| < 1.8 · 0.27^600
 * underflows to 0, so no gap further out can be the largest; a 100,000-knot curve stays cheap.
 */
const SYMMETRY_REACH = 600;

/** b_i, i = 1 … count: b_1 = 1, b_2 = 5, b_i = 4b_{i−1} − b_{i−2} (Appendix 1; 1, 5, 19, 71, …). */
export function bSequence(count: number): number[] {
  const b = [1, 5];
  while (b.length < count) b.push(4 * b[b.length - 1]! - b[b.length - 2]!);
  return b.slice(0, count);
}

/** The footnote of Sec. 3.1: relative error of b_{i−1}/b_i against 2 − √3, i = 2 … 6. */
export function footnoteErrors(): { i: number; ratio: number; error: number }[] {
  const b = bSequence(6);
  const h = 2 - SQRT3;
  return [2, 3, 4, 5, 6].map((i) => {
    const ratio = b[i - 2]! / b[i - 1]!;
    return { i, ratio, error: Math.abs(ratio - h) / h };
  });
}

/** R_i = (√3/6){(2+√3)^i − (2−√3)^i} of Sec. 3.2, i = 1 … count (1, 4, 15, 56, …). */
export function closedR(count: number): number[] {
  const out: number[] = [];
  for (let i = 1; i <= count; i++) out.push((SQRT3 / 6) * ((2 + SQRT3) ** i - (2 - SQRT3) ** i));
  return out;
}

/**
 * Eq. (2) for an open curve (eq. (1)'s matrix over Q_1 … Q_{n−1}, 5 in the corners) and a unit
 * move of knot k, solved as the paper does but without its approximation: forward elimination,
 * pivots a′_ii = 4 − 1/a′_{i−1,i−1} (= 4 − b_{i−1}/b_i, eq. (4)), the last one 5 − 1/a′_{n−2,n−2}
 * (eq. (5)); then back substitution.
 */
export function openElimination(n: number, k: number): WhyElimination {
  const size = n - 1;
  const pivots: number[] = [];
  const rhs: number[] = [];
  for (let i = 1; i <= size; i++) {
    const diag = i === 1 || i === size ? 5 : 4;
    const prev = i === 1 ? null : pivots[i - 2]!;
    pivots.push(prev === null ? diag : diag - 1 / prev);
    const own = i === k ? 1 : 0;
    rhs.push(prev === null ? own : own - rhs[i - 2]! / prev);
  }
  const approx = pivots.map((_, j) => {
    const i = j + 1;
    if (i === size) return i >= 4 ? 3 + SQRT3 : pivots[j]!;
    return i === 1 ? 5 : i === 2 ? 19 / 5 : i === 3 ? 71 / 19 : 2 + SQRT3;
  });
  const back = new Float64Array(n + 1);
  for (let i = size; i >= 1; i--) {
    const next = i === size ? 0 : back[i + 1]!;
    back[i] = (6 * rhs[i - 1]! - next) / pivots[i - 1]!;
  }
  back[0] = back[1]!;
  back[n] = back[n - 1]!;
  return { n, k, pivots, approx, rhs, back };
}

/**
 * The augmented matrix [A | 6ΔP] of the open system after `stage` steps of forward elimination
 * (stage 0: as written; stage n − 2: done), rows i = 1 … n − 1 of a unit move of knot k.
 */
export function eliminationStage(n: number, k: number, stage: number): number[][] {
  // Eq. (1)'s matrix as the library builds it, with the right-hand side 6ΔP as its last column.
  const rows = linearSystem(n, 'open').matrix.map((row, r) => [...row, r + 1 === k ? 6 : 0]);
  const size = rows.length;
  for (let s = 0; s < Math.min(stage, size - 1); s++) {
    const f = rows[s + 1]![s]! / rows[s]![s]!;
    for (let c = 0; c <= size; c++) rows[s + 1]![c]! -= f * rows[s]![c]!;
    rows[s + 1]![s] = 0; // exactly zero, not a rounding residue
  }
  return rows;
}

/** m_i by the paper's index i (0 … n), one at a time: what the panel shows, not all n + 1. */
type MultiplierAt = (i: number) => number;

/** Exact m_i of a unit move of knot k with the paper's ends, each O(1) (multiplierAt). */
const exactAt =
  (n: number, k: number, curve: Curve): MultiplierAt =>
  (i) =>
    multiplierAt(n, k, i, curve, 'paper');

/** m_{k+j} and m_{k−j} for j = 1 … count, cyclic (closed) or where both exist (open, 1 … n−1). */
function pairs(m: MultiplierAt, n: number, k: number, curve: Curve, count: number): WhyPair[] {
  const out: WhyPair[] = [];
  const N = n + 1;
  for (let j = 1; j <= count; j++) {
    if (curve === 'closed') {
      if (2 * j > N) break;
      out.push({ j, plus: m((k + j) % N), minus: m((k - j + N) % N) });
    } else {
      if (k - j < 1 || k + j > n - 1) break;
      out.push({ j, plus: m(k + j), minus: m(k - j) });
    }
  }
  return out;
}

/** Ratios going away from k, up to `reach` steps each side (open: inside 1 … n−1). */
function ratiosOf(m: MultiplierAt, n: number, k: number, curve: Curve, reach: number): WhyRatio[] {
  const N = n + 1;
  const out: WhyRatio[] = [];
  for (const dir of [-1, 1]) {
    for (let j = 1; j <= reach; j++) {
      let i = k + dir * j;
      let from = i - dir;
      if (curve === 'closed') {
        if (2 * j > N) break;
        i = (i + N) % N;
        from = (from + N) % N;
      } else if (i < 1 || i > n - 1) break;
      out.push({ i, from, ratio: m(i) / m(from) });
    }
  }
  return out.sort((a, b) => a.i - b.i);
}

/** Every number of the why panel for the current model (its curve, n and moved knot). */
export function whyNumbers(model: Model): WhyNumbers {
  const { curve, n } = model;
  const lo = curve === 'open' ? 1 : 0;
  const hi = curve === 'open' ? n - 1 : n;
  const assumedK = model.k === null;
  const k = model.k ?? Math.round((lo + hi) / 2);
  // The model's own multipliers when they are the paper's knot move; else the closed form, read
  // only where the panel shows a number (a 100,000-knot curve stays cheap).
  const own = model.mode === 'knot' && model.end === 'paper' && !assumedK ? model.exact : null;
  const m: MultiplierAt = own ? (i) => own.m[i]! : exactAt(n, k, curve);
  // The open system of the same n, k clamped to its knots (a closed curve's 0 and n are not).
  const kOpen = Math.min(Math.max(k, 1), n - 1);
  const openOk = n >= 3;
  // Only the rows step 3 shows, each O(1) from the closed form: a long curve stays cheap.
  let rows: WhyNumbers['rows'] = null;
  if (openOk) {
    const from = Math.max(0, kOpen - 5);
    const to = Math.min(n, kOpen + 5);
    const at = exactAt(n, kOpen, 'open');
    const exact: number[] = [];
    for (let i = from; i <= to; i++) exact.push(at(i));
    rows = { from, exact };
  }
  const closed = curve === 'closed' ? m : exactAt(n, k, 'closed');
  return {
    curve,
    n,
    k,
    assumedK,
    otherEnds: model.end !== 'paper',
    end: model.end,
    ownMk: model.end === 'paper' ? m(k) : multiplierAt(n, k, k, curve, model.end),
    ratios: ratiosOf(m, n, k, curve, 4),
    mk: m(k),
    mkLimit: curve === 'open' ? openCentreLimit(Math.min(k, n - k)) : SQRT3,
    b: bSequence(10),
    footnote: footnoteErrors(),
    elimination: openOk ? openElimination(n, kOpen) : null,
    paper: curve === 'open' && n >= 5 ? paperMultipliers(n, k, 'open') : null,
    rows,
    ends:
      n >= 4
        ? {
            m1: openCentre(n, 1),
            m2: openCentre(n, 2),
            limit1: openCentreLimit(1),
            limit2: openCentreLimit(2),
          }
        : null,
    closedPairs: pairs(closed, n, k, 'closed', 5),
    openPairs: curve === 'open' ? pairs(m, n, k, 'open', 5) : null,
    openSymmetry:
      curve === 'open' ? symmetryGap(m, k, Math.min(k - 1, n - 1 - k, SYMMETRY_REACH)) : null,
    R: closedR(6),
  };
}
