import { describe, expect, it } from 'vitest';
import {
  type Curve,
  linearSystem,
  paperMultipliers,
  schemeMultipliers,
  shiftMultipliers,
} from '../../src/spline/index.ts';
import { expectClose, maxAbs } from '../helpers.ts';

const SQRT3 = Math.sqrt(3);
const ks = (n: number, curve: Curve) =>
  curve === 'open'
    ? Array.from({ length: n - 1 }, (_, j) => j + 1)
    : Array.from({ length: n + 1 }, (_, j) => j);

/** `A x` for a dense matrix. */
const times = (a: number[][], x: ArrayLike<number>) =>
  a.map((row) => row.reduce((s, v, j) => s + v * x[j]!, 0));

describe('linearSystem', () => {
  it('writes out eq. (1): Q_1 … Q_{n−1}, 4 on the diagonal, 1 off it, 5 in the two corners', () => {
    const { matrix, unknowns } = linearSystem(6, 'open');
    expect(unknowns).toEqual([1, 2, 3, 4, 5]);
    expect(matrix).toEqual([
      [5, 1, 0, 0, 0],
      [1, 4, 1, 0, 0],
      [0, 1, 4, 1, 0],
      [0, 0, 1, 4, 1],
      [0, 0, 0, 1, 5],
    ]);
  });

  it('writes out eq. (35): Q_0 … Q_n, cyclic, (n + 1) × (n + 1)', () => {
    const { matrix, unknowns } = linearSystem(4, 'closed');
    expect(unknowns).toEqual([0, 1, 2, 3, 4]);
    expect(matrix).toEqual([
      [4, 1, 0, 0, 1],
      [1, 4, 1, 0, 0],
      [0, 1, 4, 1, 0],
      [0, 0, 1, 4, 1],
      [1, 0, 0, 1, 4],
    ]);
    expect(linearSystem(2, 'closed').matrix).toEqual([
      [4, 1, 1],
      [1, 4, 1],
      [1, 1, 4],
    ]);
  });
});

describe('schemeMultipliers (the paper’s own elimination)', () => {
  it('solves the closed system exactly: the paper approximates nothing there', () => {
    for (let n = 2; n <= 40; n++) {
      const { matrix, unknowns } = linearSystem(n, 'closed');
      for (const k of ks(n, 'closed')) {
        const m = schemeMultipliers(n, k, 'closed')!;
        expectClose(
          times(matrix, m),
          unknowns.map((j) => (j === k ? 6 : 0)),
          1e-13,
        );
        expectClose(m, shiftMultipliers(n, k, 'closed'), 1e-13);
      }
    }
  });

  it('is the paper’s approximation for the open curve: within 1.8e-4 of the exact solve, not equal to it', () => {
    for (let n = 5; n <= 40; n++) {
      let worst = 0;
      for (const k of ks(n, 'open')) {
        const m = schemeMultipliers(n, k, 'open')!;
        const e = shiftMultipliers(n, k, 'open');
        expectClose(m, e, 1.8e-4);
        worst = Math.max(worst, maxAbs(m.map((v, i) => v - e[i]!)));
        expect([m[0], m[n]]).toEqual([m[1], m[n - 1]]); // end conditions
      }
      // Pivot 4 is 265/71 exactly, 2 + √3 in the scheme: off by 1.28e-3 relatively (the paper's
      // footnote), which shows in the multipliers from n = 5 on.
      expect(worst).toBeGreaterThan(1e-5);
    }
  });

  it('back-substitutes through the pivots of eq. (6): 5, 19/5, 71/19, 2 + √3, …, 3 + √3', () => {
    // With ΔP = e_{n−1}, back substitution gives ΔQ_{n−1} = 6/(3 + √3), then each row above
    // divides by its pivot and flips the sign: ΔQ_i = −ΔQ_{i+1}/a′_ii.
    const n = 9;
    const m = schemeMultipliers(n, n - 1, 'open')!;
    const pivots = [5, 19 / 5, 71 / 19, 2 + SQRT3, 2 + SQRT3, 2 + SQRT3, 2 + SQRT3];
    expect(m[n - 1]).toBeCloseTo(6 / (3 + SQRT3), 15);
    for (let i = n - 2; i >= 1; i--) expect(m[i]).toBeCloseTo(-m[i + 1]! / pivots[i - 1]!, 15);
  });

  it('is null where the paper gives no formula (open curves with n < 5)', () => {
    expect(schemeMultipliers(4, 2, 'open')).toBeNull();
    expect(schemeMultipliers(3, 1, 'open')).toBeNull();
  });

  for (const curve of ['open', 'closed'] as const) {
    it(`matches every corrected closed form of the paper (${curve}, every k, n from the smallest to 40) to 1e-12`, () => {
      let worst = 0;
      for (let n = curve === 'open' ? 5 : 2; n <= 40; n++) {
        for (const k of ks(n, curve)) {
          const p = paperMultipliers(n, k, curve)!;
          const s = schemeMultipliers(n, k, curve)!;
          expectClose(p, s, 1e-12);
          worst = Math.max(worst, maxAbs(p.map((v, i) => v - s[i]!)));
        }
      }
      expect(worst).toBeLessThan(1e-14); // measured: 3.6e-15 (open), 4.4e-16 (closed)
    });
  }
});
