import { describe, expect, it } from 'vitest';
import {
  type ErratumId,
  errata,
  linearSystem,
  paperMultipliers,
  paperSegmentDifferences,
  printedTable,
  schemeMultipliers,
  segmentDifferences,
  shiftMultipliers,
} from '../../src/spline/index.ts';
import { expectClose } from '../helpers.ts';
import { printed } from './tables.ts';

/** Largest |a − b|. */
const maxDev = (a: ArrayLike<number>, b: ArrayLike<number>) =>
  Array.from(a, (v, i) => Math.abs(v - b[i]!)).reduce((x, y) => Math.max(x, y), 0);

describe('paperMultipliers (the paper’s closed forms, errata corrected)', () => {
  it('reproduces Table 1 as printed from eqs. (7)–(11) and (37)–(39), within the print’s own slips', () => {
    const open = paperMultipliers(12, 6, 'open')!;
    expectClose(open.slice(1, 12), printed.t1a, 2.1e-4); // printed m_5 = −0.4643, the formula gives −0.46410
    const closed = paperMultipliers(11, 6, 'closed')!;
    expectClose(closed.slice(0, 7), printed.t1b, 1e-4);
  });

  it('equals the exact solve for the closed curve (eqs. (37)–(40) are exact once the factor 3 is in)', () => {
    for (let n = 2; n <= 60; n++) {
      for (let k = 0; k <= n; k++)
        expectClose(paperMultipliers(n, k, 'closed')!, shiftMultipliers(n, k, 'closed'), 1e-13);
    }
  });

  it('stays finite past the point where (2 + √3)^n overflows', () => {
    expectClose(paperMultipliers(2000, 7, 'closed')!, shiftMultipliers(2000, 7, 'closed'), 1e-13);
  });

  it('approximates the exact open-curve solve for every k and every n it covers, near both ends too', () => {
    for (let n = 5; n <= 60; n++) {
      for (let k = 1; k <= n - 1; k++) {
        const p = paperMultipliers(n, k, 'open')!;
        const e = shiftMultipliers(n, k, 'open');
        // The paper's approximation (pivots taken as 2 + √3 from row 4 on) errs by at most 1.72e-4
        // (n = 16, k = 4); the smallest curves (n = 5…7) are no worse once c_5 is corrected.
        expectClose(p, e, 1.8e-4);
        expect(Math.sign(p[k]!)).toBe(1);
      }
    }
  });

  it('gives m_3 = 1.696435 at n = 5, k = 3 (exact 1.696429), where the printed c_5 gives 1.727285', () => {
    // c_5 = (6 − ΔQ_4)/71 with ΔQ_4 from eq. (31) at i = n − 4: exponent 2(n − 6), not 2(n − 5).
    expect(paperMultipliers(5, 3, 'open')![3]!).toBeCloseTo(1.696435, 6);
    expect(shiftMultipliers(5, 3, 'open')[3]!).toBeCloseTo(1.696429, 6);
    expect(paperMultipliers(5, 3, 'open', { c5Exponent: true })![3]!).toBeCloseTo(1.727285, 6);
  });

  it('is null where the paper gives no formula (open curves with n < 5)', () => {
    expect(paperMultipliers(4, 2, 'open')).toBeNull();
    expect(paperMultipliers(3, 1, 'open')).toBeNull();
    expect(paperSegmentDifferences(4, 2, 'open')).toBeNull();
    expect(paperMultipliers(5, 2, 'open')).not.toBeNull();
  });

  it('gives D_i of Table 2 from the formula’s m_i', () => {
    const d = paperSegmentDifferences(12, 6, 'open')!;
    expectClose(d, segmentDifferences(12, 6, 'open'), 1e-4);
    expectClose(d, printed.t2a, 2e-4);
  });
});

describe('errata', () => {
  it('lists each erratum once, with the printed and the corrected form', () => {
    const ids = errata.map((e) => e.id);
    expect(new Set(ids).size).toBe(ids.length);
    expect(ids).toEqual(
      expect.arrayContaining<ErratumId>([
        'abstract-symmetry',
        'eq7-exponent',
        'forward-elimination-sign',
        'eq19-factor',
        'c4-square',
        'eq31-exponent',
        'c5-exponent',
        'eq37-38-factor',
        'appendix1-braces',
        'sec31-aij-range',
        'sec32-q-length',
        'eq-a1-last-index',
        'appendix2-series-brace',
        'appendix2-q4-left-side',
      ]),
    );
    for (const e of errata) {
      expect(e.printed).not.toBe(e.corrected);
      expect(e.note.length).toBeGreaterThan(10);
    }
    expect(errata[0]!.id).toBe('abstract-symmetry'); // the i18n test's sample, with prose TeX
  });

  it('types ids as literals', () => {
    const id: ErratumId = 'c5-exponent';
    // @ts-expect-error — not an erratum id
    const bad: ErratumId = 'c6-exponent';
    expect([id, bad]).toHaveLength(2);
  });

  for (const e of errata) {
    it(`${e.where}: the correction matches the reference and the print does not`, () => {
      const c = e.check();
      expect(c.correctedError).toBeLessThan(c.printedError / 10);
      expect(c.printedError).toBeGreaterThan(1e-4);
      if (e.kind === 'misprint') expect(c.correctedError).toBeLessThan(2e-4);
      // A slip in an intermediate step is checked against the paper's own elimination (or by
      // counting), where the corrected step holds to rounding.
      if (e.severity === 'minor') expect(c.correctedError).toBeLessThan(1e-12);
      if (e.formula) {
        expect(c.scheme!.correctedError).toBeLessThan(1e-12);
        expect(c.scheme!.printedError).toBeGreaterThan(1e-4);
      }
    });
  }

  for (const e of errata.filter((x) => x.formula)) {
    const { curve, n: ns, ks, flag } = e.formula!;
    it(`${e.where}: at every n of its check (${ns[0]}…${ns[1]}) the print is off the paper’s scheme by > 1e-4, the correction by < 1e-12`, () => {
      for (let n = ns[0]; n <= ns[1]; n++) {
        let printedOff = 0;
        for (const k of ks(n)) {
          const scheme = schemeMultipliers(n, k, curve)!;
          printedOff = Math.max(
            printedOff,
            maxDev(paperMultipliers(n, k, curve, { [flag]: true })!, scheme),
          );
          expectClose(paperMultipliers(n, k, curve)!, scheme, 1e-12);
        }
        expect(printedOff, `n = ${n}`).toBeGreaterThan(1e-4);
      }
    });
  }

  it('stops the k = 3 checks where the print’s effect sinks under the approximation', () => {
    // Against the exact solve the k = 3 forms err by 4.6e-5 (the approximation); c_5's effect
    // at n = 8 and eq. (31)'s at n = 10 are smaller, so there they no longer show.
    const approximation = maxDev(paperMultipliers(8, 3, 'open')!, shiftMultipliers(8, 3, 'open'));
    expect(approximation).toBeGreaterThan(4e-5);
    const effect = (n: number, flag: 'c5Exponent' | 'eq31Exponent') =>
      maxDev(paperMultipliers(n, 3, 'open', { [flag]: true })!, schemeMultipliers(n, 3, 'open')!);
    expect(effect(7, 'c5Exponent')).toBeGreaterThan(approximation);
    expect(effect(8, 'c5Exponent')).toBeLessThan(approximation);
    expect(effect(9, 'eq31Exponent')).toBeGreaterThan(approximation);
    expect(effect(10, 'eq31Exponent')).toBeLessThan(approximation);
  });

  it('has the figures of the intermediate slips: App. 2’s series at i = 4, (A.1)’s last line at n = 9, k = 4', () => {
    const S = Math.sqrt(3);
    const q = 7 - 4 * S;
    const c1 = 3 + S;
    // c_i as (A.1) defines it, from the scheme: ΔQ_{n−i} = −c_i (√3 − 2)^{n−k−i+1} ΔP_k.
    const m = schemeMultipliers(20, 4, 'open')!;
    const c4 = -m[16]! / (S - 2) ** 13;
    expect(c4).toBeCloseTo(6.4635, 4);
    expect(6 * (1 + q + q ** 2 + q ** 3) * c1).toBeCloseTo(30.59, 2); // the print's brace
    expect(6 * (1 + q + q ** 2) + q ** 3 * c1).toBeCloseTo(c4, 12);
    // (A.1)'s last line with c_{n−k} = c_5 (printed) and c_{n−k−1} = c_4 (corrected), n = 9.
    const mk = schemeMultipliers(9, 4, 'open')![4]!;
    const cs = [Number.NaN, c1]; // (A.2): c_i = 6 + (7 − 4√3) c_{i−1}
    for (let i = 2; i <= 5; i++) cs.push(6 + q * cs[i - 1]!);
    expect(mk).toBeCloseTo(1.732038, 6);
    expect((2 - S) * (6 + q * cs[5]!)).toBeCloseTo(1.73205, 6);
    expect((2 - S) * (6 + q * cs[4]!)).toBeCloseTo(mk, 14);
  });

  it('counts the printed index ranges against the real systems', () => {
    const byId = (id: ErratumId) => errata.find((e) => e.id === id)!.check();
    // a_ij, i, j = 1 … n+1 has two indices too many for the (n−1)×(n−1) matrix (1).
    expect(byId('sec31-aij-range')).toMatchObject({ printedError: 2, correctedError: 0 });
    expect(linearSystem(12, 'open').matrix).toHaveLength(11);
    // [Q_−1 … Q_n] has one entry too many for the (n+1)×(n+1) matrix (35).
    expect(byId('sec32-q-length')).toMatchObject({ printedError: 1, correctedError: 0 });
    expect(linearSystem(11, 'closed').unknowns).toEqual(Array.from({ length: 12 }, (_, i) => i));
  });
});

describe('printedTable', () => {
  it('holds the paper’s tables exactly as printed, for its two examples only', () => {
    const a = printedTable(12, 6, 'open')!;
    expect(a.multipliers.slice(1, 12)).toEqual(printed.t1a);
    expect([a.multipliers[0], a.multipliers[12]]).toEqual([null, null]);
    expect(a.segments).toEqual(printed.t2a);
    const b = printedTable(11, 6, 'closed')!;
    expect(b.multipliers.slice(0, 7)).toEqual(printed.t1b);
    expect(b.segments.slice(0, 6)).toEqual(printed.t2b);
    expect(b.segments[6]).toBeNull();
    expect(printedTable(12, 5, 'open')).toBeNull();
    expect(printedTable(12, 6, 'closed')).toBeNull();
  });
});
