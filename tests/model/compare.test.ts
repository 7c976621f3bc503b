import { describe, expect, it } from 'vitest';
import { catmullRomD, compareFacts } from '../../src/model/compare.ts';
import { buildModel } from '../../src/model/model.ts';
import { presetState } from '../../src/model/presets.ts';
import { catmullRomDifferences, controlFromKnots, evaluate } from '../../src/spline/index.ts';
import { exact } from '../spline/tables.ts';

describe('compareFacts', () => {
  it('fig2: Catmull–Rom changes 4 segments (1, 1, 2/27, 2/27), the B-spline all 10, the third away by Table 2’s 0.036640', () => {
    const model = buildModel(presetState('fig2')!);
    const f = compareFacts(model)!;
    expect(f.crChanged.map((c) => c.i)).toEqual([4, 5, 6, 7]);
    expect(f.crChanged.map((c) => c.d)).toEqual([...catmullRomD(model)!].filter((d) => d > 0));
    expect(f.crChanged[1]!.d).toBe(1);
    expect(f.crChanged[0]!.d).toBeCloseTo(2 / 27, 15);
    expect([f.segments, f.bChanged]).toEqual([10, 10]);
    // Segments k − 3 = 3 and k + 2 = 8: exact Table 2(a) D_3 = D_8 = 0.036640.
    expect(f.third!.d).toBeCloseTo(exact.dOpen[2]!, 6);
    expect([3, 8]).toContain(f.third!.i);
  });

  for (const id of ['fig2', 'fig3', 'letter-d']) {
    it(`${id}: the largest second-derivative jump is Catmull–Rom's closed form's, the B-spline's is rounding`, () => {
      const model = buildModel(presetState(id)!);
      const f = compareFacts(model)!;
      const p = model.knotsAfter;
      const c = p.length / 2;
      const open = model.curve === 'open';
      // d3's open ends: phantom P_0 = P_2 (slot −1 is slot 1), P_n = P_{n−2}.
      const at = (j: number, x: number) =>
        p[2 * (open ? (j < 0 ? 1 : j >= c ? c - 2 : j) : ((j % c) + c) % c) + x]!;
      let best = 0;
      let where = -1;
      for (let j = open ? 1 : 0; j < (open ? c - 1 : c); j++) {
        const v = Math.hypot(
          ...[0, 1].map((x) => at(j - 2, x) - 2 * at(j - 1, x) + 2 * at(j + 1, x) - at(j + 2, x)),
        );
        if (v > best) [best, where] = [v, j + model.first];
      }
      expect(f.crJump.jump).toBeCloseTo(best, 9);
      expect(f.crJump.k).toBe(where);
      // The B-spline at the same knot, by evaluate() on a fresh solve: C², so no jump.
      const q = controlFromKnots(p, model.curve);
      const s = where - model.first; // segment starting at knot `where` (array index)
      const segs = model.exact!.D.length;
      const a = evaluate(q, model.curve, ((s + segs) % segs) + model.first, 0);
      const b = evaluate(q, model.curve, ((s - 1 + segs) % segs) + model.first, 1);
      expect(Math.hypot(a.ddx - b.ddx, a.ddy - b.ddy)).toBeLessThan(1e-9 * best);
      expect(f.bJump).toBeLessThan(1e-9 * best);
      expect(f.bJump).toBeGreaterThanOrEqual(0);
    });
  }

  it('is null with no moved knot, and catmullRomD is computed once per move', () => {
    const model = buildModel({ ...presetState('fig2')!, k: null, d: [0, 0] });
    expect(compareFacts(model)).toBeNull();
    const moved = buildModel(presetState('fig3')!);
    expect(catmullRomD(moved)).toBe(catmullRomD(moved));
    expect([...catmullRomD(moved)!]).toEqual([...catmullRomDifferences(12, 6, 'closed')]);
  });
});
