import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { buildModel, type Model } from '../../../src/model/model.ts';
import { presetState } from '../../../src/model/presets.ts';
import { evaluate, segmentCount } from '../../../src/spline/index.ts';
import { nearestOnCurve, PICK_STEPS } from '../../../src/view/figure/curvePick.ts';
import { Scene } from '../../../src/view/figure/scene.ts';
import { TOUCH_RADIUS } from '../../../src/view/figure/touch.ts';

/** The model's scene, fitted 720 px wide as the page draws it. */
function fitted(model: Model): Scene {
  const scene = new Scene();
  scene.resize(720);
  scene.fit(model);
  return scene;
}

/** The oracle: evaluate() at every pick parameter of every segment, nearest first found. */
function byEvaluate(model: Model, scene: Scene, px: number, py: number) {
  let best = { d: Number.POSITIVE_INFINITY, segment: 0, t: 0 };
  for (let s = 0; s < segmentCount(model.n, model.curve); s++) {
    for (let step = 1; step < PICK_STEPS; step++) {
      const t = step / PICK_STEPS;
      const p = evaluate(model.controlAfter, model.curve, s + model.first, t);
      const d = Math.hypot(scene.sx(p.x) - px, scene.sy(p.y) - py);
      if (d < best.d) best = { d, segment: s + model.first, t };
    }
  }
  return best.d <= TOUCH_RADIUS ? { segment: best.segment, t: best.t } : null;
}

const SEED = Number(process.env.PROPERTY_SEED ?? 20261214);

describe(`the double-click pick (fast-check, seed ${SEED})`, () => {
  it('finds the segment and parameter of a point evaluate() puts on the curve', () => {
    const model = buildModel(presetState('fig2')!);
    const scene = fitted(model);
    const p = evaluate(model.controlAfter, 'open', 5, 0.35);
    // 1 px off the curve (samples lie about 2.5 px apart along it, with the fit's room).
    expect(nearestOnCurve(model, scene, scene.sx(p.x), scene.sy(p.y) + 1)).toEqual({
      segment: 5,
      t: 0.35,
    });
    // Beyond the 22 px touch radius of every sample: nothing.
    expect(nearestOnCurve(model, scene, -100, -100)).toBeNull();
  });

  it('agrees with evaluate() near and away from random open and closed curves', () => {
    const coord = fc.double({ min: -50, max: 50, noNaN: true });
    const offset = fc.double({ min: -30, max: 30, noNaN: true });
    fc.assert(
      fc.property(
        fc.boolean(),
        fc.array(fc.tuple(coord, coord), { minLength: 3, maxLength: 14 }),
        fc.nat(),
        fc.double({ min: 0, max: 1, noNaN: true }),
        offset,
        offset,
        (closed, points, at, t, ox, oy) => {
          const knots = Float64Array.from(points.flat(), (v) => v + 0); // + 0: no −0
          const model = buildModel({
            curve: closed ? 'closed' : 'open',
            knots,
            k: null,
            d: [0, 0],
          });
          const scene = fitted(model);
          // A point up to 30 px from the curve (some within the touch radius, some beyond).
          const segment = (at % segmentCount(model.n, model.curve)) + model.first;
          const p = evaluate(model.controlAfter, model.curve, segment, t);
          const [px, py] = [scene.sx(p.x) + ox, scene.sy(p.y) + oy];
          expect(nearestOnCurve(model, scene, px, py)).toEqual(byEvaluate(model, scene, px, py));
        },
      ),
      { seed: SEED, numRuns: 300 },
    );
  });
});
