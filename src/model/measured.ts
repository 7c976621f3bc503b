import {
  differencesFromMultipliers,
  maxAbsCubic,
  powerCoefficients,
  segmentControlIndices,
} from '../spline/index.ts';
import { hasMove, type Model } from './model.ts';

// The values measured from the figure's own before and after control points, as a student would
// measure them: the oracle that the exact multipliers and differences are checked against on screen.

/**
 * The measured multiplier of control point i: the signed ratio ΔQ_i·ΔP_k / |ΔP_k|² from the
 * figure's before and after control points; null with no move or a zero move.
 */
export function measuredMultiplier(model: Model, i: number): number | null {
  const [dx, dy] = model.d;
  const d2 = dx * dx + dy * dy;
  // |ΔP|² underflows to 0 for a move below ~1e-154, which hasMove still counts as one.
  if (!hasMove(model) || d2 === 0) return null;
  const qx = model.controlAfter[2 * i]! - model.controlBefore[2 * i]!;
  const qy = model.controlAfter[2 * i + 1]! - model.controlBefore[2 * i + 1]!;
  return (qx * dx + qy * dy) / d2;
}

/**
 * Measured multipliers for every control point (O(n)), or only for the indices `only` (NaN
 * elsewhere: what a drag frame's plot shows); null with no or a zero move.
 */
export function measuredMultipliers(model: Model, only?: readonly number[]): Float64Array | null {
  if (!hasMove(model)) return null;
  if (only) {
    const out = new Float64Array(model.n + 1).fill(Number.NaN);
    for (const i of only) out[i] = measuredMultiplier(model, i)!;
    return out;
  }
  const out = new Float64Array(model.n + 1);
  for (let i = 0; i <= model.n; i++) out[i] = measuredMultiplier(model, i)!;
  return out;
}

/**
 * Measured D_i from the figure: the max of |Σ x_j(t) μ_j| with the measured μ (segment array
 * index j); with `only` (paper segment indices), just those, NaN elsewhere.
 */
export function measuredDifferences(model: Model, only?: readonly number[]): Float64Array | null {
  if (!only) {
    const mu = measuredMultipliers(model);
    return mu && differencesFromMultipliers(mu, model.curve);
  }
  if (!hasMove(model)) return null;
  const out = new Float64Array(model.exact?.D.length ?? 0).fill(Number.NaN);
  for (const i of only) out[i - model.first] = measuredDifference(model, i - model.first)!;
  return out;
}

/** Measured D of one segment (array index j) from the figure's control points; null with no move. */
export function measuredDifference(model: Model, j: number): number | null {
  if (!hasMove(model)) return null;
  const count = model.n + 1;
  const i = j + model.first;
  const mu = segmentControlIndices(count, model.curve, i).map((c) => measuredMultiplier(model, c)!);
  const [c0, c1, c2, c3] = powerCoefficients(mu[0]!, mu[1]!, mu[2]!, mu[3]!);
  return maxAbsCubic(c0, c1, c2, c3);
}

/**
 * How far rounding can move a measured m or D: both Q and Q′ carry a few units in the last place
 * of the figure's coordinates, and the projection divides by |ΔP|, so the noise is about
 * ε max|coordinate| / |ΔP| (2e−7 at |ΔP| = 1e−6 with coordinates near 1e3). The factor 4 covers
 * the solve: over random curves the worst seen is 1.7. Null with no move.
 */
export function measuredNoise(model: Model): number | null {
  if (!hasMove(model)) return null;
  const dist = Math.hypot(model.d[0], model.d[1]);
  // The after-figure lies within max|m| |ΔP| < 2|ΔP| of the before one (m_k < √3).
  return (4 * Number.EPSILON * (beforeScale(model) + 2 * dist)) / dist;
}

/** The largest coordinate of the before-figure, per buffer: fixed during a gesture, so cached. */
const scales = new WeakMap<Float64Array, number>();
function beforeScale(model: Model): number {
  let s = scales.get(model.controlBefore);
  if (s === undefined) {
    s = 0;
    for (const a of [model.knotsBefore, model.controlBefore])
      for (let i = 0; i < a.length; i++) s = Math.max(s, Math.abs(a[i]!));
    scales.set(model.controlBefore, s);
  }
  return s;
}

/** The exact columns' decimals: a measured value never shows more. */
export const MEASURED_DECIMALS = 6;

/**
 * How many decimals of a measured value are significant: the most (up to MEASURED_DECIMALS) for
 * which the noise is at most half the last digit, so what is shown agrees with the exact value to
 * within one unit of that digit; −1 when not even the units are; null with no move.
 */
export function measuredDecimals(model: Model): number | null {
  const noise = measuredNoise(model);
  if (noise === null) return null;
  const d = Math.floor(Math.log10(0.5 / noise));
  return d < 0 ? -1 : Math.min(MEASURED_DECIMALS, d);
}
