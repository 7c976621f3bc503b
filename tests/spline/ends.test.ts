import { describe, expect, it } from 'vitest';
import { applyEndRows } from '../../src/spline/ends.ts';
import {
  controlFromKnots,
  differencesFromMultipliers,
  ENDS,
  type End,
  evaluate,
  knotsFromControl,
  minKnots,
  moveKnot,
  moveWindow,
  nFromKnotCount,
  SplineError,
  segmentDifferences,
  shiftMultipliers,
} from '../../src/spline/index.ts';
import { expectClose, maxAbs, randomKnots, rng } from '../helpers.ts';
import {
  denseAllMultipliers,
  denseControl,
  denseMatrix,
  denseMultipliers,
  gaussSolve,
} from './dense.ts';

const OTHER: End[] = ['natural', 'not-a-knot'];
const R = Math.sqrt(3) - 2;
const tol = (p: ArrayLike<number>) => 1e-12 * Math.max(1, maxAbs(p));

/** Column k − 1 of denseAllMultipliers: m_0 … m_n of knot k. */
function column(all: Float64Array, n: number, k: number): Float64Array {
  return Float64Array.from({ length: n + 1 }, (_, i) => all[i * (n - 1) + k - 1]!);
}

/** Residual max |A x − b| of the full open system with the given ends (A from denseMatrix's rows). */
function residual(q: ArrayLike<number>, rhs: (i: number) => number, end: End): number {
  const n = q.length - 1;
  const row: Record<End, number[]> = {
    paper: [1, -1],
    natural: [1, -2, 1],
    'not-a-knot': [1, -4, 6, -4, 1],
  };
  let worst = 0;
  const dot = (c: number[], at: (j: number) => number) => c.reduce((s, v, j) => s + v * at(j), 0);
  worst = Math.max(worst, Math.abs(dot(row[end], (j) => q[j]!)));
  worst = Math.max(worst, Math.abs(dot(row[end], (j) => q[n - j]!)));
  for (let i = 1; i < n; i++)
    worst = Math.max(worst, Math.abs(q[i - 1]! + 4 * q[i]! + q[i + 1]! - rhs(i)));
  return worst;
}

describe('end conditions of an open curve', () => {
  it('minKnots is the smallest count whose dense (n+1)×(n+1) system is solvable', () => {
    for (const end of ENDS) {
      let first = 0;
      for (let count = 2; count <= 8 && !first; count++) {
        const n = nFromKnotCount(count, 'open');
        const a = denseMatrix(n, end);
        if (a && gaussSolve(a, new Float64Array(n + 1), n + 1, 1)) first = count;
      }
      expect(minKnots('open', end), end).toBe(first);
    }
    expect([minKnots('open'), minKnots('open', 'natural'), minKnots('open', 'not-a-knot')]).toEqual(
      [2, 2, 4],
    );
    // Not-a-knot at 3 knots: the rows at P_2 and P_{n−2} = P_2 are the same row.
    const a = denseMatrix(4, 'not-a-knot')!;
    expect(Array.from(a.subarray(0, 5))).toEqual(Array.from(a.subarray(20, 25)));
    expect(minKnots('closed')).toBe(3);
  });

  for (const end of ENDS) {
    it(`controlFromKnots equals the dense solve, and forward gives the knots back (${end})`, () => {
      const random = rng(11);
      const counts = [];
      for (let c = minKnots('open', end); c <= 41; c++) counts.push(c);
      for (const count of [...counts, 999]) {
        const p = randomKnots(count, random, 100);
        const q = controlFromKnots(p, 'open', undefined, end);
        expectClose(q, denseControl(p, end)!, tol(p));
        expectClose(knotsFromControl(q, 'open'), p, tol(p));
      }
    });

    it(`shiftMultipliers equals 6 A⁻¹ e_k for every n to 40 and every k (${end})`, () => {
      for (let n = nFromKnotCount(minKnots('open', end), 'open'); n <= 40; n++) {
        const all = denseAllMultipliers(n, end)!;
        for (let k = 1; k < n; k++) {
          expectClose(shiftMultipliers(n, k, 'open', undefined, end), column(all, n, k), 1e-13);
        }
      }
    });

    it(`segmentDifferences are the D of the dense multipliers (${end})`, () => {
      for (let n = nFromKnotCount(minKnots('open', end), 'open'); n <= 40; n++) {
        const all = denseAllMultipliers(n, end)!;
        for (let k = 1; k < n; k++) {
          const d = segmentDifferences(n, k, 'open', undefined, end);
          expectClose(d, differencesFromMultipliers(column(all, n, k), 'open'), 1e-13);
        }
      }
    });

    it(`at n = 1000 and 100,001 the multipliers solve the system and match n = 1000's dense solve (${end})`, () => {
      for (const k of [1, 2, 3, 4, 500, 997, 998, 999]) {
        const dense = denseMultipliers(1000, k, end)!;
        const m = shiftMultipliers(1000, k, 'open', undefined, end);
        expectClose(m, dense, 1e-13);
        // The same move in a curve 100 times longer: near k the same numbers.
        const big = 100_001;
        const K = k < 500 ? k : k === 500 ? 50_000 : big - (1000 - k);
        const M = shiftMultipliers(big, K, 'open', undefined, end);
        expect(residual(M, (i) => (i === K ? 6 : 0), end)).toBeLessThan(1e-13);
        for (let d = -40; d <= 40; d++) {
          const i = k + d;
          if (i < 0 || i > 1000) continue;
          expect(Math.abs(M[K + d]! - dense[i]!), `k ${k} i ${i}`).toBeLessThan(1e-14);
        }
      }
      const p = randomKnots(big1(), rng(5), 100);
      const q = controlFromKnots(p, 'open', undefined, end);
      expect(
        residual(
          Array.from({ length: q.length / 2 }, (_, i) => q[2 * i]!),
          (i) => 6 * p[2 * i - 2]!,
          end,
        ),
      ).toBeLessThan(1e-11);
      expect(
        residual(
          Array.from({ length: q.length / 2 }, (_, i) => q[2 * i + 1]!),
          (i) => 6 * p[2 * i - 1]!,
          end,
        ),
      ).toBeLessThan(1e-11);
    });

    it(`moveKnot equals re-solving, near the ends and in the middle (${end})`, () => {
      const random = rng(23);
      for (const count of [
        minKnots('open', end),
        minKnots('open', end) + 1,
        6,
        9,
        40,
        70,
        200,
        100_000,
      ]) {
        const p = randomKnots(count, random, 10);
        const n = count + 1;
        const ks = new Set([
          1,
          2,
          3,
          4,
          5,
          36,
          37,
          38,
          count >> 1,
          n - 5,
          n - 4,
          n - 3,
          n - 2,
          n - 1,
        ]);
        for (const k of ks) {
          if (k < 1 || k > n - 1) continue;
          const q = controlFromKnots(p, 'open', undefined, end);
          const moved = Float64Array.from(p);
          moved[2 * k - 2] = moved[2 * k - 2]! + 3.5;
          moved[2 * k - 1] = moved[2 * k - 1]! - 1.25;
          const r = moveKnot(q, 'open', k, 3.5, -1.25, end);
          expect(r).toEqual(moveWindow(n, k, 'open', end));
          const expected = controlFromKnots(moved, 'open', undefined, end);
          if (count < 1000) expectClose(q, expected, tol(p));
          else {
            const lo = 2 * Math.max(0, k - 60);
            expectClose(q.subarray(lo, 2 * k + 120), expected.subarray(lo, 2 * k + 120), tol(p));
          }
        }
      }
    });
  }

  it('natural ends: zero second derivative at P_1 and P_{n−1}, Q_1 = P_1 (evaluate as the oracle)', () => {
    const random = rng(3);
    for (const count of [2, 3, 5, 12, 40]) {
      const p = randomKnots(count, random, 50);
      const q = controlFromKnots(p, 'open', undefined, 'natural');
      const n = count + 1;
      const start = evaluate(q, 'open', 1, 0);
      const stop = evaluate(q, 'open', n - 2, 1);
      for (const v of [start.ddx, start.ddy, stop.ddx, stop.ddy])
        expect(Math.abs(v)).toBeLessThan(1e-12);
      expect([q[2], q[3]]).toEqual([p[0], p[1]]);
      expect([q[2 * n - 2], q[2 * n - 1]]).toEqual([p[2 * count - 2], p[2 * count - 1]]);
      // The paper's ends do not give this (so the test can fail).
      const paper = evaluate(controlFromKnots(p, 'open'), 'open', 1, 0);
      expect(Math.abs(paper.ddx) + Math.abs(paper.ddy)).toBeGreaterThan(1e-6);
    }
  });

  it('not-a-knot ends: third derivative continuous at P_2 and P_{n−2}; Q_2 = (8P_2 − P_1 − P_3)/6', () => {
    const random = rng(4);
    // P'''(t) is constant on a segment: the difference of the second derivative at its ends.
    const third = (q: Float64Array, i: number) => {
      const a = evaluate(q, 'open', i, 0);
      const b = evaluate(q, 'open', i, 1);
      return [b.ddx - a.ddx, b.ddy - a.ddy];
    };
    for (const count of [4, 5, 6, 12, 40]) {
      const p = randomKnots(count, random, 50);
      const q = controlFromKnots(p, 'open', undefined, 'not-a-knot');
      const n = count + 1;
      for (const [s, t] of [
        [1, 2],
        [n - 3, n - 2],
      ]) {
        const [ax, ay] = third(q, s!);
        const [bx, by] = third(q, t!);
        expect(Math.abs(ax! - bx!) + Math.abs(ay! - by!)).toBeLessThan(1e-10);
      }
      expect(q[4]).toBeCloseTo((8 * p[2]! - p[0]! - p[4]!) / 6, 11);
      const pq = controlFromKnots(p, 'open');
      const [px] = third(pq, 1);
      const [py] = third(pq, 2);
      expect(Math.abs(px! - py!)).toBeGreaterThan(1e-6);
    }
  });

  it('k = 1: paper m_1 → 3 − √3, natural m_1 = 1 exactly, not-a-knot m_1 → (2 + √3)/6', () => {
    expect(shiftMultipliers(100, 1, 'open')[1]).toBeCloseTo(3 - Math.sqrt(3), 14);
    for (let n = 5; n <= 40; n++) {
      const nat = shiftMultipliers(n, 1, 'open', undefined, 'natural');
      expect(nat[1]).toBe(1);
      const dense = denseMultipliers(n, 1, 'natural')!;
      expect(nat[0]).toBeCloseTo(dense[0]!, 13);
      expect(nat[0]).toBeCloseTo(2 - (R * (1 - R ** (2 * (n - 3)))) / (1 - R ** (2 * (n - 2))), 13);
      const nak = denseMultipliers(n, 1, 'not-a-knot')!;
      const closed = 2 / 3 + ((R / 6) * (1 - R ** (2 * (n - 5)))) / (1 - R ** (2 * (n - 4)));
      expect(nak[1]).toBeCloseTo(closed, 13);
      expect(shiftMultipliers(n, 1, 'open', undefined, 'not-a-knot')[1]).toBeCloseTo(closed, 13);
    }
    expect(denseMultipliers(5, 1, 'not-a-knot')![1]).toBeCloseTo(2 / 3, 14);
    const big = shiftMultipliers(1000, 1, 'open', undefined, 'not-a-knot');
    expect(big[1]).toBeCloseTo((2 + Math.sqrt(3)) / 6, 14);
    expect(big[0]).toBeCloseTo((29 - 4 * Math.sqrt(3)) / 6, 13);
    expect(shiftMultipliers(1000, 1, 'open', undefined, 'natural')[0]).toBeCloseTo(
      4 - Math.sqrt(3),
      13,
    );
  });

  it('keeps the paper’s ends bit for bit when end is omitted or "paper"', () => {
    for (const n of [3, 12, 1000]) {
      for (const k of [1, 2, n >> 1, n - 1]) {
        expect(shiftMultipliers(n, k, 'open', undefined, 'paper')).toEqual(
          shiftMultipliers(n, k, 'open'),
        );
        expect(moveWindow(n, k, 'open', 'paper')).toEqual(moveWindow(n, k, 'open'));
      }
    }
    const p = randomKnots(50, rng(9), 10);
    expect(controlFromKnots(p, 'open', undefined, 'paper')).toEqual(controlFromKnots(p, 'open'));
  });

  it('stretches the move window to an end it comes within 4 of', () => {
    expect(moveWindow(1000, 36, 'open', 'natural')).toEqual({ from: 0, count: 69 });
    expect(moveWindow(1000, 37, 'open', 'natural')).toEqual({ from: 5, count: 65 });
    expect(moveWindow(1000, 964, 'open', 'not-a-knot')).toEqual({ from: 932, count: 69 });
    expect(moveWindow(1000, 36, 'open')).toEqual({ from: 4, count: 65 });
  });

  it('throws SplineErrors naming the end condition', () => {
    const err = (f: () => unknown) => {
      try {
        f();
      } catch (e) {
        expect(e).toBeInstanceOf(SplineError);
        return e as SplineError;
      }
      throw new Error('did not throw');
    };
    const p4 = new Float64Array(8);
    for (const end of OTHER) {
      for (const f of [
        () => controlFromKnots(p4, 'closed', undefined, end),
        () => shiftMultipliers(12, 6, 'closed', undefined, end),
        () => segmentDifferences(12, 6, 'closed', undefined, end),
        () => moveKnot(new Float64Array(26), 'closed', 6, 1, 0, end),
        () => moveWindow(12, 6, 'closed', end),
        () => minKnots('closed', end),
      ]) {
        const e = err(f);
        expect(e.argument).toBe('end');
        expect(e.message).toMatch(/only for an open curve/);
      }
    }
    const few = err(() => controlFromKnots(new Float64Array(6), 'open', undefined, 'not-a-knot'));
    expect(few.message).toBe(
      'knots must be at least 4 points (the fewest for an open curve with not-a-knot ends) (got 3)',
    );
    expect(err(() => shiftMultipliers(4, 1, 'open', undefined, 'not-a-knot')).message).toMatch(
      /^n must be an integer from 5 to \d+ for an open curve with not-a-knot ends \(at least 4 knots\)/,
    );
    expect(err(() => segmentDifferences(4, 2, 'open', undefined, 'not-a-knot')).argument).toBe('n');
    expect(err(() => moveKnot(new Float64Array(10), 'open', 2, 1, 0, 'not-a-knot')).argument).toBe(
      'control',
    );
    expect(err(() => moveWindow(4, 2, 'open', 'not-a-knot')).argument).toBe('n');
    expect(controlFromKnots(new Float64Array(4), 'open', undefined, 'natural')).toHaveLength(8);
    for (const bad of ['clamped', 'Natural', '', null, 3]) {
      const e = err(() => shiftMultipliers(12, 6, 'open', undefined, bad as End));
      expect(e.argument).toBe('end');
      expect(e.message).toMatch(/"paper", "natural" or "not-a-knot"/);
      expect(err(() => controlFromKnots(p4, 'open', undefined, bad as End)).argument).toBe('end');
    }
    const nan = Float64Array.from([0, 0, 1, 1, Number.NaN, 2, 3, 3, 4, 4]);
    for (const end of OTHER) {
      expect(err(() => controlFromKnots(nan, 'open', undefined, end)).message).toMatch(
        /NaN at coordinate 4/,
      );
    }
  });
});

function big1(): number {
  return 100_000;
}

describe('END_ROWS', () => {
  it('are the rows the solve satisfies: Q_0 and Q_n of every end follow from the inner points', () => {
    const random = rng(21);
    for (const end of ENDS)
      for (const n of [6, 9, 40]) {
        const q = controlFromKnots(randomKnots(n - 1, random, 100), 'open', undefined, end);
        for (const s of [0, 1]) {
          const xs = Float64Array.from({ length: n + 1 }, (_, i) => q[2 * i + s]!);
          const outer = [xs[0]!, xs[n]!];
          applyEndRows(xs, end);
          expectClose([xs[0]!, xs[n]!], outer, 1e-9);
        }
      }
  });

  it('write Q_0 − 2Q_1 + Q_2 = 0 (natural) and Q_0 − 4Q_1 + 6Q_2 − 4Q_3 + Q_4 = 0 (not-a-knot)', () => {
    const q = applyEndRows(Float64Array.from([0, 3, 5, 2, 7, 1, 0]), 'natural');
    expect(q[0]! - 2 * q[1]! + q[2]!).toBe(0);
    expect(q[6]! - 2 * q[5]! + q[4]!).toBe(0);
    const r = applyEndRows(Float64Array.from([0, 3, 5, 2, 7, 1, 0]), 'not-a-knot');
    expect(r[0]! - 4 * r[1]! + 6 * r[2]! - 4 * r[3]! + r[4]!).toBe(0);
    expect(Array.from(applyEndRows(Float64Array.from([0, 3, 5, 0]), 'paper'))).toEqual([
      3, 3, 5, 5,
    ]);
  });
});
