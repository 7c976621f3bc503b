import { describe, expect, it } from 'vitest';
import { controlFromKnots, moveKnot } from '../../src/spline/index.ts';
import { indexRun, type RunFit, runIndices } from '../../src/spline/moveKnot.ts';
import { expectClose, maxAbs, randomKnots, rng } from '../helpers.ts';

describe('moveKnot', () => {
  it('updates O(1) control points whatever n is, and reports which', () => {
    for (const count of [100, 10_000, 1_000_000]) {
      const q = new Float64Array(2 * (count + 2));
      const r = moveKnot(q, 'open', count >> 1, 1, 0);
      expect(r.count).toBe(65);
      expect(r.from).toBe((count >> 1) - 32);
      // nothing outside the reported window moved
      let outside = 0;
      for (let i = 0; i < q.length / 2; i++)
        if ((i < r.from || i >= r.from + r.count) && q[2 * i] !== 0) outside++;
      expect(outside).toBe(0);
    }
  });

  it('wraps around the seam of a closed curve and clamps at the ends of an open one', () => {
    const q = new Float64Array(2 * 1000);
    expect(moveKnot(q, 'closed', 3, 1, 1)).toEqual({ from: 1000 - 29, count: 65 });
    expect(q[2 * 999]).not.toBe(0);
    const o = new Float64Array(2 * 1000);
    expect(moveKnot(o, 'open', 1, 1, 1)).toEqual({ from: 0, count: 34 });
    expect(moveKnot(o, 'open', 998, 1, 1)).toEqual({ from: 966, count: 34 });
  });

  it('touches every control point of a small closed curve', () => {
    const q = new Float64Array(2 * 12);
    expect(moveKnot(q, 'closed', 6, 1, 0)).toEqual({ from: 0, count: 12 });
  });

  for (const curve of ['open', 'closed'] as const) {
    it(`equals a full re-solve for moves near the ends and in the middle (${curve})`, () => {
      const random = rng(31);
      for (const count of [3, 5, 40, 66, 67, 200]) {
        const p = randomKnots(count, random, 10);
        for (const j of [0, 1, 2, count >> 1, count - 2, count - 1]) {
          const q = controlFromKnots(p, curve);
          const k = curve === 'open' ? j + 1 : j;
          moveKnot(q, curve, k, 3.5, -1.25);
          const moved = p.slice();
          moved[2 * j] = moved[2 * j]! + 3.5;
          moved[2 * j + 1] = moved[2 * j + 1]! - 1.25;
          expectClose(q, controlFromKnots(moved, curve), 1e-12 * maxAbs(moved));
        }
      }
    });
  }
});

describe('indexRun', () => {
  // The oracle: walk from … to one index at a time and fit each as the mode says.
  function walk(lo: number, hi: number, from: number, to: number, fit: RunFit): number[] {
    const total = hi - lo + 1;
    if (fit === 'clamp') {
      const out: number[] = [];
      for (let i = from; i <= to; i++) if (i >= lo && i <= hi) out.push(i);
      return out;
    }
    if (to - from + 1 >= total) return Array.from({ length: total }, (_, j) => lo + j);
    if (fit === 'wrap')
      return Array.from(
        { length: to - from + 1 },
        (_, j) => lo + ((((from + j - lo) % total) + total) % total),
      );
    const shift = from < lo ? lo - from : to > hi ? hi - to : 0;
    return Array.from({ length: to - from + 1 }, (_, j) => from + shift + j);
  }

  it('fits a run round a loop, slid inside, or cut, as a walk index by index does', () => {
    for (const fit of ['wrap', 'slide', 'clamp'] as const)
      for (const [lo, hi] of [
        [0, 12],
        [1, 10],
        [3, 3],
      ] as const)
        for (let from = lo - 8; from <= hi + 4; from++)
          for (const len of [1, 3, 7, 30]) {
            const to = from + len - 1;
            const got = runIndices(lo, hi, indexRun(lo, hi, from, to, fit));
            expect(got, `${fit} ${lo}…${hi} ${from}…${to}`).toEqual(walk(lo, hi, from, to, fit));
          }
  });
});
