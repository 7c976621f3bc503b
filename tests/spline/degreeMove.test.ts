import { describe, expect, it } from 'vitest';
import {
  DEGREES,
  degreeWindow,
  interpolate,
  moveKnotDegree,
  multiplierDifferences,
  respline,
  sampleSpline,
  splineMultipliers,
} from '../../src/spline/degrees.ts';
import { nFromKnotCount, SplineError, segmentDifferences } from '../../src/spline/index.ts';
import { expectClose, randomKnots, rng } from '../helpers.ts';
import { fixture, knotsOf, relativeError, specOf } from './scipyFixture.ts';

const ends = (d: number) =>
  d % 2 === 1 ? (['not-a-knot', 'natural'] as const) : (['not-a-knot'] as const);

describe('moveKnotDegree', () => {
  it('equals a full re-solve of a uniform curve, every degree, end and curve, near the ends and inside', () => {
    const random = rng(27);
    for (const d of DEGREES)
      for (const curve of ['open', 'closed'] as const)
        for (const end of curve === 'open' ? ends(d) : ([undefined] as const))
          for (const count of [8, 60, 230]) {
            const knots = randomKnots(count, random, 10);
            const lo = curve === 'open' ? 1 : 0;
            const hi = curve === 'open' ? count : count - 1;
            for (const k of new Set([lo, lo + 1, lo + 3, (lo + hi) >> 1, hi - 2, hi])) {
              const spec = { degree: d, curve, knots, ...(end ? { end } : {}) };
              const s = interpolate(spec);
              const before = Float64Array.from(s.control);
              const run = moveKnotDegree(s, k, 0.7, -1.3);
              const moved = Float64Array.from(knots);
              const j = curve === 'open' ? k - 1 : k;
              moved[2 * j]! += 0.7;
              moved[2 * j + 1]! -= 1.3;
              expectClose(s.control, interpolate({ ...spec, knots: moved }).control, 2e-13);
              // nothing outside the reported run changed
              const size = before.length / 2;
              for (let i = 0; i < size; i++) {
                const inside = (i - run.from + size) % size < run.count;
                if (!inside) expect(s.control[2 * i]).toBe(before[2 * i]);
              }
              if (count === 230 && s.paper === false)
                expect(run.count).toBeLessThanOrEqual(2 * degreeWindow(d) + 1 + 4 * d + 2);
            }
          }
  });

  it('keeps its work independent of the count (a window of 2W + 1 far from the ends)', () => {
    for (const d of [2, 4, 5] as const)
      for (const count of [500, 5000]) {
        const s = interpolate({ degree: d, curve: 'open', knots: new Float64Array(2 * count) });
        const run = moveKnotDegree(s, count >> 1, 1, 0);
        expect(run.count).toBe(2 * degreeWindow(d) + 1);
        const c = interpolate({ degree: d, curve: 'closed', knots: new Float64Array(2 * count) });
        expect(moveKnotDegree(c, 3, 1, 0).count).toBe(2 * degreeWindow(d) + 1);
      }
  });

  it('refuses a chord or centripetal curve, whose move is not linear', () => {
    const s = interpolate({
      degree: 2,
      curve: 'open',
      knots: knotsOf(fixture.curves[0]!),
      spacing: 'chord',
    });
    expect(() => moveKnotDegree(s, 2, 1, 0)).toThrow(SplineError);
    expect(() => moveKnotDegree(s, 2, 1, 0)).toThrow(/use respline/);
  });
});

describe('respline', () => {
  it('re-solves through the moved knots with recomputed parameters as scipy does', () => {
    expect(fixture.moves.length).toBe(16);
    for (const c of fixture.moves) {
      const r = respline(specOf(c), c.curve === 'open' ? c.k + 1 : c.k, c.d[0], c.d[1]);
      expect(relativeError(sampleSpline(r.after, fixture.samples), c.after.flat())).toBeLessThan(
        1e-9,
      );
      expect(r.departure).toBeGreaterThan(1e-4); // the parameters moved: not linear
      expect(r.differences).toHaveLength(c.curve === 'open' ? 11 : 12);
    }
  });

  it('is linear with uniform spacing: no departure, and D_i equal the linear ones', () => {
    for (const d of DEGREES)
      for (const curve of ['open', 'closed'] as const) {
        const knots = knotsOf({ curve, degree: d, spacing: 'uniform', end: '', count: 12 });
        const r = respline({ degree: d, curve, knots }, 5, 0.4, 0.3);
        expect(r.departure).toBeLessThan(1e-13);
        expectClose(r.differences, r.linearDifferences, 1e-12);
      }
  });

  it('gives the paper’s exact D_i at degree 3 (the numerical maximum agrees with maxAbsCubic)', () => {
    for (const curve of ['open', 'closed'] as const) {
      const count = curve === 'open' ? 11 : 12;
      const s = interpolate({ degree: 3, curve, knots: new Float64Array(2 * count) });
      const n = nFromKnotCount(count, curve);
      expectClose(
        multiplierDifferences(s, splineMultipliers(s, 6)),
        segmentDifferences(n, 6, curve),
        1e-13,
      );
    }
  });
});
