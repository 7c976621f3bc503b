import type { Curve } from '../spline/index.ts';

/**
 * The page's whole state, as in the URL hash: the knots before the move (paper order: open
 * P_1…P_{n−1}, closed P_0…P_n, model units, y up) and the move in progress, one knot k by d.
 */
export interface AppState {
  curve: Curve;
  /** Knots before the move, interleaved [x, y, …]. */
  knots: Float64Array;
  /** The moved knot (paper index), or null when no move is in progress. */
  k: number | null;
  /** The move ΔP_k in model units ([0, 0] when none). */
  d: [number, number];
}

/** A deep copy, so history snapshots never share buffers with the live state. */
export function cloneState(s: AppState): AppState {
  return { curve: s.curve, knots: s.knots.slice(), k: s.k, d: [s.d[0], s.d[1]] };
}

/** True when two states describe the same figure. */
export function sameState(a: AppState, b: AppState): boolean {
  if (a.curve !== b.curve || a.k !== b.k || a.d[0] !== b.d[0] || a.d[1] !== b.d[1]) return false;
  if (a.knots.length !== b.knots.length) return false;
  for (let i = 0; i < a.knots.length; i++) if (a.knots[i] !== b.knots[i]) return false;
  return true;
}

/** Array index of knot P_k in a knots array (open curves start at P_1). */
export function knotSlot(curve: Curve, k: number): number {
  return curve === 'open' ? k - 1 : k;
}

/** The knots after the move: `knots` with `d` added to knot k. */
export function knotsAfter(s: AppState, out?: Float64Array): Float64Array {
  const a = out ?? new Float64Array(s.knots.length);
  a.set(s.knots);
  if (s.k !== null) {
    const j = knotSlot(s.curve, s.k);
    a[2 * j] = a[2 * j]! + s.d[0];
    a[2 * j + 1] = a[2 * j + 1]! + s.d[1];
  }
  return a;
}
