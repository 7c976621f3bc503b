import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  DEGREES,
  interpolate,
  knotParameters,
  SPACINGS,
  sampleSpline,
} from '../../src/spline/degrees.ts';
import { expectClose, randomKnots, rng } from '../helpers.ts';

describe('knotParameters', () => {
  it('are 0 … count − 1 when uniform and run from 0 to 1 by the chords otherwise', () => {
    const knots = [0, 0, 3, 4, 3, 0];
    const T = Math.sqrt(5) + 2 + Math.sqrt(3);
    expect([...knotParameters(knots, 'open', 'uniform')]).toEqual([0, 1, 2]);
    expect([...knotParameters(knots, 'open', 'chord')]).toEqual([0, 5 / 9, 1]);
    expectClose(
      knotParameters(knots, 'closed', 'centripetal'),
      // chords 5, 4 and the closing 3: steps √5, 2, √3
      [0, Math.sqrt(5) / T, (Math.sqrt(5) + 2) / T, 1],
      1e-15,
    );
  });

  it('make every curve move with its knots under a rotation, scaling and shift (seeded)', () => {
    const random = rng(270);
    fc.assert(
      fc.property(
        fc.constantFrom(...DEGREES),
        fc.constantFrom(...SPACINGS),
        fc.constantFrom('open' as const, 'closed' as const),
        fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }),
        fc.double({ min: 0.1, max: 10, noNaN: true }),
        (degree, spacing, curve, angle, scale) => {
          const knots = randomKnots(9, random, 5);
          const [c, s] = [scale * Math.cos(angle), scale * Math.sin(angle)];
          const moved = knots.map((_, i) =>
            i % 2 === 0
              ? c * knots[i]! - s * knots[i + 1]! + 3
              : s * knots[i - 1]! + c * knots[i]! - 1,
          );
          const a = sampleSpline(interpolate({ degree, curve, knots, spacing }), 31);
          const b = sampleSpline(interpolate({ degree, curve, knots: moved, spacing }), 31);
          const expected = a.map((_, i) =>
            i % 2 === 0 ? c * a[i]! - s * a[i + 1]! + 3 : s * a[i - 1]! + c * a[i]! - 1,
          );
          expectClose(b, expected, 1e-9 * scale * 20);
        },
      ),
      { seed: 27, numRuns: 80 },
    );
  });
});
