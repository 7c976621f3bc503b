import { describe, expect, it } from 'vitest';
import { MAGNIFY_FACTORS, magnify } from '../../src/model/magnify.ts';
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
