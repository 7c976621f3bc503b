import type { Model } from '../../model/model.ts';
import { sampleCurve } from '../../spline/index.ts';
import type { Scene } from './scene.ts';
import { TOUCH_RADIUS } from './touch.ts';

/** Parameter steps per segment of the pick: t = 1/20 … 19/20 (t = 0 and 1 are knots already). */
export const PICK_STEPS = 20;

/**
 * The point of the after-curve nearest to (px, py) px, as its segment (paper index) and parameter
 * t, if it is within the touch radius: where a double click inserts a knot.
 */
export function nearestOnCurve(
  model: Model,
  scene: Scene,
  px: number,
  py: number,
): { segment: number; t: number } | null {
  // The spline's own sampler at t = j / PICK_STEPS; the view never re-evaluates a segment by hand.
  const points = sampleCurve(model.controlAfter, model.curve, PICK_STEPS);
  const segments = Math.floor(points.length / 2 / PICK_STEPS); // an open curve's end point is left out
  let best = { d: Number.POSITIVE_INFINITY, segment: 0, t: 0 };
  for (let s = 0; s < segments; s++) {
    for (let step = 1; step < PICK_STEPS; step++) {
      const p = s * PICK_STEPS + step;
      const d = Math.hypot(scene.sx(points[2 * p]!) - px, scene.sy(points[2 * p + 1]!) - py);
      if (d < best.d) best = { d, segment: s + model.first, t: step / PICK_STEPS };
    }
  }
  return best.d <= TOUCH_RADIUS ? { segment: best.segment, t: best.t } : null;
}
