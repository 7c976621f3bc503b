import { describe, expect, it } from 'vitest';
import { interpolate, sampleSpline, splinePoint } from '../../src/spline/degrees.ts';
import {
  controlFromKnots,
  nFromKnotCount,
  SplineError,
  sampleCurve,
  shiftMultipliers,
} from '../../src/spline/index.ts';
import { expectClose, randomKnots, rng } from '../helpers.ts';
import { fixture, knotsOf, relativeError, specOf } from './scipyFixture.ts';

describe('interpolate', () => {
  it(`samples every degree, spacing and end as scipy ${fixture.scipy} does, to 1e-9 relative`, () => {
    expect(fixture.curves.length).toBeGreaterThan(150);
    let worst = 0;
    for (const c of fixture.curves) {
      const pts = sampleSpline(interpolate(specOf(c)), fixture.samples);
      const e = relativeError(pts, c.points.flat());
      if (!(e <= 1e-9)) expect.fail(`${JSON.stringify({ ...c, points: undefined })}: ${e}`);
      worst = Math.max(worst, e);
    }
    expect(worst).toBeLessThan(1e-10);
  });

  it('passes through every knot', () => {
    for (const c of fixture.curves.filter((c) => c.count <= 40)) {
      const s = interpolate(specOf(c));
      const knots = knotsOf(c);
      for (let j = 0; j < c.count; j++) {
        const p = splinePoint(s, s.params[j]!);
        expect(Math.abs(p[0]! - knots[2 * j]!) + Math.abs(p[1]! - knots[2 * j + 1]!)).toBeLessThan(
          1e-12,
        );
      }
    }
  });

  it('is the paper’s code path bit for bit at degree 3, uniform, with each of its ends', () => {
    const knots = knotsOf({ curve: 'open', degree: 3, spacing: 'uniform', end: '', count: 12 });
    for (const end of ['paper', 'natural', 'not-a-knot'] as const) {
      const s = interpolate({ degree: 3, curve: 'open', knots, end });
      expect(s.paper).toBe(true);
      expect(s.control).toEqual(controlFromKnots(knots, 'open', undefined, end));
    }
    const closed = knotsOf({ curve: 'closed', degree: 3, spacing: 'uniform', end: '', count: 12 });
    expect(interpolate({ degree: 3, curve: 'closed', knots: closed }).control).toEqual(
      controlFromKnots(closed, 'closed'),
    );
    expect(interpolate({ degree: 3, curve: 'open', knots }).end).toBe('paper');
    expect(shiftMultipliers(nFromKnotCount(12, 'open'), 6, 'open')).toHaveLength(14);
  });

  it('samples the paper’s curve as sampleCurve does (its segments at equal steps)', () => {
    const random = rng(3);
    for (const curve of ['open', 'closed'] as const)
      for (const end of curve === 'open'
        ? (['paper', 'natural', 'not-a-knot'] as const)
        : (['paper'] as const)) {
        const knots = randomKnots(9, random, 4);
        const s = interpolate({ degree: 3, curve, knots, end });
        const per = 8;
        const segments = curve === 'open' ? 8 : 9;
        const ours = sampleSpline(s, segments * per + 1);
        const theirs = sampleCurve(s.control, curve, per);
        expectClose(ours.subarray(0, theirs.length), theirs, 1e-14);
      }
  });

  it('rejects what it cannot build, naming the argument', () => {
    const knots = new Float64Array(20).map((_, i) => i * i);
    const bad: [object, RegExp][] = [
      [{ degree: 6, curve: 'open', knots }, /degree must be an integer from 2 to 5/],
      [{ degree: 4, curve: 'open', knots, end: 'natural' }, /natural ends need an odd degree/],
      [
        { degree: 5, curve: 'open', knots, end: 'paper' },
        /the paper's end is for the uniform cubic/,
      ],
      [{ degree: 3, curve: 'open', knots, spacing: 'chord', end: 'paper' }, /uniform cubic/],
      [{ degree: 3, curve: 'closed', knots, end: 'natural' }, /none for a closed curve/],
      [{ degree: 2, curve: 'open', knots, spacing: 'arc' }, /spacing must be/],
      [{ degree: 2, curve: 'closed', knots, seam: 'middle' }, /seam must be "mid" or "scipy"/],
      [{ degree: 5, curve: 'open', knots: knots.slice(0, 10) }, /at least 6 points/],
      [
        { degree: 2, curve: 'open', knots: [0, 0, 0, 0, 1, 1], spacing: 'chord' },
        /distinct neighbours/,
      ],
    ];
    for (const [spec, message] of bad) {
      expect(() => interpolate(spec as never)).toThrow(SplineError);
      expect(() => interpolate(spec as never)).toThrow(message);
    }
  });
});
