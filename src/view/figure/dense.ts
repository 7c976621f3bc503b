import type { Model } from '../../model/model.ts';
import { moveWindow } from '../../spline/index.ts';

/**
 * Up to this many knots every knot has its own handle and every control point its own marks, with
 * their test hooks. Above it the figure is dense: the knots and marks are drawn as a few paths,
 * and handles and hooked marks exist only for the knots that matter at the moment (see
 * `Knots.handled`) and for the control points of moveKnot's window around them (`hookedControls`).
 * 100 (the figure then holds at most about 750 elements, issue 23's bound of 1,000 at any n);
 * it was 2,000, and a 1,000-knot figure held 7,050 elements.
 */
export const DENSE = 100;

/** Does the model have more knots than DENSE? */
export function isDense(model: Model): boolean {
  return model.knotsAfter.length / 2 > DENSE;
}

/**
 * Control points i = c − WINDOW … c + WINDOW (cyclic on a closed curve, clamped on an open one):
 * the window moveKnot updates when knot c moves (`moveWindow`), as a list. Beyond it |mᵢ| < 1e-18.
 */
export function controlWindow(model: Model, c: number): number[] {
  const { from, count } = moveWindow(model.n, c, model.curve);
  const total = model.n + 1;
  return Array.from({ length: count }, (_, j) => (from + j) % total);
}

/**
 * The control points with their own marks and hooks: all of them up to DENSE knots; above it,
 * moveKnot's window around the moved knot (or the selected one, or the first) and the control
 * point of every handled knot. Sorted.
 */
export function hookedControls(model: Model, selected: number | null, handled: number[]): number[] {
  if (!isDense(model)) return Array.from({ length: model.n + 1 }, (_, i) => i);
  const set = new Set(controlWindow(model, model.k ?? selected ?? model.first));
  for (const k of handled) set.add(k);
  return [...set].sort((a, b) => a - b);
}
