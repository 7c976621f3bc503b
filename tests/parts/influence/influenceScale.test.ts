import { interpolateRdBu } from 'd3-scale-chromatic';
import { describe, expect, it } from 'vitest';
import { influenceMatrix } from '../../../src/model/influenceMatrix.ts';
import {
  GAP,
  influenceCellColour,
  LOG_MIN,
  rdBu,
  scaleTop,
  signedLogT,
  TOP_MIN,
} from '../../../src/parts/influence/influenceScale.ts';
import { ENDS } from '../../../src/spline/index.ts';
import { denseAllMultipliers } from '../../spline/dense.ts';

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
    expect(TOP_MIN).toBe(Math.sqrt(3));
    expect(signedLogT(10 ** LOG_MIN)).toBeCloseTo(0.5 + GAP / 2, 12);
    expect(signedLogT(Math.sqrt(3))).toBeCloseTo(1, 12);
    expect(signedLogT(-Math.sqrt(3))).toBeCloseTo(0, 12);
    // Below the floor: the palest tint, never the centre (a full inverse shows every cell tinted).
    expect(signedLogT(1e-30)).toBe(signedLogT(1e-6));
    expect(signedLogT(1e-30)).toBeGreaterThan(0.5);
    // Above the top (never, once the top is the cells' scaleTop; but clamped): the end.
    expect(signedLogT(10)).toBe(1);
    // Linear in log₁₀|m|: each factor of 10 the same step.
    const step = signedLogT(1e-3) - signedLogT(1e-4);
    expect(signedLogT(1e-1) - signedLogT(1e-2)).toBeCloseTo(step, 12);
    expect(step).toBeCloseTo((1 - GAP) / (Math.log10(Math.sqrt(3)) - LOG_MIN) / 2, 12);
    // Monotonic in |m|.
    let last = 0.5;
    for (let e = -8; e <= 0.238; e += 0.01) {
      const t = signedLogT(10 ** e);
      expect(t).toBeGreaterThanOrEqual(last);
      last = t;
    }
  });

  it('takes its top from the largest |m|: √3 with the paper’s ends, 2.27 natural, 5.43 not-a-knot', () => {
    // The oracle: the largest |m| of a dense inverse of each end condition's A (n = 12).
    const largest = (end: (typeof ENDS)[number]) =>
      Math.max(Math.sqrt(3), ...[...denseAllMultipliers(12, end)!].map(Math.abs));
    for (const end of ENDS) {
      const m = influenceMatrix(12, 'open', end, 6);
      expect(scaleTop(m.values)).toBeCloseTo(largest(end), 12);
    }
    expect(scaleTop(influenceMatrix(12, 'open', 'paper', 6).values)).toBe(Math.sqrt(3));
    expect(scaleTop(influenceMatrix(12, 'open', 'natural', 6).values)).toBeCloseTo(2.2679, 4);
    // Not-a-knot: m₀ = −5.43 on row P₂ (Q₀ = 2Q₁ − Q₂ extrapolates the end).
    const nak = influenceMatrix(12, 'open', 'not-a-knot', 6);
    const top = scaleTop(nak.values);
    expect(top).toBeCloseTo(5.4291, 4);
    const m0 = nak.values[(2 - nak.rows[0]) * nak.width]!;
    expect(m0).toBeCloseTo(-top, 12);
    // That cell is the darkest red, √3 no longer is; and every |m| ≤ top is inside the ramp,
    // so no two cells above √3 share the end colour.
    expect(influenceCellColour(m0, top)).toBe(interpolateRdBu(0));
    expect(influenceCellColour(-Math.sqrt(3), top)).not.toBe(interpolateRdBu(0));
    expect(signedLogT(2.27, top)).toBeLessThan(signedLogT(-m0, top));
    for (const v of nak.values) {
      const t = signedLogT(v, top);
      expect(t).toBeGreaterThanOrEqual(0);
      expect(t).toBeLessThanOrEqual(1);
      if (v !== 0 && Math.abs(v) < top) expect(Math.abs(t - 0.5)).toBeLessThan(0.5);
    }
  });
});
