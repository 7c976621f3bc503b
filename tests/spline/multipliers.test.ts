import { describe, expect, it } from 'vitest';
import { openCentreLimit, shiftMultipliers } from '../../src/spline/index.ts';
import { denseMatrix, denseSolve, expectClose } from '../helpers.ts';
import { exact, off, printed } from './tables.ts';

describe('shiftMultipliers', () => {
  it('gives the exact values of the paper’s two examples to 1e-6', () => {
    expectClose(shiftMultipliers(12, 6, 'open'), exact.mOpen, 1e-6);
    expectClose(shiftMultipliers(11, 6, 'closed'), exact.mClosed, 1e-6);
  });

  it('reproduces Table 1 as printed within 3e-4, naming the entries the print rounds differently', () => {
    const open = shiftMultipliers(12, 6, 'open').slice(1, 12);
    const closed = shiftMultipliers(11, 6, 'closed').slice(0, 7);
    expectClose(open, printed.t1a, 3e-4);
    expectClose(closed, printed.t1b, 3e-4);
    // Entries whose 4-decimal rounding of the exact value differs from the print.
    // Printed 0.1244, −0.4643, 1.7321 where the exact values are 0.124343, −0.464098, 1.732049:
    // the print comes from the paper's approximate closed forms (eqs. (8), (13)).
    expect(off(open, printed.t1a, 1)).toEqual([4, 5, 6]);
    expect(off(closed, printed.t1b, 0)).toEqual([]);
  });

  for (const curve of ['open', 'closed'] as const) {
    it(`equals 6 A⁻¹ e_k from a dense solve for every n ≤ 40 and every k (${curve})`, () => {
      for (let n = curve === 'open' ? 3 : 2; n <= 40; n++) {
        const a = denseMatrix(n, curve);
        const [lo, hi] = curve === 'open' ? [1, n - 1] : [0, n];
        for (let k = lo; k <= hi; k++) {
          const e = a.map((_, j) => (j + lo === k ? 6 : 0));
          const x = denseSolve(a, e);
          const m = shiftMultipliers(n, k, curve);
          const want = curve === 'open' ? [x[0]!, ...x, x[x.length - 1]!] : x;
          expectClose(m, want, 1e-13);
        }
      }
    });
  }

  it('is exactly symmetric about k for a closed curve, and for the middle knot of an open one', () => {
    for (const n of [5, 11, 20]) {
      const m = shiftMultipliers(n, 3, 'closed');
      for (let i = 1; i <= n; i++)
        expect(m[(3 + i) % (n + 1)]).toBeCloseTo(m[(3 - i + n + 1) % (n + 1)]!, 14);
    }
    const m = shiftMultipliers(12, 6, 'open');
    for (let i = 0; i <= 6; i++) expect(m[6 - i]).toBeCloseTo(m[6 + i]!, 14);
  });

  it('moves the knot’s own control point √3 as far, and each step away multiplies by −(2 − √3)', () => {
    const m = shiftMultipliers(60, 30, 'open');
    expect(m[30]).toBeCloseTo(Math.sqrt(3), 12);
    for (let i = 1; i < 10; i++)
      expect(m[30 + i]! / m[30 + i - 1]!).toBeCloseTo(Math.sqrt(3) - 2, 8);
  });

  it('has the large-n end values 3 − √3, 1.698730, 1.73 for k = 1, 2, 3 and the general formula for k ≤ 5', () => {
    const n = 200;
    expect(shiftMultipliers(n, 1, 'open')[1]).toBeCloseTo(3 - Math.sqrt(3), 14);
    expect(shiftMultipliers(n, 2, 'open')[2]).toBeCloseTo(1.69873, 6);
    for (let k = 1; k <= 5; k++)
      expect(shiftMultipliers(n, k, 'open')[k]).toBeCloseTo(openCentreLimit(k), 14);
    // and the mirror image at the far end
    expect(shiftMultipliers(n, n - 1, 'open')[n - 1]).toBeCloseTo(3 - Math.sqrt(3), 14);
  });

  it('stays finite for a million control points', () => {
    const m = shiftMultipliers(1_000_000, 500_000, 'closed');
    expect(m[500_000]).toBeCloseTo(Math.sqrt(3), 14);
    expect(m.every(Number.isFinite)).toBe(true);
  });
});
