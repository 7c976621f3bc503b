import { describe, expect, it } from 'vitest';
import { R } from '../../src/spline/constants.ts';
import {
  cardinalMultiplier,
  centreRow,
  DECAY_RATIOS,
  DEGREES,
  degreeWindow,
  eulerFrobeniusRoots,
} from '../../src/spline/degrees.ts';
import { expectClose } from '../helpers.ts';
import { fixture } from './scipyFixture.ts';

describe('Euler–Frobenius roots', () => {
  it("equal numpy's roots of the centre row's polynomial to 1e-12, for degree 2–5", () => {
    expect(fixture.eulerFrobenius.map((e) => e.degree)).toEqual([...DEGREES]);
    for (const e of fixture.eulerFrobenius) {
      expectClose(centreRow(e.degree), e.row, 1e-15);
      expectClose(DECAY_RATIOS[e.degree], e.roots, 1e-12);
      expectClose(eulerFrobeniusRoots(e.degree), e.roots, 1e-12);
    }
  });

  it('give the paper’s r = √3 − 2 for the cubic and 2√2 − 3 for the quadratic', () => {
    expect(DECAY_RATIOS[3][0]).toBeCloseTo(R, 15);
    expect(DECAY_RATIOS[2][0]).toBeCloseTo(2 * Math.SQRT2 - 3, 15);
  });

  it('are the decay of the inverse row: c_{j+1} / c_j tends to the largest root', () => {
    for (const d of DEGREES) {
      const ratio = cardinalMultiplier(d, Infinity, 21) / cardinalMultiplier(d, Infinity, 20);
      expect(ratio).toBeCloseTo(DECAY_RATIOS[d][0]!, 6);
    }
  });
});

describe('degreeWindow', () => {
  it('is the last j with |c_j| ≥ 1e-16, wider for a higher degree', () => {
    const widths = DEGREES.map(degreeWindow);
    expect(widths).toEqual([...widths].sort((a, b) => a - b));
    for (const d of DEGREES) {
      const w = degreeWindow(d);
      expect(Math.abs(cardinalMultiplier(d, Infinity, w))).toBeGreaterThanOrEqual(1e-16);
      for (let j = w + 1; j < w + 40; j++)
        expect(Math.abs(cardinalMultiplier(d, Infinity, j))).toBeLessThan(1e-16);
    }
    expect(widths).toEqual([21, 28, 37, 45]);
  });

  it('matches the large dense circulant inverse of the fixture beyond the window', () => {
    for (const c of fixture.multipliers.filter((c) => c.curve === 'closed' && c.count === 1000)) {
      const w = degreeWindow(c.degree);
      for (let l = 0; l < c.count; l++) {
        const dist = Math.min(Math.abs(l - c.k), c.count - Math.abs(l - c.k));
        if (dist > w) expect(Math.abs(c.m[l]!)).toBeLessThan(1e-16);
      }
    }
  });
});
