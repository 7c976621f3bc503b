import { describe, expect, it } from 'vitest';
import { buildModel } from '../../../src/model/model.ts';
import { presetState } from '../../../src/model/presets.ts';
import { bounds, Scene } from '../../../src/view/figure/scene.ts';

describe('scene', () => {
  const model = buildModel(presetState('fig3')!);

  it('bounds hold every knot and control point, before and after', () => {
    const [x0, x1, y0, y1] = bounds(model);
    for (const a of [model.knotsBefore, model.knotsAfter, model.controlBefore, model.controlAfter])
      for (let i = 0; i < a.length; i += 2) {
        expect(a[i]!).toBeGreaterThanOrEqual(x0);
        expect(a[i]!).toBeLessThanOrEqual(x1);
        expect(a[i + 1]!).toBeGreaterThanOrEqual(y0);
        expect(a[i + 1]!).toBeLessThanOrEqual(y1);
      }
  });

  it('fits equal units, y up, inside the padded frame; keeps them until the size or content asks', () => {
    const scene = new Scene();
    scene.resize(720);
    expect(scene.needsFit(model)).toBe(true);
    scene.fit(model);
    const s = scene.sx(1) - scene.sx(0);
    expect(s).toBeGreaterThan(0);
    expect(scene.sy(1) - scene.sy(0)).toBeCloseTo(-s, 9);
    const [x0, x1, y0, y1] = bounds(model);
    expect(scene.sx(x0)).toBeGreaterThanOrEqual(28 - 1e-9);
    expect(scene.sx(x1)).toBeLessThanOrEqual(720 - 28 + 1e-9);
    expect(scene.sy(y1)).toBeGreaterThanOrEqual(28 - 1e-9);
    expect(scene.sy(y0)).toBeLessThanOrEqual(scene.height - 28 + 1e-9);
    expect(scene.height).toBeGreaterThanOrEqual(240);
    expect(scene.needsFit(model)).toBe(false);
    // A move that leaves the frame asks for a refit; so does a new width.
    const far = buildModel({ ...presetState('fig3')!, k: 3, d: [0, 1e4] });
    expect(scene.needsFit(far)).toBe(true);
    scene.resize(500);
    expect(scene.needsFit(model)).toBe(true);
  });

  it('never goes below 240 px wide', () => {
    const scene = new Scene();
    scene.resize(100);
    expect(scene.width).toBe(240);
  });
});
