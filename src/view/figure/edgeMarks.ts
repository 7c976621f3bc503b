import { hasMove, type Model } from '../../model/model.ts';
import type { Scene } from './scene.ts';

/**
 * The control points a marker can point to: Q_{k−2} … Q_{k+2} of the move, the ones that move
 * most (|mᵢ| ≥ 0.12 of ΔP). Beyond them a control point moves less than an eighth of the knot,
 * so it cannot leave the view before these do; and a move changes only moveKnot's window, so
 * no other control point can newly leave the view in a frame.
 */
export const MARK_REACH = 2;

/** At most this many markers: one per control point of the reach. */
export const MAX_MARKERS = 2 * MARK_REACH + 1;

/** A marker's tip stays this many px inside the figure's edge. */
const INSET = 12;

/** A marker at the edge: where its tip is (px) and the direction to the control point (unit). */
export interface EdgeMark {
  i: number;
  x: number;
  y: number;
  ux: number;
  uy: number;
}

/**
 * The markers for a move (pure): each control point of Q_{k−2} … Q_{k+2} (cyclic on a closed
 * curve; an open curve's end copies once) whose place after the move is outside the figure
 * (0…width × 0…height px): its tip at the point of the frame INSET px inside the edge nearest to
 * it, and the direction from there to the point. None while nothing moved. O(MAX_MARKERS).
 */
export function edgeMarks(model: Model, scene: Scene): EdgeMark[] {
  const k = model.k;
  if (k === null || !hasMove(model)) return [];
  const total = model.n + 1;
  const q = model.controlAfter;
  const { width: w, height: h } = scene;
  const out: EdgeMark[] = [];
  const seen = new Set<number>();
  for (let d = -MARK_REACH; d <= MARK_REACH; d++) {
    let i = k + d;
    if (model.curve === 'closed') i = ((i % total) + total) % total;
    else if (i < 0 || i >= total) continue;
    if (seen.has(i)) continue;
    seen.add(i);
    const [x, y] = [scene.sx(q[2 * i]!), scene.sy(q[2 * i + 1]!)];
    if (x >= 0 && x <= w && y >= 0 && y <= h) continue;
    const tx = Math.min(Math.max(x, INSET), w - INSET);
    const ty = Math.min(Math.max(y, INSET), h - INSET);
    const len = Math.hypot(x - tx, y - ty) || 1;
    out.push({ i, x: tx, y: ty, ux: (x - tx) / len, uy: (y - ty) / len });
  }
  return out;
}
