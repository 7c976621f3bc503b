import { SQRT3 } from '../spline/constants.ts';
import type { Curve } from '../spline/index.ts';

// The rules behind the findings' words — "about", "nearly", "overshoots" — in one place, so the
// findings panel, the announcement and the plots say the same thing of the same curve.

/** The one tolerance of every "about" and "nearly" a finding says: within 2 % (relative). */
export const ABOUT = 0.02;

/** Is `x` about `target`: within ABOUT of it, relative to the target? */
export function about(x: number, target: number): boolean {
  return Math.abs(x / target - 1) <= ABOUT;
}

/**
 * How many knots from an open end the paper treats as an end case (k = 1, 2, 3 and their mirrors,
 * Sec. 3.1, eqs. (19)–(34)); the distance from the nearer end, Infinity for a closed curve.
 */
export function endDistance(curve: Curve, n: number, k: number): number {
  return curve === 'open' ? Math.min(k, n - k) : Number.POSITIVE_INFINITY;
}

/** The end cases: an open curve's knots 1, 2, 3 from either end. */
export const END_CASES = 3;

/**
 * Is m_k "about √3": not one of the paper's end cases (where it says 90/71, 120/71, 1.73 instead)
 * and within ABOUT of √3. The findings panel and the announcement both ask this, of the exact m_k.
 */
export function aboutSqrt3(curve: Curve, n: number, k: number, mk: number): boolean {
  return endDistance(curve, n, k) > END_CASES && about(mk, SQRT3);
}

/**
 * Half a unit in the sixth decimal, the most the page shows of a D_i (tables, plot notes): a D
 * above 1 by less reads 1.000000 everywhere, so calling it an overshoot would name something no
 * one can see. Open n = 12, k = 5 has D_4 = 1 + 5.1e−11 (real, invisible); k = 2 has 1 + 4.0e−4.
 */
export const OVERSHOOT = 5e-7;

/** Does a segment with difference `d` overshoot visibly: D ≥ 1 + OVERSHOOT? */
export function overshoots(d: number): boolean {
  return d >= 1 + OVERSHOOT;
}

/** The paper's "below about 4 %" three segments away (Sec. 4), as a bound on D. */
export const FOUR_PERCENT = 0.04;

/** How far a move is from symmetric about k: the largest gap of a pair m_{k−j}, m_{k+j}. */
export interface SymmetryGap {
  /** Pairs compared: j = 1 … reach (0: no knot has a partner across k). */
  reach: number;
  /** The largest |m_{k−j} − m_{k+j}|, and the j where it is (1 with no pairs). */
  asym: number;
  worst: number;
  /** That gap as a percentage of m_k. */
  asymPct: number;
  /** "Nearly symmetric": the gap is within ABOUT of m_k (the findings' rule; false with no pairs). */
  nearly: boolean;
}

/**
 * The symmetry rule of the findings panel, for any multipliers `at(i)` (wrapped by the caller on
 * a closed curve) and pairs j = 1 … reach: near an open end it fails (k = 2: m_1 = −0.340
 * against m_3 = −0.455), because Q_0 = Q_1 holds the near side back.
 */
export function symmetryGap(at: (i: number) => number, k: number, reach: number): SymmetryGap {
  let asym = 0;
  let worst = 1;
  for (let j = 1; j <= reach; j++) {
    const gap = Math.abs(at(k - j) - at(k + j));
    if (gap > asym) [asym, worst] = [gap, j];
  }
  const asymPct = (asym / at(k)) * 100;
  return { reach, asym, worst, asymPct, nearly: reach > 0 && asymPct <= ABOUT * 100 };
}
