import { WINDOW } from './constants.ts';
import { endMultiplier } from './ends.ts';
import { SplineError, showValue } from './errors.ts';
import {
  assertBuffer,
  assertCurve,
  assertCurveEnd,
  assertK,
  assertN,
  type Curve,
  type End,
  minKnots,
} from './indexing.ts';
import { closedAt, openCentre, openRatio } from './multipliers.ts';

/** Which control points a move changed: paper indices `(from + j) mod (n + 1)` for `j < count`. */
export interface MoveResult {
  /** First changed control point (paper index). */
  from: number;
  /** How many consecutive control points changed (wrapping around for a closed curve). */
  count: number;
}

/**
 * The exact incremental update when knot k moves by (dx, dy): adds `m_i (dx, dy)` to each control
 * point within WINDOW of k, **in place** in `control` (`Q_0 … Q_n`, as from `controlFromKnots`).
 * The multipliers come from their closed forms (see multipliers.ts; the open curve's end
 * reflections are in them), so the work is O(1) whatever n is; control points farther than WINDOW
 * would change by under 1e-18 |ΔP| and are left alone. The caller moves its own knot. `end` is
 * the open curve's end condition, as given to controlFromKnots.
 */
export function moveKnot(
  control: Float64Array,
  curve: Curve,
  k: number,
  dx: number,
  dy: number,
  end: End = 'paper',
): MoveResult {
  assertCurve(curve);
  assertCurveEnd(curve, end);
  assertBuffer(control, 'control', minKnots(curve, end) + (curve === 'open' ? 2 : 0));
  const count = control.length / 2;
  const n = count - 1;
  assertK(k, n, curve);
  if (typeof dx !== 'number' || !Number.isFinite(dx))
    throw new SplineError('dx', 'a finite number', showValue(dx));
  if (typeof dy !== 'number' || !Number.isFinite(dy))
    throw new SplineError('dy', 'a finite number', showValue(dy));
  const changed = moveWindow(n, k, curve, end);
  if (curve === 'open') {
    const mk = openCentre(n, k);
    for (let i = changed.from; i < changed.from + changed.count; i++) {
      const m = end === 'paper' ? mk * openRatio(n, k, i) : endMultiplier(n, k, i, end);
      control[2 * i] = control[2 * i]! + m * dx;
      control[2 * i + 1] = control[2 * i + 1]! + m * dy;
    }
    return changed;
  }
  for (let c = 0; c < changed.count; c++) {
    const i = (changed.from + c) % count;
    addClosed(control, count, i, (i - k + count) % count, dx, dy);
  }
  return changed;
}

/**
 * The control points a move of knot k changes (paper indices `(from + j) mod (n + 1)`, j < count):
 * those within WINDOW of k, clamped to 0…n on an open curve, cyclic on a closed one (all of them
 * when the curve has at most 2·WINDOW + 1). moveKnot updates exactly these. With natural or
 * not-a-knot ends a window that comes within 4 of an end reaches it: Q_0 and Q_1 follow from
 * Q_2 … Q_4 by the end rows, up to 4 times as far (so a window stopping at Q_1 would leave changes
 * near 5e-17 |ΔP| undone).
 */
export function moveWindow(n: number, k: number, curve: Curve, end: End = 'paper'): MoveResult {
  assertCurve(curve);
  assertCurveEnd(curve, end);
  if (end !== 'paper') assertN(n, curve, undefined, end);
  assertK(k, n, curve);
  if (end !== 'paper') {
    const from = k - WINDOW <= 4 ? 0 : k - WINDOW;
    const to = k + WINDOW >= n - 4 ? n : k + WINDOW;
    return indexRun(0, n, from, to, 'clamp');
  }
  return indexRun(0, n, k - WINDOW, k + WINDOW, curve === 'closed' ? 'wrap' : 'clamp');
}

/** How indexRun fits a run into its range: round a loop, moved inside at full length, or cut. */
export type RunFit = 'wrap' | 'slide' | 'clamp';

/**
 * The indices `from … to` fitted into `lo … hi`, the one computation of a window around an
 * index (moveWindow's, the tables', the plots', the influence matrix's): all of `lo … hi` when
 * the run is as long; else taken round the loop (`wrap`: a closed curve), moved back inside at
 * its full length (`slide`), or cut at the ends (`clamp`, possibly to nothing). The result is the
 * indices `lo + (from − lo + j) mod (hi − lo + 1)` for j < count.
 */
export function indexRun(
  lo: number,
  hi: number,
  from: number,
  to: number,
  fit: RunFit,
): MoveResult {
  const total = hi - lo + 1;
  const len = to - from + 1;
  if (fit === 'clamp') {
    const a = Math.max(lo, from);
    return { from: a, count: Math.max(0, Math.min(hi, to) - a + 1) };
  }
  if (total <= len) return { from: lo, count: total };
  if (fit === 'slide') return { from: Math.min(Math.max(from, lo), hi - len + 1), count: len };
  return { from: lo + ((((from - lo) % total) + total) % total), count: len };
}

/** The indices of a run from indexRun, in order (wrapping round `lo … hi`). */
export function runIndices(lo: number, hi: number, run: MoveResult): number[] {
  const total = hi - lo + 1;
  return Array.from({ length: run.count }, (_, j) => lo + ((run.from - lo + j) % total));
}

function addClosed(
  control: Float64Array,
  count: number,
  i: number,
  d: number,
  dx: number,
  dy: number,
): void {
  const m = closedAt(count, d);
  control[2 * i] = control[2 * i]! + m * dx;
  control[2 * i + 1] = control[2 * i + 1]! + m * dy;
}
