import { describe, expect, it } from 'vitest';
import { bsplineSecondJump, catmullRomD, compareFacts } from '../../src/model/compare.ts';
import { buildModel } from '../../src/model/model.ts';
import { presetState } from '../../src/model/presets.ts';
import { catmullRomDifferences, controlFromKnots, evaluate } from '../../src/spline/index.ts';
import { exact } from '../spline/tables.ts';

describe('compareFacts', () => {
  it('fig2: Catmull–Rom changes 4 segments (1, 1, 2/27, 2/27), the B-spline all 10, the third away by Table 2’s 0.036640', () => {
    const model = buildModel(presetState('fig2')!);
    const f = compareFacts(model)!;
    // Segments 4 … 7, largest first.
    const cr = catmullRomD(model)!;
    expect([...cr].flatMap((d, j) => (d > 0 ? [j + 1] : []))).toEqual([4, 5, 6, 7]);
    expect(f.crChanged).toEqual([cr[4], cr[5], cr[3], cr[6]]);
    expect(f.crChanged.slice(0, 2)).toEqual([1, 1]);
    expect(f.crChanged[2]).toBeCloseTo(2 / 27, 15);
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

  it('bsplineSecondJump: 0 within rounding at every knot of random curves, open and closed', () => {
    for (const curve of ['open', 'closed'] as const)
      for (let seed = 0; seed < 5; seed++) {
        const p = Float64Array.from(
          { length: 2 * (4 + 3 * seed) },
          (_, i) => Math.sin(7 * i + seed) * 50,
        );
        const q = controlFromKnots(p, curve);
        // The largest second derivative for scale: the jump is rounding against it.
        let scale = 0;
        const segs = curve === 'open' ? p.length / 2 - 1 : p.length / 2;
        for (let s = 0; s < segs; s++) {
          const e = evaluate(q, curve, s + (curve === 'open' ? 1 : 0), 0);
          scale = Math.max(scale, Math.hypot(e.ddx, e.ddy));
        }
        expect(scale).toBeGreaterThan(1);
        expect(bsplineSecondJump(q, curve)).toBeLessThan(1e-12 * scale);
      }
  });

  it('is null with no moved knot, and catmullRomD is computed once per move', () => {
    const model = buildModel({ ...presetState('fig2')!, k: null, d: [0, 0] });
    expect(compareFacts(model)).toBeNull();
    const moved = buildModel(presetState('fig3')!);
    expect(catmullRomD(moved)).toBe(catmullRomD(moved));
    expect([...catmullRomD(moved)!]).toEqual([...catmullRomDifferences(12, 6, 'closed')]);
  });
});
