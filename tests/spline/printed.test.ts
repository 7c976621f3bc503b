import { describe, expect, it } from 'vitest';
import {
  differencesFromMultipliers,
  differencesFromPrinted,
  PRINTED_EXAMPLES,
  printedMultipliers,
  printedTable,
  reproduces,
  round4,
  segmentDifferences,
  table2Provenance,
} from '../../src/spline/index.ts';
import { exact, off, printed } from './tables.ts';

/** D_i by brute force: |Σ m_j x_j(t)| on a fine grid of t, an oracle independent of maxAbsCubic. */
function denseD(m: ArrayLike<number>, curve: 'open' | 'closed'): number[] {
  const count = m.length;
  const at = (i: number) =>
    m[curve === 'open' ? Math.min(Math.max(i, 0), count - 1) : (i + count) % count]!;
  const segs = curve === 'open' ? count - 3 : count;
  const first = curve === 'open' ? 1 : 0;
  return Array.from({ length: segs }, (_, j) => {
    const i = j + first;
    let best = 0;
    for (let s = 0; s <= 20000; s++) {
      const t = s / 20000;
      // The basis of Sec. 2, written out here rather than taken from src.
      const x0 = (1 - t) ** 3 / 6;
      const x1 = (3 * t ** 3 - 6 * t ** 2 + 4) / 6;
      const x2 = (-3 * t ** 3 + 3 * t ** 2 + 3 * t + 1) / 6;
      const x3 = t ** 3 / 6;
      const v = x0 * at(i - 1) + x1 * at(i) + x2 * at(i + 1) + x3 * at(i + 2);
      best = Math.max(best, Math.abs(v));
    }
    return best;
  });
}

describe('Table 2 from the printed Table 1', () => {
  const open = printedTable(12, 6, 'open')!;
  const closed = printedTable(11, 6, 'closed')!;

  it('completes Table 1 by the end conditions (open) and the symmetry about k (closed)', () => {
    const mo = Array.from(printedMultipliers(open));
    expect(mo).toEqual([printed.t1a[0], ...printed.t1a, printed.t1a[10]]);
    const mc = Array.from(printedMultipliers(closed));
    expect(mc.slice(0, 7)).toEqual(printed.t1b);
    expect(mc.slice(7)).toEqual(printed.t1b.slice(1, 6).reverse());
  });

  it('rounds to every printed D_i of Tables 2(a) and 2(b): 16 of 16', () => {
    const dOpen = differencesFromPrinted(open);
    const dClosed = differencesFromPrinted(closed);
    expect(off(dOpen, printed.t2a, 1)).toEqual([]);
    expect(off(dClosed.slice(0, 6), printed.t2b, 0)).toEqual([]);
    // The exact values miss D_2, D_3, D_4 of 2(a) and D_3 of 2(b) (NOTES.md's exact table).
    expect(off(exact.dOpen, printed.t2a, 1)).toEqual([2, 3, 4]);
    expect(off(exact.dClosed.slice(0, 6), printed.t2b, 0)).toEqual([3]);
    expect(reproduces(open, dOpen)).toEqual({ matches: 10, total: 10 });
    expect(reproduces(closed, dClosed)).toEqual({ matches: 6, total: 6 });
    expect(table2Provenance()).toEqual({
      fromPrinted: { matches: 16, total: 16 },
      exact: { matches: 12, total: 16 },
    });
  });

  it('shows the m_5 = −0.4643 slip: D_4 = 0.1368 against its mirror D_7 = 0.1367', () => {
    const d = differencesFromPrinted(open);
    expect([round4(d[3]!), round4(d[6]!)]).toEqual([0.1368, 0.1367]); // array index = i − 1
    const fixed = printedMultipliers(open);
    fixed[5] = fixed[7]!; // the mirror's −0.4641
    expect(round4(differencesFromMultipliers(fixed, 'open')[3]!)).toBe(0.1367);
    // Exactly, D_4 = D_7: the asymmetry is the print's, not the curve's.
    const e = segmentDifferences(12, 6, 'open');
    expect(Math.abs(e[3]! - e[6]!)).toBeLessThan(1e-15);
  });

  it('agrees with a dense sampling of each segment’s cubic', () => {
    for (const t of PRINTED_EXAMPLES) {
      const d = Array.from(differencesFromPrinted(t));
      const dense = denseD(printedMultipliers(t), t.curve);
      d.forEach((v, j) => {
        expect(v).toBeGreaterThanOrEqual(dense[j]! - 1e-12);
        expect(v - dense[j]!).toBeLessThan(1e-8);
      });
    }
  });
});
