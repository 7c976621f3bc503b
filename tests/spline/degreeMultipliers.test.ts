import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  circulant,
  DEGREES,
  type DegreeSpline,
  interpolate,
  openKnotVector,
  splineMultipliers,
  splinePoint,
  uniformMultipliers,
} from '../../src/spline/degrees.ts';
import { nFromKnotCount, shiftMultipliers } from '../../src/spline/index.ts';
import { expectClose } from '../helpers.ts';
import { fixture, knotsOf, paperK, specOf } from './scipyFixture.ts';

describe('splineMultipliers', () => {
  const closed = fixture.multipliers.filter((c) => c.curve === 'closed' && c.spacing === 'uniform');

  it('of a uniform closed curve equal a column of the dense circulant inverse, degree 2–5', () => {
    // The fixture's column is relabelled so that label l is the B-spline centred on knot l
    // (odd degree: first knot at l − (d+1)/2; even, mid-point knots: at l − d/2 − 1/2).
    expect(closed.filter((c) => c.end === 'mid').map((c) => c.degree)).toEqual(
      DEGREES.flatMap((d) => [d, d, d, d, d]),
    );
    for (const c of closed) {
      const { spline, m } = uniformMultipliers(
        c.degree,
        'closed',
        c.count,
        c.k,
        undefined,
        c.end as 'mid',
      );
      expect(circulant(spline)).toBe(c.end === 'mid');
      expectClose(m, c.m, 1e-11);
      if (c.end === 'mid') expect(m.indexOf(Math.max(...m))).toBe(c.k); // centred on the knot
    }
  });

  it('of a uniform open curve equal the dense solve of scipy’s collocation matrix (degree ≠ 3)', () => {
    const open = fixture.multipliers.filter(
      (c) => c.curve === 'open' && c.spacing === 'uniform' && c.degree !== 3,
    );
    expect(open.length).toBe(3 * 5 * 4);
    for (const c of open) {
      const { m } = uniformMultipliers(c.degree, 'open', c.count, paperK(c), c.end as 'not-a-knot');
      expectClose(m, c.m, 1e-11);
    }
  });

  it('of the uniform cubic (the paper’s basis) give scipy’s curve of ΔQ (its basis differs)', () => {
    for (const c of fixture.multipliers.filter(
      (c) => c.curve === 'open' && c.degree === 3 && c.spacing === 'uniform',
    )) {
      const end = c.end as 'natural' | 'not-a-knot';
      const { spline, m } = uniformMultipliers(3, 'open', c.count, paperK(c), end);
      expect(spline.paper).toBe(true);
      expect(m).toEqual(
        shiftMultipliers(nFromKnotCount(c.count, 'open'), paperK(c), 'open', undefined, end),
      );
      const x = Float64Array.from({ length: c.count }, (_, i) => i);
      const theirs = { ...spline, t: openKnotVector(x, 3, end), paper: false } as DegreeSpline;
      const v = new Float64Array(1);
      const w = new Float64Array(1);
      for (let u = 0; u <= c.count - 1; u += 0.125) {
        splinePoint(spline, u, v, m, 1);
        splinePoint(theirs, u, w, c.m, 1);
        expect(Math.abs(v[0]! - w[0]!)).toBeLessThan(1e-11); // the fixture keeps 12 digits
      }
    }
  });

  it('with chord and centripetal spacing equal the dense solve at the same parameters', () => {
    const cases = fixture.multipliers.filter((c) => c.spacing !== 'uniform');
    expect(cases.length).toBe(4 * 2 * 2);
    for (const c of cases) {
      const spline = interpolate(specOf(c, knotsOf(c)));
      expectClose(splineMultipliers(spline, paperK(c)), c.m, 1e-11);
    }
  });

  it('of a uniform closed curve are symmetric about k and sum to 1 (seeded)', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...DEGREES),
        fc.integer({ min: 3, max: 90 }),
        fc.nat(),
        (d, count, seed) => {
          const k = seed % count;
          const { m } = uniformMultipliers(d, 'closed', count, k);
          let sum = 0;
          for (let j = 0; j < count; j++) {
            sum += m[j]!;
            expect(m[(k + j) % count]).toBeCloseTo(m[(k - j + count) % count]!, 13);
          }
          expect(sum).toBeCloseTo(1, 12);
        },
      ),
      { seed: 27, numRuns: 60 },
    );
  });
});
