import { describe, expect, it } from 'vitest';
import {
  basisWeights,
  differencesFromMultipliers,
  maxAbsCubic,
  segmentDifferences,
  shiftMultipliers,
} from '../../src/spline/index.ts';
import { expectClose, rng } from '../helpers.ts';
import { exact, off, printed } from './tables.ts';

describe('segmentDifferences', () => {
  it('gives the exact D_i of the paper’s two examples to 1e-6', () => {
    expectClose(segmentDifferences(12, 6, 'open'), exact.dOpen, 1e-6);
    expectClose(segmentDifferences(11, 6, 'closed'), exact.dClosed, 1e-6);
  });

  it('reproduces Table 2 as printed within 3e-4', () => {
    expectClose(segmentDifferences(12, 6, 'open'), printed.t2a, 3e-4);
    expectClose(segmentDifferences(11, 6, 'closed').slice(0, 6), printed.t2b, 3e-4);
    // NOTES.md: exact D_2 = 0.009853, D_3 = 0.036640, D_4 = 0.136706 (open), D_3 = 0.036627 (closed).
    expect(off(segmentDifferences(12, 6, 'open'), printed.t2a, 1)).toEqual([2, 3, 4]);
    expect(off(segmentDifferences(11, 6, 'closed').slice(0, 6), printed.t2b, 0)).toEqual([3]);
  });

  it('falls below 4% three segments from the moved knot (finding 4)', () => {
    // Index j is segment j + 1; segments 5 and 6 end at knot 6 and have D = 1.
    const d = segmentDifferences(12, 6, 'open');
    expect(d[4]).toBeCloseTo(1, 12);
    expect(d[5]).toBeCloseTo(1, 12);
    expect(d[2]).toBeLessThan(0.04); // segment 3, the third before
    expect(d[7]).toBeLessThan(0.04); // segment 8, the third after
  });

  it('exceeds 1 next to the moved knot near an open end (n = 15, k = 2: D_1 = 1.0004)', () => {
    const d = segmentDifferences(15, 2, 'open');
    expect(d[0]).toBeGreaterThan(1);
    expect(d[0]).toBeCloseTo(1.0004, 4);
  });

  it('agrees with dense sampling of the moved segments (sampling can only be below the true maximum)', () => {
    const w = new Float64Array(4);
    for (const [n, k, curve] of [
      [12, 6, 'open'],
      [15, 2, 'open'],
      [11, 0, 'closed'],
      [7, 3, 'closed'],
    ] as const) {
      const m = shiftMultipliers(n, k, curve);
      const d = differencesFromMultipliers(m, curve);
      const count = n + 1;
      const first = curve === 'open' ? 1 : 0;
      d.forEach((exactD, j) => {
        const i = j + first;
        const idx = [i - 1, i, i + 1, i + 2].map((x) => (x + count) % count);
        let sampled = 0;
        for (let s = 0; s <= 4000; s++) {
          basisWeights(s / 4000, w);
          sampled = Math.max(sampled, Math.abs(idx.reduce((acc, c, q) => acc + w[q]! * m[c]!, 0)));
        }
        expect(exactD).toBeGreaterThanOrEqual(sampled - 1e-15);
        expect(exactD - sampled).toBeLessThan(1e-6);
      });
    }
  });
});

describe('maxAbsCubic', () => {
  it('finds interior maxima, end maxima and handles degenerate cubics', () => {
    expect(maxAbsCubic(0, 1, -1, 0)).toBeCloseTo(0.25, 15); // t − t², peak at ½
    expect(maxAbsCubic(2, 0, 0, 0)).toBe(2);
    expect(maxAbsCubic(0, 0, 0, -3)).toBe(3);
    expect(maxAbsCubic(0, 0, 0, 0)).toBe(0);
    expect(maxAbsCubic(0, -3, 0, 4)).toBeCloseTo(1, 15); // 4t³ − 3t: |·| = 1 at t = ½ and t = 1
  });

  it('is never below a fine sampling and never above it by more than the sampling error', () => {
    const random = rng(11);
    for (let trial = 0; trial < 300; trial++) {
      const c = [0, 0, 0, 0].map(() => 4 * random() - 2) as [number, number, number, number];
      let sampled = 0;
      for (let s = 0; s <= 20000; s++) {
        const t = s / 20000;
        sampled = Math.max(sampled, Math.abs(c[0] + t * (c[1] + t * (c[2] + t * c[3]))));
      }
      const m = maxAbsCubic(...c);
      expect(m).toBeGreaterThanOrEqual(sampled - 1e-14);
      expect(m - sampled).toBeLessThan(1e-7);
    }
  });
});
