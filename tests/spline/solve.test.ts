import { describe, expect, it } from 'vitest';
import { controlFromKnots, knotsFromControl, minKnots } from '../../src/spline/index.ts';
import { denseControl, expectClose, maxAbs, randomKnots, residual, rng } from '../helpers.ts';

describe('controlFromKnots', () => {
  for (const curve of ['open', 'closed'] as const) {
    it(`matches a dense Gaussian elimination for every size up to n = 40 (${curve})`, () => {
      const random = rng(curve === 'open' ? 1 : 2);
      for (let count = minKnots(curve); count <= 41; count++) {
        const p = randomKnots(count, random, 100);
        const q = controlFromKnots(p, curve);
        expect(q.length).toBe(curve === 'open' ? 2 * (count + 2) : 2 * count);
        expectClose(q, denseControl(p, curve), 1e-12 * maxAbs(p));
        expect(residual(p, q, curve)).toBeLessThanOrEqual(1e-14 * maxAbs(p));
      }
    });

    it(`has residual ‖AQ − 6P‖ ≤ 1e-14 ‖P‖ on long curves (${curve})`, () => {
      const random = rng(3);
      for (const count of [100, 1000, 100_000]) {
        const p = randomKnots(count, random, 1e3);
        expect(
          residual(p, controlFromKnots(p, curve), curve) / (6 * maxAbs(p)),
        ).toBeLessThanOrEqual(1e-14);
      }
    });

    it(`inverts the forward transform (${curve})`, () => {
      const random = rng(4);
      for (const count of [3, 4, 7, 50, 129]) {
        const p = randomKnots(count, random);
        expectClose(knotsFromControl(controlFromKnots(p, curve), curve), p, 1e-14);
      }
    });

    it(`writes into a caller-supplied buffer without allocating a result (${curve})`, () => {
      const p = randomKnots(10, rng(5));
      const out = new Float64Array(curve === 'open' ? 24 : 20);
      expect(controlFromKnots(p, curve, out)).toBe(out);
      expect(() => controlFromKnots(p, curve, new Float64Array(3))).toThrow(RangeError);
    });
  }

  it('keeps the end conditions Q_0 = Q_1 and Q_n = Q_{n−1} of the open curve', () => {
    const q = controlFromKnots(randomKnots(9, rng(6)), 'open');
    const n = q.length / 2 - 1;
    expect([q[0], q[1]]).toEqual([q[2], q[3]]);
    expect([q[2 * n], q[2 * n + 1]]).toEqual([q[2 * n - 2], q[2 * n - 1]]);
  });

  it('accepts plain number arrays as well as Float64Array', () => {
    expect(Array.from(controlFromKnots([0, 0, 6, 0, 6, 6], 'closed'))).toEqual(
      Array.from(controlFromKnots(new Float64Array([0, 0, 6, 0, 6, 6]), 'closed')),
    );
  });
});
