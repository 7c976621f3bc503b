import { describe, expect, it } from 'vitest';
import {
  cellOf,
  INFLUENCE_FULL,
  influenceCells,
  influenceMatrix,
  influenceSummary,
  influenceWindow,
  rowReadout,
  zeroKind,
} from '../../src/model/influenceMatrix.ts';
import {
  type Curve,
  controlFromKnots,
  ENDS,
  type End,
  knotCount,
  knotRange,
  shiftMultipliers,
} from '../../src/spline/index.ts';
import { multiplierAt } from '../../src/spline/multiplierAt.ts';
import { denseMatrix as cyclicOrOpenMatrix, denseSolve, randomKnots, rng } from '../helpers.ts';
import { denseAllMultipliers } from '../spline/dense.ts';

const solved = new Map<string, Float64Array>();

/** m_i of knot k by a dense solve: the open curve's full (n+1)² system with its end rows, or the cyclic one. */
function denseRow(n: number, k: number, curve: Curve, end: End): (i: number) => number {
  if (curve === 'open') {
    const id = `${n} ${end}`;
    const all = solved.get(id) ?? denseAllMultipliers(n, end)!;
    solved.set(id, all);
    return (i) => all[i * (n - 1) + k - 1]!;
  }
  const rhs = new Array<number>(n + 1).fill(0);
  rhs[k] = 6;
  const m = denseSolve(cyclicOrOpenMatrix(n, 'closed'), rhs);
  return (i) => m[i]!;
}

/** Every shown cell against the dense inverse, within `tol` of the row's largest |m|. */
function expectDense(n: number, curve: Curve, end: End, centre: number, tol = 1e-12): number {
  const m = influenceMatrix(n, curve, end, centre);
  let cells = 0;
  for (let k = m.rows[0]; k <= m.rows[1]; k++) {
    const dense = denseRow(n, k, curve, end);
    for (let i = m.cols[0]; i <= m.cols[1]; i++) {
      expect(
        Math.abs(cellOf(m, k, i) - dense(i)),
        `${curve} ${end} n=${n} k=${k} i=${i}`,
      ).toBeLessThan(tol);
      cells++;
    }
  }
  expect(cells).toBe(m.values.length);
  return cells;
}

describe('the influence matrix', () => {
  it('is the dense inverse (6 A⁻¹) of an open curve, for every end condition, whole up to 60 knots', () => {
    for (const end of ENDS)
      for (const n of [5, 6, 7, 12, 20, 33, INFLUENCE_FULL + 1]) {
        const cells = expectDense(n, 'open', end, 1);
        // Every knot P_1 … P_{n−1} a row, every control point Q_0 … Q_n a column.
        expect(cells).toBe((n - 1) * (n + 1));
      }
  }, 30_000); // dense solves: seconds when the whole suite shares the CPU

  it('is the dense cyclic inverse of a closed curve', () => {
    for (const n of [2, 3, 10, 11, INFLUENCE_FULL - 1]) {
      const cells = expectDense(n, 'closed', 'paper', 0);
      expect(cells).toBe((n + 1) * (n + 1));
    }
  });

  it('has the paper’s exact examples on row 6 (NOTES.md: open n = 12, closed n = 11)', () => {
    const open = influenceMatrix(12, 'open', 'paper', 6);
    const exact = [
      -0.001751, -0.001751, 0.008757, -0.033275, 0.124343, -0.464098, 1.732049, -0.464098, 0.124343,
      -0.033275, 0.008757, -0.001751, -0.001751,
    ];
    exact.forEach((v, i) => {
      expect(cellOf(open, 6, i)).toBeCloseTo(v, 6);
    });
    const closed = influenceMatrix(11, 'closed', 'paper', 6);
    const exactClosed = [
      0.001282, -0.002564, 0.008974, -0.033333, 0.124359, -0.464103, 1.732051, -0.464103, 0.124359,
      -0.033333, 0.008974, -0.002564,
    ];
    exactClosed.forEach((v, i) => {
      expect(cellOf(closed, 6, i)).toBeCloseTo(v, 6);
    });
  });

  it('shows a window of 60 rows and 60 columns above 60 knots, centred on k and clamped at the ends', () => {
    // 61 knots open (n = 62): the first above the limit.
    expect(influenceWindow(61, 'open', 30)).toEqual({ rows: [1, 60], cols: [0, 61], full: true });
    expect(influenceWindow(62, 'open', 30)).toEqual({ rows: [1, 60], cols: [0, 59], full: false });
    expect(influenceWindow(62, 'open', 61)).toEqual({ rows: [2, 61], cols: [3, 62], full: false });
    expect(influenceWindow(1001, 'open', 500)).toEqual({
      rows: [470, 529],
      cols: [470, 529],
      full: false,
    });
    expect(influenceWindow(9999, 'closed', 0)).toEqual({
      rows: [0, 59],
      cols: [0, 59],
      full: false,
    });
    expect(influenceWindow(9999, 'closed', 9999)).toEqual({
      rows: [9940, 9999],
      cols: [9940, 9999],
      full: false,
    });
    // The windowed cells are the dense inverse too, at either end and in the middle.
    for (const end of ENDS) for (const k of [1, 40, 79]) expectDense(81, 'open', end, k);
    for (const k of [0, 35, 70]) expectDense(70, 'closed', 'paper', k);
    // A window given as it is (the view keeps one while the cursor stays inside it).
    const w = influenceWindow(1001, 'open', 1000);
    expect(w).toEqual({ rows: [941, 1000], cols: [942, 1001], full: false });
    const cells = influenceCells(1001, 'open', 'paper', w);
    expect(cells.rows).toEqual([941, 1000]);
    expect(cellOf(cells, 941, 1001)).toBe(shiftMultipliers(1001, 941, 'open')[1001]);
  }, 30_000); // dense solves: seconds when the whole suite shares the CPU

  it('computes a window of a 100,000-knot curve cell by cell, equal to shiftMultipliers', () => {
    for (const [n, curve, end] of [
      [100_001, 'open', 'paper'],
      [100_001, 'open', 'natural'],
      [100_001, 'open', 'not-a-knot'],
      [99_999, 'closed', 'paper'],
    ] as const) {
      for (const centre of [knotRange(n, curve)[0], 50_000, knotRange(n, curve)[1]]) {
        const m = influenceMatrix(n, curve, end, centre);
        expect(m.full).toBe(false);
        expect(m.values.length).toBe(INFLUENCE_FULL * INFLUENCE_FULL);
        for (const k of [m.rows[0], Math.round((m.rows[0] + m.rows[1]) / 2), m.rows[1]]) {
          const row = shiftMultipliers(n, k, curve, undefined, end);
          for (let i = m.cols[0]; i <= m.cols[1]; i++) expect(cellOf(m, k, i)).toBe(row[i]);
        }
      }
    }
  }, 30_000); // dense solves: seconds when the whole suite shares the CPU

  it('multiplierAt is shiftMultipliers entry by entry, bit for bit', () => {
    for (const end of ENDS)
      for (const n of [5, 8, 13, 40])
        for (let k = 1; k < n; k++) {
          const row = shiftMultipliers(n, k, 'open', undefined, end);
          for (let i = 0; i <= n; i++) expect(multiplierAt(n, k, i, 'open', end)).toBe(row[i]);
        }
    for (const n of [2, 9, 30])
      for (let k = 0; k <= n; k++) {
        const row = shiftMultipliers(n, k, 'closed');
        for (let i = 0; i <= n; i++) expect(multiplierAt(n, k, i, 'closed', 'paper')).toBe(row[i]);
      }
  });

  it('does not depend on where the knots are: any knots, the same ΔQ = m ΔP_k (why a drag keeps it)', () => {
    const random = rng(12);
    for (const [curve, end] of [
      ['open', 'paper'],
      ['open', 'natural'],
      ['open', 'not-a-knot'],
      ['closed', 'paper'],
    ] as const) {
      const n = 14;
      const m = influenceMatrix(n, curve, end, 5);
      for (let trial = 0; trial < 3; trial++) {
        const knots = randomKnots(knotCount(n, curve), random, 50);
        const before = controlFromKnots(knots, curve, undefined, end);
        for (const k of [knotRange(n, curve)[0], 5, knotRange(n, curve)[1]]) {
          const moved = knots.slice();
          const slot = curve === 'open' ? k - 1 : k;
          moved[2 * slot] = moved[2 * slot]! + 0.75;
          moved[2 * slot + 1] = moved[2 * slot + 1]! - 0.5;
          const after = controlFromKnots(moved, curve, undefined, end);
          for (let i = 0; i <= n; i++) {
            expect(after[2 * i]! - before[2 * i]!).toBeCloseTo(0.75 * cellOf(m, k, i), 10);
            expect(after[2 * i + 1]! - before[2 * i + 1]!).toBeCloseTo(-0.5 * cellOf(m, k, i), 10);
          }
        }
      }
    }
  });
});

describe('the caption’s numbers', () => {
  it('find no zero, the band’s ratio near √3 − 2 and the open curve’s end rows', () => {
    const m = influenceMatrix(12, 'open', 'paper', 6);
    const s = influenceSummary(m, 6);
    expect(s.cells).toBe(11 * 13);
    expect(s.zeros).toBe(0);
    // The smallest cell is the far corner: P_1 on Q_12 (and P_11 on Q_0).
    expect(s.smallest).toBe(Math.abs(cellOf(m, 1, 12)));
    expect(s.smallest).toBeCloseTo(Math.abs(denseRow(12, 1, 'open', 'paper')(12)), 15);
    expect(s.row).toBe(6);
    expect(s.diagonal).toBeCloseTo(1.732049, 6);
    expect(s.ratio).toBeCloseTo(-0.464098 / 1.732049, 6);
    expect(Math.abs(s.ratio - (Math.sqrt(3) - 2))).toBeLessThan(1e-3);
    // The end rows: P_1 moves its own Q_1 by m_1 (→ 3 − √3 for a long curve), P_11 by the mirror.
    expect(s.ends!.first![0]).toBe(1);
    expect(s.ends!.first![1]).toBeCloseTo(denseRow(12, 1, 'open', 'paper')(1), 12);
    expect(s.ends!.first![1]).toBeCloseTo(3 - Math.sqrt(3), 5);
    expect(s.ends!.last).toEqual([11, s.ends!.first![1]]);
  });

  it('follow the end condition: natural ends pin Q_1 = P_1, so P_1’s own m_1 is 1', () => {
    const s = influenceSummary(influenceMatrix(12, 'open', 'natural', 6), 6);
    expect(s.ends!.first![1]).toBeCloseTo(1, 12);
  });

  it('read the ratio towards the longer side (an end row’s outer cell is its copy), and say a window hides the ends', () => {
    const m = influenceMatrix(12, 'open', 'paper', 6);
    const dense = denseRow(12, 11, 'open', 'paper');
    expect(influenceSummary(m, 11).ratio).toBeCloseTo(dense(10) / dense(11), 12);
    expect(influenceSummary(m, 1).ratio).toBeCloseTo(
      denseRow(12, 1, 'open', 'paper')(2) / denseRow(12, 1, 'open', 'paper')(1),
      12,
    );
    const far = influenceSummary(influenceMatrix(1001, 'open', 'paper', 500), 500);
    expect(far.ends).toEqual({ first: null, last: null });
    expect(far.zeros).toBe(0);
  });

  it('give a closed curve no ends', () => {
    const s = influenceSummary(influenceMatrix(11, 'closed', 'paper', 6), 6);
    expect(s.ends).toBeNull();
    expect(s.diagonal).toBeCloseTo(1.732051, 6);
  });
});

describe('the zeros, said truly (issue 25 §9)', () => {
  it('are the end condition’s, exact: natural 20 of 143 (columns Q₁, Q₁₁), not-a-knot 16 (Q₂, Q₁₀), the paper’s none', () => {
    for (const [end, zeros, pinned] of [
      ['paper', 0, []],
      ['natural', 20, [1, 11]],
      ['not-a-knot', 16, [2, 10]],
    ] as const) {
      const m = influenceMatrix(12, 'open', end, 6);
      const s = influenceSummary(m, 6);
      expect(s.zeros, end).toBe(zeros);
      expect(s.exact, end).toBe(zeros); // every zero is the end condition's, none rounding
      expect(s.pinned, end).toEqual(pinned);
      // The oracle: the dense solve puts exactly these cells at 0 (to its rounding), all others not.
      for (let k = 1; k <= 11; k++)
        for (let i = 0; i <= 12; i++) {
          const dense = denseRow(12, k, 'open', end)(i);
          const kind = zeroKind(m, k, i);
          if (kind === 'exact') expect(Math.abs(dense), `${end} P${k} Q${i}`).toBeLessThan(1e-14);
          else expect(Math.abs(dense), `${end} P${k} Q${i}`).toBeGreaterThan(1e-9);
          expect(kind === null, `${end} P${k} Q${i}`).toBe(cellOf(m, k, i) !== 0);
        }
      // The smallest |m| is that of the non-zero cells.
      const nonZero = [...m.values].filter((v) => v !== 0).map(Math.abs);
      expect(s.smallest).toBe(Math.min(...nonZero));
    }
  });

  it('are counted apart when a value is only too small for a double (a window far out)', () => {
    // A hand-made window: one cell underflowed to 0 in an open paper-end matrix.
    const m = influenceMatrix(12, 'open', 'paper', 6);
    const values = Float64Array.from(m.values);
    values[0] = 0;
    const s = influenceSummary({ ...m, values }, 6);
    expect([s.zeros, s.exact]).toEqual([1, 0]);
    expect(zeroKind({ ...m, values }, 1, 0)).toBe('underflow');
  });
});

describe('the live line’s hidden cells (issue 25 §10)', () => {
  it('gives the largest in size, not "each smaller": not-a-knot n = 12, row P₄ hides m₀ = −m₄', () => {
    const m = influenceMatrix(12, 'open', 'not-a-knot', 6);
    const r = rowReadout(m, 4, 3);
    expect(r.shown.map(([i]) => i)).toEqual([1, 2, 3, 4, 5, 6, 7]);
    expect(r.more).toBe(6);
    const dense = denseRow(12, 4, 'open', 'not-a-knot');
    expect(r.largest![0]).toBe(0);
    expect(r.largest![1]).toBeCloseTo(dense(0), 12);
    expect(r.largest![1]).toBeCloseTo(-1.7231, 4);
    expect(Math.abs(r.largest![1])).toBeCloseTo(Math.abs(dense(4)), 12); // m₀ = −m₄
    // Larger in size than most shown cells: "each smaller in size" would be false.
    expect(r.shown.filter(([, v]) => Math.abs(v) < Math.abs(r.largest![1])).length).toBeGreaterThan(
      4,
    );
    // Every hidden cell is at most the largest.
    for (let i = 0; i <= 12; i++)
      if (Math.abs(i - 4) > 3)
        expect(Math.abs(dense(i))).toBeLessThanOrEqual(Math.abs(r.largest![1]) + 1e-12);
  });
});
