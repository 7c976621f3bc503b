import { describe, expect, it } from 'vitest';
import { MAGNIFY_FACTORS, magnify, magnifyMove, pointFactor } from '../../src/model/magnify.ts';
import { buildModel } from '../../src/model/model.ts';
import { presetState } from '../../src/model/presets.ts';
import { evaluate } from '../../src/spline/index.ts';
import { expectClose } from '../helpers.ts';
import { denseMultipliers } from '../spline/dense.ts';

describe('magnify', () => {
  const model = buildModel(presetState('fig2')!);
  const { controlBefore: before, controlAfter: after } = model;

  it('is before + M·(after − before) of the model, and Q_before + M·m·ΔP of a dense solve', () => {
    const m = denseMultipliers(12, 6, 'paper')!;
    for (const M of MAGNIFY_FACTORS) {
      const q = magnify(before, after, M);
      const expected = Array.from(before, (b, c) => b + M * m[c >> 1]! * model.d[c & 1]!);
      expectClose(q, expected, 1e-9 * M);
    }
    // ×1 is the true after-curve.
    expectClose(magnify(before, after, 1), after, 1e-12);
  });

  it('the magnified curve is the before-curve plus M times the change of the curve', () => {
    const q = magnify(before, after, 10);
    for (let s = 1; s <= 10; s++)
      for (const t of [0, 0.3, 0.5, 1]) {
        const [a, b, c] = [
          evaluate(before, 'open', s, t),
          evaluate(after, 'open', s, t),
          evaluate(q, 'open', s, t),
        ];
        expect(c.x).toBeCloseTo(a.x + 10 * (b.x - a.x), 9);
        expect(c.y).toBeCloseTo(a.y + 10 * (b.y - a.y), 9);
      }
  });

  it('with indices, writes those control points only', () => {
    const out = new Float64Array(before.length).fill(Number.NaN);
    magnify(before, after, 100, out, [5, 6]);
    const full = magnify(before, after, 100);
    expect([out[10], out[11], out[12], out[13]]).toEqual([full[10], full[11], full[12], full[13]]);
    expect(out.filter((v) => !Number.isNaN(v))).toHaveLength(4);
  });

  it('refuses arrays of different lengths', () => {
    expect(() => magnify(before, after.subarray(2), 10)).toThrow(RangeError);
  });
});

describe('magnifyMove: the change beyond k ± 1, clamped (issue 25, item 7)', () => {
  const dist = (q: Float64Array, b: Float64Array, i: number) =>
    Math.hypot(q[2 * i]! - b[2 * i]!, q[2 * i + 1]! - b[2 * i + 1]!);

  for (const [preset, k] of [
    ['fig2', 6],
    ['fig2', 2],
    ['fig3', 6],
    ['fig3', 0],
  ] as const)
    it(`${preset}, k = ${k}: Q_{k−1…k+1} true; beyond, before + M·ΔQ unless that goes past |ΔQ_k|`, () => {
      const s = presetState(preset)!;
      const model = buildModel({ ...s, k, d: [3, -4] });
      const { controlBefore: b, controlAfter: a, n } = model;
      const total = n + 1;
      const largest = Math.max(...Array.from({ length: total }, (_, i) => dist(a, b, i)));
      for (const M of [10, 100]) {
        const q = magnifyMove(model, M);
        let clamped = 0;
        let free = 0;
        for (let i = 0; i < total; i++) {
          const gap =
            s.curve === 'closed'
              ? Math.min(Math.abs(i - k), total - Math.abs(i - k))
              : Math.abs(Math.min(Math.max(i, 1), n - 1) - k);
          const truth = dist(a, b, i);
          if (gap <= 1) {
            expect([q[2 * i], q[2 * i + 1]], `Q${i} true`).toEqual([a[2 * i], a[2 * i + 1]]);
          } else if (M * truth <= largest) {
            free++;
            for (const c of [2 * i, 2 * i + 1])
              expect(q[c]!).toBeCloseTo(b[c]! + M * (a[c]! - b[c]!), 9);
          } else {
            clamped++;
            // As far as the farthest true move, in the true direction.
            expect(dist(q, b, i)).toBeCloseTo(largest, 9);
            const dot =
              (q[2 * i]! - b[2 * i]!) * (a[2 * i]! - b[2 * i]!) +
              (q[2 * i + 1]! - b[2 * i + 1]!) * (a[2 * i + 1]! - b[2 * i + 1]!);
            expect(dot).toBeGreaterThan(0);
          }
          // Never less than the true change, never more than M times it.
          expect(dist(q, b, i)).toBeGreaterThanOrEqual(truth * (1 - 1e-12));
          expect(dist(q, b, i)).toBeLessThanOrEqual(M * truth * (1 + 1e-12) + 1e-12);
        }
        expect(free).toBeGreaterThan(0);
        if (M === 100) expect(clamped).toBeGreaterThan(0); // Q_{k±2}'s 12 % ×100 is 12 |ΔP|
      }
    });

  it('the magnified curve passes through the moved knot; an open end copy stays on its twin', () => {
    const model = buildModel({ ...presetState('fig2')!, k: 3 });
    const q = magnifyMove(model, 100);
    // P_k = (Q_{k−1} + 4 Q_k + Q_{k+1}) / 6: segment k at t = 0.
    const p = evaluate(q, 'open', 3, 0);
    expect(p.x).toBeCloseTo(model.knotsAfter[2 * 2]!, 9);
    expect(p.y).toBeCloseTo(model.knotsAfter[2 * 2 + 1]!, 9);
    // Q_0 = Q_1 (the paper's ends), also magnified.
    expect([q[0], q[1]]).toEqual([q[2], q[3]]);
    const n = model.n;
    expect([q[2 * n], q[2 * n + 1]]).toEqual([q[2 * n - 2], q[2 * n - 1]]);
  });

  it('×1, no move or no k: the true after-curve', () => {
    const model = buildModel(presetState('fig2')!);
    expect(Array.from(magnifyMove(model, 1))).toEqual(Array.from(model.controlAfter));
    expect(pointFactor({ ...model, k: null }, 100, 9)).toBe(1);
  });
});
