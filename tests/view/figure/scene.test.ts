import { zoomIdentity } from 'd3-zoom';
import { describe, expect, it } from 'vitest';
import { buildModel, shiftKnot } from '../../../src/model/model.ts';
import { presetState, presets } from '../../../src/model/presets.ts';
import {
  bounds,
  FIT_PAD,
  fitExtent,
  ROOM_SHARE,
  Scene,
  typicalMove,
} from '../../../src/view/figure/scene.ts';

describe('scene', () => {
  const model = buildModel(presetState('fig3')!);

  it('is away from content only when none of it shows', () => {
    const scene = new Scene();
    scene.resize(600);
    scene.fit(model);
    expect(scene.isAway(model)).toBe(false);
    const far = buildModel({
      ...presetState('fig3')!,
      knots: presetState('fig3')!.knots.map((v) => v + 1e4),
    });
    expect(scene.isAway(far)).toBe(true);
    // Panned so that only a sliver of the fitted curve shows: not away.
    scene.zoomTo(zoomIdentity.translate(-(scene.sx(bounds(model)[1]) - 10), 0));
    expect(scene.isAway(model)).toBe(false);
  });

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

  it('fits equal units, y up, inside the padded frame', () => {
    const scene = new Scene();
    scene.resize(720);
    expect(scene.needsFit()).toBe(true);
    scene.fit(model);
    const s = scene.sx(1) - scene.sx(0);
    expect(s).toBeGreaterThan(0);
    expect(scene.sy(1) - scene.sy(0)).toBeCloseTo(-s, 9);
    const [x0, x1, y0, y1] = bounds(model);
    expect(scene.sx(x0)).toBeGreaterThanOrEqual(FIT_PAD - 1e-9);
    expect(scene.sx(x1)).toBeLessThanOrEqual(720 - FIT_PAD + 1e-9);
    expect(scene.sy(y1)).toBeGreaterThanOrEqual(FIT_PAD - 1e-9);
    expect(scene.sy(y0)).toBeLessThanOrEqual(scene.height - FIT_PAD + 1e-9);
    expect(scene.height).toBeGreaterThanOrEqual(240);
    expect(scene.needsFit()).toBe(false);
  });

  it('keeps the view after any move, even one that leaves the frame; refits only when invalidated', () => {
    const scene = new Scene();
    scene.resize(720);
    scene.fit(model);
    const [sx, sy, version] = [scene.sx, scene.sy, scene.version];
    // A move far out of the frame (the old scene refitted here, and the knot left the pointer).
    const far = buildModel({ ...presetState('fig3')!, k: 3, d: [0, 1e4] });
    expect(scene.needsFit()).toBe(false);
    expect([scene.sx, scene.sy, scene.version]).toEqual([sx, sy, version]);
    scene.invalidate();
    expect(scene.needsFit()).toBe(true);
    scene.fit(far);
    expect(scene.version).toBe(version + 1);
    expect(scene.sy(bounds(far)[3])).toBeGreaterThanOrEqual(FIT_PAD - 1e-9);
  });

  it('every Example-menu preset is fitted with its move (after-control points) inside the frame', () => {
    for (const p of presets.filter((p) => !p.stress)) {
      const m = buildModel(presetState(p.id)!);
      for (const width of [350, 720, 1200]) {
        const scene = new Scene();
        scene.resize(width);
        scene.fit(m);
        for (const a of [m.controlAfter, m.controlBefore, m.knotsAfter])
          for (let i = 0; i < a.length; i += 2) {
            const [x, y] = [scene.sx(a[i]!), scene.sy(a[i + 1]!)];
            expect(x, `${p.id} @${width}`).toBeGreaterThanOrEqual(FIT_PAD - 1e-6);
            expect(x, `${p.id} @${width}`).toBeLessThanOrEqual(scene.width - FIT_PAD + 1e-6);
            expect(y, `${p.id} @${width}`).toBeGreaterThanOrEqual(FIT_PAD - 1e-6);
            expect(y, `${p.id} @${width}`).toBeLessThanOrEqual(scene.height - FIT_PAD + 1e-6);
          }
      }
    }
  });

  it('zooms by a transform about its point: rescaled scales, a new version; a fit undoes it', () => {
    const scene = new Scene();
    scene.resize(720);
    scene.fit(model);
    const fitted = [scene.sx.invert(100), scene.sy.invert(80)];
    const s0 = scene.sx(1) - scene.sx(0);
    const v = scene.version;
    // Zoom ×3 about the px point (100, 80), as d3-zoom's wheel does.
    scene.zoomTo(zoomIdentity.translate(100, 80).scale(3).translate(-100, -80));
    expect(scene.version).toBe(v + 1);
    expect(scene.sx(1) - scene.sx(0)).toBeCloseTo(3 * s0, 9);
    expect(scene.sx(fitted[0]!)).toBeCloseTo(100, 9);
    expect(scene.sy(fitted[1]!)).toBeCloseTo(80, 9);
    scene.invalidate();
    scene.fit(model);
    expect(scene.transform).toEqual(zoomIdentity);
    expect(scene.sx(1) - scene.sx(0)).toBeCloseTo(s0, 9);
  });

  it('a resize keeps the model point at the centre and the zoom relative to the fit', () => {
    const scene = new Scene();
    scene.resize(720);
    scene.fit(model);
    const s0 = scene.sx(1) - scene.sx(0);
    scene.zoomTo(zoomIdentity.translate(-200, -50).scale(2));
    const centre = [scene.sx.invert(360), scene.sy.invert(scene.height / 2)];
    const zoomed = (scene.sx(1) - scene.sx(0)) / s0;
    scene.resize(360);
    const refit = new Scene();
    refit.resize(360);
    refit.fit(model);
    const s1 = refit.sx(1) - refit.sx(0);
    expect((scene.sx(1) - scene.sx(0)) / s1).toBeCloseTo(zoomed, 9);
    expect(scene.sx(centre[0]!)).toBeCloseTo(180, 9);
    expect(scene.sy(centre[1]!)).toBeCloseTo(scene.height / 2, 9);
    expect(scene.height).toBe(refit.height);
    // Unzoomed, a resize is the fit at the new width.
    const plain = new Scene();
    plain.resize(720);
    plain.fit(model);
    plain.resize(360);
    expect(plain.sx(10)).toBeCloseTo(refit.sx(10), 9);
    expect(plain.sy(10)).toBeCloseTo(refit.sy(10), 9);
  });

  it('a snapshot restores the same scales after a fit (an export draws the fitted view)', () => {
    const scene = new Scene();
    scene.resize(720);
    scene.fit(model);
    scene.zoomTo(zoomIdentity.translate(30, -20).scale(1.7));
    const [a, b] = [scene.sx(12), scene.sy(34)];
    const snap = scene.snapshot();
    scene.fit(buildModel({ ...presetState('fig3')!, k: 3, d: [0, 40] }));
    scene.restore(snap);
    expect(scene.sx(12)).toBeCloseTo(a, 9);
    expect(scene.sy(34)).toBeCloseTo(b, 9);
    expect(scene.needsFit()).toBe(false);
  });

  it('never goes below 240 px wide', () => {
    const scene = new Scene();
    scene.resize(100);
    expect(scene.width).toBe(240);
  });

  it('fits with room above and below for a further move: √3 × the mean knot spacing, capped (issue 25)', () => {
    const fig2 = buildModel(presetState('fig2')!);
    // Fig. 2: knots 8 apart in x on a sine: the mean spacing of its 11 knots.
    const k = fig2.knotsBefore;
    let sum = 0;
    for (let j = 1; j < 11; j++)
      sum += Math.hypot(k[2 * j]! - k[2 * j - 2]!, k[2 * j + 1]! - k[2 * j - 1]!);
    expect(typicalMove(fig2)).toBeCloseTo(sum / 10, 12);
    const [x0, x1, y0, y1] = bounds(fig2);
    // √3 × the spacing (14.7), at most ROOM_SHARE of the larger side (80 wide: 12).
    const room = Math.min(Math.sqrt(3) * (sum / 10), ROOM_SHARE * (x1 - x0));
    expect(room).toBeGreaterThan(10);
    expect(fitExtent(fig2)).toEqual([x0, x1, y0 - room, y1 + room]);
    // The room costs height, not scale: Fig. 2 at 360 px has the px per unit it had without it.
    const scene = new Scene();
    scene.resize(360);
    scene.fit(fig2);
    const s = scene.sx(1) - scene.sx(0);
    expect(Math.abs(s / ((360 - 2 * FIT_PAD) / (x1 - x0)) - 1)).toBeLessThan(0.005);
    // …and the room shows: above the content's top and below its bottom, room × s px each.
    expect(scene.sy(y1)).toBeGreaterThanOrEqual(FIT_PAD + room * s - 1);
    expect(scene.height - scene.sy(y0)).toBeGreaterThanOrEqual(FIT_PAD + room * s - 1);
    // Two knots: the room is at most ROOM_SHARE of the content's larger side.
    const two = buildModel({
      curve: 'open',
      knots: Float64Array.from([0, 0, 100, 0]),
      k: null,
      d: [0, 0],
    });
    const [a0, a1, a2] = bounds(two);
    expect(fitExtent(two)[2]).toBeCloseTo(a2 - ROOM_SHARE * (a1 - a0), 9);
  });

  it('after a fit, a further move of any knot by room / √3, up or down, keeps every control point in view', () => {
    for (const id of ['fig2', 'fig3', 'zigzag', 'letter-s', 'circle']) {
      const state = presetState(id)!;
      const base = buildModel(state);
      // The room's move: a typical move (the mean spacing) unless the room is capped.
      const t = (bounds(base)[2] - fitExtent(base)[2]) / Math.sqrt(3);
      expect(t).toBeGreaterThan(0);
      expect(t).toBeLessThanOrEqual(typicalMove(base) * (1 + 1e-12));
      for (const width of [360, 720]) {
        const scene = new Scene();
        scene.resize(width);
        scene.fit(base);
        // The room costs height: where the figure reaches its 640 px it gets what fits (a phone's
        // width never does here), and a point beyond it gets an edge marker instead.
        if (width === 360) expect(scene.height, id).toBeLessThan(640);
        if (scene.height >= 640) continue;
        const first = base.first;
        const count = base.knotsBefore.length / 2;
        for (let j = 0; j < count; j++)
          for (const [ux, uy] of [
            [0, 1],
            [0, -1],
          ] as const) {
            // The preset's move kept as "before", then knot j moved a typical move.
            const after = buildModel({
              ...state,
              knots: base.knotsAfter.slice(),
              k: j + first,
              d: [0, 0],
            });
            shiftKnot(after, t * ux, t * uy);
            const q = after.controlAfter;
            for (let i = 0; i < q.length; i += 2) {
              const [x, y] = [scene.sx(q[i]!), scene.sy(q[i + 1]!)];
              const where = `${id} @${width}, P${j + first} by (${ux}, ${uy}) t: Q${i / 2} at (${x.toFixed(1)}, ${y.toFixed(1)})`;
              expect(x >= 0 && x <= scene.width && y >= 0 && y <= scene.height, where).toBe(true);
            }
          }
      }
    }
  });
});
