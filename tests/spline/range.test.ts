import { describe, expect, it } from 'vitest';
import { controlFromKnots, moveKnot } from '../../src/spline/index.ts';
import { maxAbs, randomKnots, residual, rng } from '../helpers.ts';

describe('numerical range', () => {
  for (const curve of ['open', 'closed'] as const) {
    for (const scale of [1e-150, 1, 1e150]) {
      it(`keeps ‖AQ − 6P‖ ≤ 1e-13 ‖P‖ for a million knots of magnitude ${scale} (${curve})`, () => {
        const p = randomKnots(1_000_000, rng(41), scale);
        const q = controlFromKnots(p, curve);
        expect(q.every(Number.isFinite)).toBe(true);
        expect(residual(p, q, curve) / maxAbs(p)).toBeLessThanOrEqual(1e-13);
      });
    }
  }

  for (const curve of ['open', 'closed'] as const) {
    it(`moveKnot stays equal to a full re-solve after 10,000 random moves in a row (${curve})`, () => {
      const random = rng(42);
      const count = 300;
      const p = randomKnots(count, random, 100);
      const q = controlFromKnots(p, curve);
      for (let s = 0; s < 10_000; s++) {
        const j = Math.floor(random() * count);
        const dx = (random() - 0.5) * 10;
        const dy = (random() - 0.5) * 10;
        p[2 * j] = p[2 * j]! + dx;
        p[2 * j + 1] = p[2 * j + 1]! + dy;
        moveKnot(q, curve, curve === 'open' ? j + 1 : j, dx, dy);
      }
      // Each update adds one rounding per coordinate; 10,000 of them stay far below 1e-12.
      const full = controlFromKnots(p, curve);
      let worst = 0;
      for (let i = 0; i < q.length; i++) worst = Math.max(worst, Math.abs(q[i]! - full[i]!));
      expect(worst / maxAbs(full)).toBeLessThanOrEqual(1e-12);
    });
  }
});
