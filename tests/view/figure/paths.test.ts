import { curveLinear } from 'd3-shape';
import { describe, expect, it } from 'vitest';
import { buildModel } from '../../../src/model/model.ts';
import { presetState } from '../../../src/model/presets.ts';
import { evaluate, segmentCount } from '../../../src/spline/index.ts';
import { controlPath, wholePath } from '../../../src/view/figure/paths.ts';
import { Scene } from '../../../src/view/figure/scene.ts';

/** The anchor points of a d3 path (its M point and each C's end point), in px. */
function anchors(d: string): [number, number][] {
  const out: [number, number][] = [];
  for (const [, cmd, args] of d.matchAll(/([MC])([^MCZ]*)/g)) {
    const v = args!.split(',').map(Number);
    const at = cmd === 'M' ? 0 : 4;
    out.push([v[at]!, v[at + 1]!]);
  }
  return out;
}

describe('paths', () => {
  for (const id of ['fig2', 'fig3'] as const) {
    it(`the drawn ${id} curve passes through every segment's ends, as evaluate() finds them`, () => {
      const model = buildModel(presetState(id)!);
      const scene = new Scene();
      scene.resize(720);
      scene.fit(model);
      const q = model.controlAfter;
      const drawn = anchors(wholePath(scene, q, model.curve, true));
      const segments = segmentCount(model.n, model.curve);
      expect(drawn).toHaveLength(segments + 1); // a closed curve returns to its start
      for (let s = 0; s < segments; s++) {
        for (const t of [0, 1]) {
          const p = evaluate(q, model.curve, s + model.first, t);
          const [x, y] = [scene.sx(p.x), scene.sy(p.y)];
          // d3-shape writes 3 decimals (line.digits): within a thousandth of a px.
          const near = drawn.some(([ax, ay]) => Math.hypot(ax - x, ay - y) < 1e-3);
          expect(near, `segment ${s + model.first} at t = ${t}`).toBe(true);
        }
      }
    });
  }

  it('the control polygon goes through the control points in order (closed: back to Q_0)', () => {
    const model = buildModel(presetState('fig3')!);
    const scene = new Scene();
    scene.fit(model);
    const q = model.controlAfter;
    const d = wholePath(scene, q, 'closed', false);
    expect(d.endsWith('Z')).toBe(true);
    expect(d.slice(0, -1)).toBe(
      controlPath(
        scene,
        q,
        Array.from({ length: q.length / 2 }, (_, i) => i),
        curveLinear,
      ),
    );
  });
});
