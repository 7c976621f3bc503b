import { interpolateRdBu } from 'd3-scale-chromatic';
import { describe, expect, it } from 'vitest';
import {
  GAP,
  influenceCellColour,
  LOG_MAX,
  LOG_MIN,
  rdBu,
  signedLogT,
} from '../../../src/view/teach/influenceScale.ts';

describe('the influence matrix’s colour scale', () => {
  it('inlines d3-scale-chromatic’s interpolateRdBu exactly, at many t and outside [0, 1]', () => {
    for (let j = -50; j <= 10_050; j++) expect(rdBu(j / 10_000)).toBe(interpolateRdBu(j / 10_000));
    for (const t of [Math.PI / 10, 1 / 3, 0.999_999_9, 1e-9])
      expect(rdBu(t)).toBe(interpolateRdBu(t));
  });

  it('puts the sign on the side (positive blue above ½, negative red below) and 0 at the centre', () => {
    expect(signedLogT(0)).toBe(0.5);
    expect(signedLogT(Number.NaN)).toBe(0.5);
    for (const v of [1e-9, 1e-6, 3.2e-4, 0.0333, 0.4641, 1, Math.sqrt(3)]) {
      expect(signedLogT(v)).toBeGreaterThan(0.5);
      expect(signedLogT(-v)).toBeLessThan(0.5);
      expect(signedLogT(v) - 0.5).toBeCloseTo(0.5 - signedLogT(-v), 15);
    }
    expect(influenceCellColour(Math.sqrt(3))).toBe(interpolateRdBu(1)); // darkest blue
    expect(influenceCellColour(-Math.sqrt(3))).toBe(interpolateRdBu(0)); // darkest red
    expect(influenceCellColour(0)).toBe(interpolateRdBu(0.5));
  });

  it('maps log₁₀|m| from 10⁻⁶ … √3 linearly onto the distance GAP … 1 from the centre', () => {
    expect(LOG_MAX).toBeCloseTo(Math.log10(Math.sqrt(3)), 15);
    expect(signedLogT(10 ** LOG_MIN)).toBeCloseTo(0.5 + GAP / 2, 12);
    expect(signedLogT(Math.sqrt(3))).toBeCloseTo(1, 12);
    expect(signedLogT(-Math.sqrt(3))).toBeCloseTo(0, 12);
    // Below the floor: the palest tint, never the centre (a full inverse shows every cell tinted).
    expect(signedLogT(1e-30)).toBe(signedLogT(1e-6));
    expect(signedLogT(1e-30)).toBeGreaterThan(0.5);
    // Above √3 (none in a uniform spline's inverse, but clamped): the end.
    expect(signedLogT(10)).toBe(1);
    // Linear in log₁₀|m|: each factor of 10 the same step.
    const step = signedLogT(1e-3) - signedLogT(1e-4);
    expect(signedLogT(1e-1) - signedLogT(1e-2)).toBeCloseTo(step, 12);
    expect(step).toBeCloseTo((1 - GAP) / (LOG_MAX - LOG_MIN) / 2, 12);
    // Monotonic in |m|.
    let last = 0.5;
    for (let e = -8; e <= 0.238; e += 0.01) {
      const t = signedLogT(10 ** e);
      expect(t).toBeGreaterThanOrEqual(last);
      last = t;
    }
  });
});
