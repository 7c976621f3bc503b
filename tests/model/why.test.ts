import { describe, expect, it, vi } from 'vitest';
import { findings } from '../../src/model/findings.ts';
import { buildModel } from '../../src/model/model.ts';
import { presetState } from '../../src/model/presets.ts';
import type { AppState } from '../../src/model/state.ts';
import {
  bSequence,
  closedR,
  eliminationStage,
  footnoteErrors,
  openElimination,
  whyNumbers,
} from '../../src/model/why.ts';
import { R as WHY_R } from '../../src/spline/constants.ts';
import { linearSystem } from '../../src/spline/scheme.ts';
import { denseMultipliers, gaussSolve } from '../spline/dense.ts';

const S3 = Math.sqrt(3);

// Counts full multiplier arrays (O(n) each): whyNumbers should build none (see the last test).
const fullArrays = vi.hoisted(() => ({ count: 0 }));
vi.mock('../../src/spline/multipliers.ts', async (importOriginal) => {
  const real = await importOriginal<typeof import('../../src/spline/multipliers.ts')>();
  return {
    ...real,
    shiftMultipliers: (...a: Parameters<typeof real.shiftMultipliers>) => {
      fullArrays.count += 1;
      return real.shiftMultipliers(...a);
    },
  };
});

/** The paper's naive Gaussian elimination (no pivoting) of a dense matrix: its diagonal after. */
function eliminatedDiagonal(matrix: number[][]): number[] {
  const a = matrix.map((r) => [...r]);
  for (let c = 0; c < a.length - 1; c++) {
    for (let r = c + 1; r < a.length; r++) {
      const f = a[r]![c]! / a[c]![c]!;
      for (let j = 0; j < a.length; j++) a[r]![j]! -= f * a[c]![j]!;
    }
  }
  return a.map((r, i) => r[i]!);
}

/** Multipliers of a closed curve (n + 1 control points) by a dense solve of the cyclic matrix. */
function denseClosed(n: number, k: number): Float64Array {
  const N = n + 1;
  const a = new Float64Array(N * N);
  for (let i = 0; i < N; i++) {
    a[i * N + i] = 4;
    a[i * N + ((i + 1) % N)] = 1;
    a[i * N + ((i + N - 1) % N)] = 1;
  }
  const b = new Float64Array(N);
  b[k] = 6;
  return gaussSolve(a, b, N, 1)!;
}

const state = (over: Partial<AppState> & { preset?: string }): AppState => {
  const { preset = 'fig2', ...rest } = over;
  return { ...presetState(preset)!, ...rest };
};

describe('the why panel: the paper’s numbers, computed', () => {
  it('b_i = 1, 5, 19, 71, 265, 989, 3691, … and the closed form of Appendix 1 (braces corrected)', () => {
    const b = bSequence(10);
    expect(b.slice(0, 7)).toEqual([1, 5, 19, 71, 265, 989, 3691]);
    b.forEach((v, j) => {
      const i = j + 1;
      const closed = ((1 + S3) * (2 + S3) ** (i - 1) + (1 - S3) * (2 - S3) ** (i - 1)) / 2;
      expect(closed).toBeCloseTo(v, 6);
    });
  });

  it('the footnote: 2.54e-1, 1.79e-2, 1.28e-3, 9.20e-5, 6.61e-6 to 3 significant figures', () => {
    const printed = [2.54e-1, 1.79e-2, 1.28e-3, 9.2e-5, 6.61e-6];
    const got = footnoteErrors();
    expect(got.map((f) => f.i)).toEqual([2, 3, 4, 5, 6]);
    got.forEach((f, j) => {
      expect(Number(f.error.toPrecision(3))).toBe(printed[j]);
    });
  });

  it('R_i = 1, 4, 15, 56, 209, 780 (R_i = 4R_{i−1} − R_{i−2})', () => {
    const R = closedR(6);
    [1, 4, 15, 56, 209, 780].forEach((v, j) => {
      expect(R[j]).toBeCloseTo(v, 9);
    });
  });

  it.each([3, 4, 5, 8, 12, 20])(
    'pivots of n = %i equal a dense Gaussian elimination and eq. (4)',
    (n) => {
      const e = openElimination(n, 1);
      const dense = eliminatedDiagonal(linearSystem(n, 'open').matrix);
      e.pivots.forEach((p, j) => {
        expect(p).toBeCloseTo(dense[j]!, 12);
      });
      // Eq. (4): a′_11 = 5, a′_ii = 4 − b_{i−1}/b_i, the last 5 − b_{n−2}/b_{n−1}.
      const b = bSequence(n);
      for (let i = 2; i <= n - 2; i++)
        expect(e.pivots[i - 1]).toBeCloseTo(4 - b[i - 2]! / b[i - 1]!, 12);
      if (n > 3) expect(e.pivots[n - 2]).toBeCloseTo(5 - b[n - 3]! / b[n - 2]!, 12);
      expect(e.pivots[0]).toBe(5);
    },
  );

  it('the paper may take the pivots as 2 + √3 from row 4 on: within 1e-4 of it', () => {
    const e = openElimination(20, 6);
    for (let i = 4; i <= 18; i++)
      expect(Math.abs(e.pivots[i - 1]! / (2 + S3) - 1)).toBeLessThan(1e-4);
    expect(Math.abs(e.pivots[18]! / (3 + S3) - 1)).toBeLessThan(1e-4);
    expect(Math.abs(e.pivots[1]! / (2 + S3) - 1)).toBeGreaterThan(1e-2);
  });

  it('after the elimination ΔP′_i ≈ (√3 − 2)^{i−k} ΔP_k (the sign the print drops), 0 before k', () => {
    const e = openElimination(20, 6);
    for (let i = 1; i < 6; i++) expect(e.rhs[i - 1]).toBe(0);
    for (let i = 6; i <= 19; i++) expect(e.rhs[i - 1]! / WHY_R ** (i - 6)).toBeCloseTo(1, 3);
    expect(e.rhs[6]).toBeLessThan(0);
  });

  it.each([
    [5, 1],
    [12, 6],
    [12, 2],
    [9, 8],
    [30, 4],
  ])('back substitution of n = %i, k = %i equals the dense solve', (n, k) => {
    const back = openElimination(n, k).back;
    const dense = denseMultipliers(n, k, 'paper')!;
    back.forEach((v, i) => {
      expect(v).toBeCloseTo(dense[i]!, 12);
    });
  });

  it('the elimination stages end in an upper bidiagonal matrix with the pivots and 6ΔP′', () => {
    const n = 9;
    const k = 4;
    const e = openElimination(n, k);
    const start = eliminationStage(n, k, 0);
    expect(start.map((r) => r.slice(0, n - 1))).toEqual(linearSystem(n, 'open').matrix);
    const done = eliminationStage(n, k, n - 2);
    done.forEach((row, r) => {
      expect(row[r]).toBeCloseTo(e.pivots[r]!, 12);
      expect(row[n - 1]).toBeCloseTo(6 * e.rhs[r]!, 12);
      row.slice(0, n - 1).forEach((v, c) => {
        if (c !== r && c !== r + 1) expect(v).toBe(0);
      });
    });
  });
});

describe('whyNumbers of the current curve', () => {
  it('Fig. 2 (the page opens on it): m_k against √3, ratios against √3 − 2, from the model', () => {
    const model = buildModel(state({}));
    const w = whyNumbers(model);
    expect(w.k).toBe(6);
    expect(w.assumedK).toBe(false);
    expect(w.mk).toBe(model.exact!.m[6]); // the model's own, not recomputed
    const dense = denseMultipliers(12, 6, 'paper')!;
    expect(w.mk).toBeCloseTo(dense[6]!, 12);
    expect(w.mk).toBeCloseTo(1.732049, 6);
    expect(w.mkLimit).toBeCloseTo(S3, 5);
    expect(w.ratios.map((r) => r.i)).toEqual([2, 3, 4, 5, 7, 8, 9, 10]);
    for (const r of w.ratios) {
      expect(r.ratio).toBeCloseTo(dense[r.i]! / dense[r.from]!, 12);
      expect(Math.abs(r.from - r.i)).toBe(1);
      expect(Math.abs(r.from - 6)).toBeLessThan(Math.abs(r.i - 6));
    }
    expect(w.ratios.find((r) => r.i === 7)!.ratio).toBeCloseTo(WHY_R, 3);
  });

  it('step 3: the corrected closed forms within 2e-4 of the exact, end cases near 90/71, 120/71', () => {
    const w = whyNumbers(buildModel(state({})));
    const dense = denseMultipliers(12, 6, 'paper')!;
    w.paper!.forEach((v, i) => {
      expect(Math.abs(v - dense[i]!)).toBeLessThan(2e-4);
    });
    expect(w.ends!.m1).toBeCloseTo(denseMultipliers(12, 1, 'paper')![1]!, 12);
    expect(w.ends!.m2).toBeCloseTo(denseMultipliers(12, 2, 'paper')![2]!, 12);
    expect(Math.abs(w.ends!.m1 - 90 / 71)).toBeLessThan(1e-3);
    expect(w.ends!.m1).toBeCloseTo(3 - S3, 6);
    expect(Math.abs(w.ends!.m2 - 120 / 71)).toBeLessThan(1e-2);
    expect(w.ends!.m2).toBeCloseTo(S3 - (2 * S3 - 3) * (2 - S3) ** 2, 6);
    expect(S3 - (2 * S3 - 3) * (2 - S3) ** 2).toBeCloseTo(1.69873, 5);
  });

  it('step 4: the closed curve of Fig. 3 is exactly symmetric, and matches a dense cyclic solve', () => {
    const model = buildModel(state({ preset: 'fig3' }));
    const w = whyNumbers(model);
    expect(w.curve).toBe('closed');
    expect(w.openPairs).toBeNull();
    const dense = denseClosed(11, 6);
    for (const p of w.closedPairs) {
      expect(p.plus).toBeCloseTo(dense[(6 + p.j) % 12]!, 12);
      expect(p.minus).toBeCloseTo(dense[(6 - p.j + 12) % 12]!, 12);
    }
    expect(w.mk).toBeCloseTo(dense[6]!, 12);
    expect(w.closedPairs.length).toBe(5);
    for (const p of w.closedPairs) expect(Math.abs(p.plus - p.minus)).toBeLessThan(1e-15);
    expect(w.mk).toBeCloseTo(1.732051, 6);
    // eq. (39): m_k = 3R_{n+1} / c_6, c_6 = 2R_{n+1} − R_n + (−1)^n
    const R = closedR(12);
    expect(w.mk).toBeCloseTo((3 * R[11]!) / (2 * R[11]! - R[10]! - 1), 12);
  });

  it('on an open curve off the middle: open pairs differ, the closed one of the same n does not', () => {
    const w = whyNumbers(buildModel(state({ k: 3 })));
    expect(w.k).toBe(3);
    const [p] = w.openPairs!;
    expect(Math.abs(p!.plus - p!.minus)).toBeGreaterThan(1e-4);
    for (const q of w.closedPairs) expect(q.plus).toBe(q.minus);
    const dense = denseClosed(12, 3);
    expect(w.closedPairs.length).toBe(5);
    for (const q of w.closedPairs) {
      expect(q.plus).toBeCloseTo(dense[(3 + q.j) % 13]!, 12);
      expect(q.minus).toBeCloseTo(dense[(3 - q.j + 13) % 13]!, 12);
    }
  });

  it('with no knot moved, the middle knot, said so', () => {
    const w = whyNumbers(buildModel(state({ k: null, d: [0, 0] })));
    expect(w.assumedK).toBe(true);
    expect(w.k).toBe(6);
    expect(w.mk).toBeCloseTo(denseMultipliers(12, 6, 'paper')![6]!, 12);
  });

  it('under another end condition, the paper’s ends are used (the why is about them)', () => {
    const w = whyNumbers(buildModel(state({ end: 'natural' })));
    expect(w.otherEnds).toBe(true);
    expect(w.mk).toBeCloseTo(denseMultipliers(12, 6, 'paper')![6]!, 12);
  });

  it('…and carries the curve’s own m_k beside it, for the move line (natural m₁ = 1, not 1.268)', () => {
    for (const end of ['natural', 'not-a-knot'] as const) {
      const w = whyNumbers(buildModel(state({ end, k: 1 })));
      expect(w.end).toBe(end);
      expect(w.mk).toBeCloseTo(denseMultipliers(12, 1, 'paper')![1]!, 12);
      expect(w.ownMk).toBeCloseTo(denseMultipliers(12, 1, end)![1]!, 12);
    }
    expect(whyNumbers(buildModel(state({ end: 'natural', k: 1 }))).ownMk).toBeCloseTo(1, 12);
    const paper = whyNumbers(buildModel(state({ k: 1 })));
    expect(paper.ownMk).toBe(paper.mk);
  });

  it('step 4 measures an open curve’s pairs over all of them, by the findings’ rule: k = 2 is 6.8 % off, k = 1 has none', () => {
    for (let k = 1; k <= 11; k++) {
      const w = whyNumbers(buildModel(state({ k })));
      const g = w.openSymmetry!;
      const dense = denseMultipliers(12, k, 'paper')!;
      const reach = Math.min(k - 1, 11 - k);
      let gap = 0;
      for (let j = 1; j <= reach; j++) gap = Math.max(gap, Math.abs(dense[k - j]! - dense[k + j]!));
      expect(g.reach, `k=${k}`).toBe(reach);
      expect(g.asymPct, `k=${k}`).toBeCloseTo((gap / dense[k]!) * 100, 9);
      // The findings panel's words for the same curve: "not nearly" exactly where this says so.
      const sym = findings('open', 12, k)[1]!;
      if (reach > 0 && 2 * k !== 12)
        expect(g.nearly, `k=${k}`).toBe(!sym.sentences.join(' ').includes('not nearly'));
    }
    const k2 = whyNumbers(buildModel(state({ k: 2 }))).openSymmetry!;
    expect(k2.asymPct).toBeCloseTo(6.8, 1);
    expect(k2.nearly).toBe(false);
    expect(whyNumbers(buildModel(state({ k: 1 }))).openSymmetry!.reach).toBe(0);
    expect(whyNumbers(buildModel(state({ preset: 'fig3' }))).openSymmetry).toBeNull();
  });

  it('step 3 on a closed curve: the exact column is the open system’s exact solve (a dense solve)', () => {
    const w = whyNumbers(buildModel(state({ preset: 'fig3' })));
    expect(w.curve).toBe('closed');
    const k = w.elimination!.k;
    const dense = denseMultipliers(w.n, k, 'paper')!;
    const { from, exact } = w.rows!;
    expect(from).toBe(Math.max(0, k - 5));
    expect(from + exact.length - 1).toBe(Math.min(w.n, k + 5));
    exact.forEach((v, j) => {
      expect(v).toBeCloseTo(dense[from + j]!, 12);
    });
  });

  it('step 3’s ends: m_1, m_2 of this n (dense) and their limits 3 − √3, √3 − (2√3 − 3)(2 − √3)²', () => {
    for (const preset of ['fig2', 'fig3']) {
      const w = whyNumbers(buildModel(state({ preset })));
      expect(w.ends!.m1).toBeCloseTo(denseMultipliers(w.n, 1, 'paper')![1]!, 12);
      expect(w.ends!.m2).toBeCloseTo(denseMultipliers(w.n, 2, 'paper')![2]!, 12);
      expect(w.ends!.limit1).toBeCloseTo(3 - S3, 14);
      expect(w.ends!.limit2).toBeCloseTo(S3 - (2 * S3 - 3) * (2 - S3) ** 2, 14);
    }
  });

  it('a 100,000-knot curve: no full multiplier array, only the numbers shown (each a dense-checked closed form)', () => {
    for (const over of [
      { k: null, d: [0, 0] as [number, number] },
      { end: 'natural' as const },
      { preset: 'fig3', k: 6 },
    ]) {
      const model = buildModel(state(over));
      fullArrays.count = 0;
      const w = whyNumbers(model);
      expect(fullArrays.count, JSON.stringify(over)).toBe(0);
      expect(w.closedPairs.length).toBe(5);
    }
    const n = 100000;
    const knots = new Float64Array(2 * (n - 1)).map((_, i) => (i % 2 ? Math.sin(i) : i));
    const model = buildModel(state({ knots, k: null, d: [0, 0] }));
    fullArrays.count = 0;
    const w = whyNumbers(model);
    expect(fullArrays.count).toBe(0);
    expect(w.n).toBe(n);
    expect(w.mk).toBeCloseTo(S3, 12);
    expect(w.ratios.find((r) => r.i === w.k + 1)!.ratio).toBeCloseTo(WHY_R, 12);
  });
});
