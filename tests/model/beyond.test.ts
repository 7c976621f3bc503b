import { describe, expect, it } from 'vitest';
import { beyondFrame, beyondSamples, buildBeyond } from '../../src/model/beyond.ts';
import { buildModel } from '../../src/model/model.ts';
import { presetState } from '../../src/model/presets.ts';
import { type AppState, knotsAfter } from '../../src/model/state.ts';
import {
  DEGREES,
  interpolate,
  respline,
  SPACINGS,
  sampleSpline,
  splineMultipliers,
  splinePoint,
} from '../../src/spline/degrees.ts';
import { expectClose } from '../helpers.ts';

const fig2 = presetState('fig2')!;
const circle = presetState('circle')!;

/** Max distance from each knot after the move to the after-curve at that knot's own parameter. */
function worstMiss(s: AppState): number {
  const m = buildBeyond(s);
  const P = knotsAfter(s);
  const out = new Float64Array(2);
  let worst = 0;
  for (let j = 0; j < P.length / 2; j++) {
    splinePoint(m.after, m.after.params[j]!, out);
    worst = Math.max(worst, Math.hypot(out[0]! - P[2 * j]!, out[1]! - P[2 * j + 1]!));
  }
  return worst;
}

describe('buildBeyond', () => {
  it('the after-curve goes through every moved knot, at every degree and spacing, open and closed', () => {
    for (const base of [fig2, circle])
      for (const degree of DEGREES)
        for (const spacing of SPACINGS) {
          const s: AppState = { ...base, degree, spacing };
          expect(worstMiss(s), `${base.curve} ${degree} ${spacing}`).toBeLessThan(1e-9);
        }
  });

  it('is respline and sampleSpline of the state: curves, multipliers, D and departure', () => {
    const s: AppState = { ...fig2, degree: 5, spacing: 'chord' };
    const m = buildBeyond(s);
    const r = respline(
      { degree: 5, curve: 'open', knots: s.knots, spacing: 'chord', end: 'not-a-knot' },
      s.k!,
      s.d[0],
      s.d[1],
    );
    const samples = beyondSamples('open', s.knots.length / 2);
    expect(m.end).toBe('not-a-knot');
    expectClose(m.before.control, r.before.control, 0);
    expectClose(m.after.control, r.after.control, 0);
    expectClose(m.pointsAfter, sampleSpline(r.after, samples), 0);
    expectClose(m.multipliers!, r.multipliers, 0);
    expectClose(m.D!, r.differences, 0);
    expect(m.departure).toBe(r.departure);
    // Chord spacing: the true move is not the linear response.
    expect(m.departure!).toBeGreaterThan(1e-3);
  });

  it('uniform spacing is linear: departure 0 to rounding, at every degree', () => {
    for (const degree of DEGREES) {
      const m = buildBeyond({ ...fig2, degree });
      expect(m.departure!, `degree ${degree}`).toBeLessThan(1e-12);
    }
  });

  it('at degree 3 uniform it is the cubic model (the paper’s path), open and closed', () => {
    for (const s of [fig2, circle, { ...fig2, end: 'natural' as const }]) {
      const cubic = buildModel(s);
      const m = buildBeyond(s);
      expectClose(m.before.control, cubic.controlBefore, 0);
      expectClose(m.after.control, cubic.controlAfter, 1e-12);
      expectClose(m.multipliers!, cubic.exact!.m, 1e-15);
      expectClose(m.D!, cubic.exact!.D, 1e-9);
    }
  });

  it('with k and no move: the linear multipliers and their D, the after-curve the before-curve', () => {
    const s: AppState = { ...fig2, d: [0, 0], degree: 2, spacing: 'centripetal' };
    const m = buildBeyond(s);
    expect(m.after).toBe(m.before);
    expect(m.departure).toBeNull();
    const spec = {
      degree: 2 as const,
      curve: 'open' as const,
      knots: s.knots,
      spacing: 'centripetal' as const,
    };
    expectClose(m.multipliers!, splineMultipliers(interpolate(spec), s.k!), 0);
    expect(m.D!.length).toBe(s.knots.length / 2 - 1);
  });

  it('relabels an open curve’s control points: as many as knots beyond the cubic, Q_1 first', () => {
    const m = buildBeyond({ ...fig2, degree: 4 });
    expect(m.before.control.length).toBe(fig2.knots.length);
    expect(m.before.firstLabel).toBe(1);
    // The moved knot's own control point moves most (the paper's finding 1, at degree 4).
    const mm = Array.from(m.multipliers!, Math.abs);
    expect(mm.indexOf(Math.max(...mm)) + m.before.firstLabel).toBe(fig2.k);
  });

  it('a drag frame’s after-curve is the release’s', () => {
    const s: AppState = { ...circle, degree: 5, spacing: 'centripetal' };
    const frame = beyondFrame(s, knotsAfter(s));
    const m = buildBeyond(s);
    expectClose(frame.points, m.pointsAfter, 0);
    expectClose(frame.after.control, m.after.control, 0);
  });

  it('throws the library’s sentence where the state cannot be solved', () => {
    const knots = fig2.knots.slice(0, 8);
    expect(() => buildBeyond({ curve: 'open', knots, k: null, d: [0, 0], degree: 5 })).toThrow(
      /knots/,
    );
  });
});

describe('buildBeyond without measures (the figure’s)', () => {
  it('draws the same curves and multipliers, leaving D and departure out', () => {
    const s: AppState = { ...fig2, degree: 4, spacing: 'chord' };
    const full = buildBeyond(s);
    const lean = buildBeyond(s, false);
    expectClose(lean.pointsBefore, full.pointsBefore, 0);
    expectClose(lean.pointsAfter, full.pointsAfter, 0);
    expectClose(lean.multipliers!, full.multipliers!, 0);
    expect(lean.D).toBeNull();
    expect(lean.departure).toBeNull();
  });
});
