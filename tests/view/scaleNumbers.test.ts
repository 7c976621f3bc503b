import * as d3 from 'd3-interpolate';
import { describe, expect, it } from 'vitest';
import { interpolateZoom } from '../../src/view/figure/noTransitions.ts';
import {
  interpolate,
  interpolateNumber,
  interpolateRound,
  piecewise,
} from '../../src/view/scaleNumbers.ts';
import { rng } from '../helpers.ts';

// The builds give d3-scale these instead of d3-interpolate's (vite.config.ts): they must be d3's.
describe("d3-scale's number interpolators (scaleNumbers.ts)", () => {
  const random = rng(7);
  const pairs = Array.from({ length: 200 }, () => [random() * 2e3 - 1e3, random() * 2e3 - 1e3]);
  const ts = [0, 1e-9, 0.25, 0.5, 0.999, 1, -0.5, 1.5];

  it('interpolate, interpolateNumber and interpolateRound equal d3-interpolate’s on numbers', () => {
    for (const [a, b] of pairs)
      for (const t of ts) {
        expect(interpolateNumber(a!, b!)(t)).toBe(d3.interpolateNumber(a!, b!)(t));
        expect(interpolate(a!, b!)(t)).toBe(d3.interpolate(a!, b!)(t));
        expect(interpolateRound(a!, b!)(t)).toBe(d3.interpolateRound(a!, b!)(t));
      }
  });

  it('piecewise equals d3-interpolate’s, with and without an interpolator', () => {
    const values = [3, -7, 12.5, 0, 40];
    for (const t of [0, 0.1, 0.25, 0.3, 0.5, 0.74, 0.75, 0.9, 1]) {
      expect(piecewise(values)(t)).toBeCloseTo(d3.piecewise(values)(t), 12);
      expect(piecewise(interpolateRound, values)(t)).toBe(
        d3.piecewise(d3.interpolateRound, values)(t),
      );
    }
  });

  it("d3-zoom's interpolateZoom is not in the builds: a zoom transition would say so", () => {
    expect(() => interpolateZoom()).toThrow(/starts no zoom transitions/);
  });
});
