import { describe, expect, it } from 'vitest';
import { enParts } from '../../src/i18n/all.ts';
import { type Finding, findings } from '../../src/model/findings.ts';
import { FORMULAS } from '../../src/model/formulas.ts';
import { aboutSqrt3 } from '../../src/model/rules.ts';
import { type Curve, SplineError } from '../../src/spline/index.ts';
import { denseMatrix, denseSolve } from '../helpers.ts';

const S3 = Math.sqrt(3);

/** m_0 … m_n by the dense Gaussian-elimination oracle: 6 A⁻¹ e_k, open ends doubled. */
function denseM(n: number, k: number, curve: Curve): number[] {
  const a = denseMatrix(n, curve);
  const row = curve === 'open' ? k - 1 : k;
  const x = denseSolve(
    a,
    a.map((_, i) => (i === row ? 6 : 0)),
  );
  return curve === 'open' ? [x[0]!, ...x, x[x.length - 1]!] : x;
}

function get(curve: Curve, n: number, k: number, id: Finding['id']): Finding {
  return findings(curve, n, k).find((f) => f.id === id)!;
}

const num = (f: Finding, name: string) => f.values[name] as number;
const list = (f: Finding, name: string) => f.values[name] as readonly number[];

describe('finding 1: the moved knot’s control point', () => {
  it('moves √3 times as far in the middle (Table 1(a), exact m_6 = 1.732049)', () => {
    const f = get('open', 12, 6, 'centre');
    expect(num(f, 'mk')).toBeCloseTo(1.732049, 6);
    expect(num(f, 'mk')).toBeCloseTo(denseM(12, 6, 'open')[6]!, 12);
    expect(f.flags.sameWay).toBe(true);
    expect(f.formulas).toContain('centre');
  });

  it('states the end cases k = 1, 2, 3 against their large-n limits', () => {
    const k1 = get('open', 200, 1, 'centre');
    expect(num(k1, 'mk')).toBeCloseTo(3 - S3, 12);
    expect(num(k1, 'limit')).toBeCloseTo(3 - S3, 14);
    expect(num(k1, 'printed')).toBe(90 / 71);
    expect(k1.erratum).toBe('k1-limit');
    const k2 = get('open', 200, 2, 'centre');
    expect(num(k2, 'mk')).toBeCloseTo(1.69873, 6);
    expect(num(k2, 'printed')).toBe(120 / 71);
    const k3 = get('open', 200, 3, 'centre');
    expect(num(k3, 'printed')).toBe(1.73);
    expect(num(k3, 'mk')).toBeCloseTo(denseM(40, 3, 'open')[3]!, 12);
    expect(k3.formulas).toEqual(['shift', 'end3Printed', 'end3Limit']);
  });

  it('treats the mirror knots n − 1, n − 2 like k = 1, 2', () => {
    const f = get('open', 200, 198, 'centre');
    expect(f.indices.j).toBe(2);
    expect(num(f, 'mk')).toBeCloseTo(num(get('open', 200, 2, 'centre'), 'mk'), 12);
    expect(f.sentences[0]).not.toBe(get('open', 200, 2, 'centre').sentences[0]);
  });
});

describe('finding 2: symmetry', () => {
  it('is exact for the middle knot of an open curve', () => {
    const f = get('open', 12, 6, 'symmetry');
    expect(num(f, 'asym')).toBe(0);
    expect(f.flags.exact).toBe(true);
  });

  it('is only near for an off-centre knot, and matches the dense solve', () => {
    const f = get('open', 12, 4, 'symmetry');
    const m = denseM(12, 4, 'open');
    const oracle = Math.max(...[1, 2, 3].map((i) => Math.abs(m[4 - i]! - m[4 + i]!)));
    expect(num(f, 'asym')).toBeGreaterThan(1e-3);
    expect(num(f, 'asym')).toBeCloseTo(oracle, 12);
    expect(f.formulas).toEqual(['nearlySymmetric']);
    expect(f.erratum).toBe('abstract-symmetry');
  });

  it('is exact for a closed curve', () => {
    const f = get('closed', 11, 6, 'symmetry');
    expect(num(f, 'asym')).toBeLessThan(1e-15);
    expect(f.flags.exact).toBe(true);
  });
});

describe('finding 3: each step multiplies by −(2 − √3)', () => {
  it('holds within 1e-3 for n = 60, k = 30, with alternating signs', () => {
    const f = get('open', 60, 30, 'ratio');
    const m = denseM(60, 30, 'open');
    expect(list(f, 'right')).toHaveLength(3);
    expect(list(f, 'left')).toHaveLength(3);
    for (const r of [...list(f, 'right'), ...list(f, 'left')])
      expect(Math.abs(r + 0.2679)).toBeLessThan(1e-3);
    expect(list(f, 'right')[1]).toBeCloseTo(m[32]! / m[31]!, 10);
    expect(list(f, 'left')[0]).toBeCloseTo(m[29]! / m[30]!, 10);
    expect(num(f, 'expected')).toBeCloseTo(-0.267949, 6);
  });

  it('has one side only at an open end', () => {
    const f = get('open', 12, 1, 'ratio');
    expect(list(f, 'left')).toHaveLength(0);
    expect(list(f, 'right')).toHaveLength(3);
  });
});

describe('finding 4: D_i falls off', () => {
  it('is below 4% three segments away in the paper’s examples (Table 2)', () => {
    const open = get('open', 12, 6, 'falloff');
    expect(open.indices).toMatchObject({ sleft: 3, sright: 8 });
    expect(num(open, 'dleft')).toBeCloseTo(0.03664, 5);
    expect(num(open, 'dright')).toBeCloseTo(0.03664, 5);
    expect(open.flags.below).toBe(true);
    const closed = get('closed', 11, 6, 'falloff');
    expect(closed.indices).toMatchObject({ sleft: 3, sright: 8 });
    expect(num(closed, 'dleft')).toBeCloseTo(0.036627, 6);
    expect(closed.flags.below).toBe(true);
    expect(closed.flags.overshoots).toBe(false);
  });

  it('reports the overshoot of open n = 15, k = 2 (D_1 = 1.0004), checked by sampling', () => {
    const f = get('open', 15, 2, 'falloff');
    expect(f.flags.overshoots).toBe(true);
    expect(f.indices).toMatchObject({ smax: 1, snext: 2 });
    expect(num(f, 'dmax')).toBeCloseTo(1.0004, 4);
    // Segment 1 moves by Σ m_j x_j(t) with Q_0 … Q_3; sample it independently of the exact max.
    const [a, b, c, d] = denseM(15, 2, 'open');
    let sampled = 0;
    for (let s = 0; s <= 1000; s++) {
      const t = s / 1000;
      const x = [
        (1 - t) ** 3,
        3 * t ** 3 - 6 * t ** 2 + 4,
        -3 * t ** 3 + 3 * t ** 2 + 3 * t + 1,
        t ** 3,
      ];
      sampled = Math.max(sampled, Math.abs(a! * x[0]! + b! * x[1]! + c! * x[2]! + d! * x[3]!) / 6);
    }
    expect(sampled).toBeGreaterThan(1.0003);
    expect(num(f, 'overshoot')).toBeCloseTo(sampled - 1, 6);
  });
});

describe('every curve, however small', () => {
  const cases: [Curve, number, number][] = [];
  for (const n of [3, 4, 5, 6, 7, 12]) for (let k = 1; k <= n - 1; k++) cases.push(['open', n, k]);
  for (const n of [2, 3, 4, 5, 11]) for (let k = 0; k <= n; k++) cases.push(['closed', n, k]);

  it.each(cases)('%s n = %i k = %i: four findings, every placeholder filled', (curve, n, k) => {
    const all = findings(curve, n, k);
    expect(all.map((f) => f.id)).toEqual(['centre', 'symmetry', 'ratio', 'falloff']);
    for (const f of all) {
      for (const s of f.sentences) {
        // As the panel reads them: `_{…}` is a subscript whose `{name}`s are numbers too.
        const flat = s.replace(/_\{((?:[^{}]|\{\w+\})*)\}/g, '$1');
        for (const [, name] of flat.matchAll(/\{(\w+)\}/g)) {
          expect(name! in f.values || name! in f.indices, `${f.id}: {${name}}`).toBe(true);
        }
      }
      for (const name of f.main) expect(f.values).toHaveProperty(name);
      for (const name of f.formulas) expect(FORMULAS).toHaveProperty(name);
    }
  });

  it('says which findings do not apply to the smallest curves', () => {
    expect(get('open', 3, 1, 'falloff').applies).toBe(false);
    expect(get('open', 3, 1, 'symmetry').applies).toBe(false);
    expect(get('closed', 2, 0, 'falloff').applies).toBe(false);
    expect(get('closed', 2, 0, 'ratio').applies).toBe(true);
  });

  it('rejects a knot that does not exist', () => {
    expect(() => findings('open', 12, 0)).toThrow(SplineError);
    expect(() => findings('closed', 11, 12)).toThrow(SplineError);
  });
});

describe('issue 13, part 4: sentences true for every curve', () => {
  it('names the −1/5 step into Q_1 (open) and across an odd loop, and why', () => {
    const open = get('open', 12, 3, 'ratio');
    expect(list(open, 'left')).toEqual([expect.closeTo(-5 / 19, 12), expect.closeTo(-1 / 5, 12)]);
    expect(open.sentences).toContain(enParts.findings.ratio.first);
    expect(open.indices.firstI).toBe(1);
    const loop = get('closed', 6, 3, 'ratio');
    expect(list(loop, 'right').map((x) => x.toFixed(4))).toEqual(['-0.2676', '-0.2632', '-0.2000']);
    expect(loop.sentences).toContain(enParts.findings.ratio.far);
    expect([loop.indices.farI, loop.indices.farJ]).toEqual([6, 0]);
    expect(num(loop, 'farRatio')).toBeCloseTo(-0.2, 12);
    // An even loop: the step next to the point opposite k is −2/7.
    const even = get('closed', 3, 1, 'ratio');
    expect(num(even, 'nearOppositeRatio')).toBeCloseTo(-2 / 7, 12);
    expect(even.sentences).not.toContain(enParts.findings.ratio.othersAbout);
  });

  it('calls k = 2 not nearly symmetric (m_1 = −0.340 against m_3 = −0.455), k = 4 nearly', () => {
    const k2 = get('open', 20, 2, 'symmetry');
    expect(k2.flags.nearly).toBe(false);
    expect(k2.sentences[0]).toBe(enParts.findings.symmetry.lopsided);
    expect([num(k2, 'mleft'), num(k2, 'mright')].map((x) => x.toFixed(3))).toEqual([
      '-0.340',
      '-0.455',
    ]);
    const k4 = get('open', 20, 4, 'symmetry');
    expect(k4.flags.nearly).toBe(true);
    expect(num(k4, 'asymPct')).toBeLessThan(2);
  });

  it('reports no invisible overshoot (n = 12, k = 5: 1 + 5.1e−11), but keeps its exact excess', () => {
    const f = get('open', 12, 5, 'falloff');
    expect(f.flags.overshoots).toBe(false);
    expect(num(f, 'excess')).toBeGreaterThan(4e-11);
    expect(num(f, 'excess')).toBeLessThan(6e-11);
    expect(f.sentences).not.toContain(enParts.findings.falloff.overshoot);
    expect(get('open', 15, 2, 'falloff').flags.overshoots).toBe(true);
  });

  it('gives the paper’s “≈ 1.73” its two decimals, and 90/71 as a fraction', () => {
    const k3 = get('open', 12, 3, 'centre');
    expect(k3.decimals.printed).toBe(2);
    expect(k3.sentences).toContain(enParts.findings.centre.printedDecimal);
    const k1 = get('open', 12, 1, 'centre');
    expect(k1.indices).toMatchObject({ pnum: 90, pden: 71 });
  });

  it('names the one third segment of a 5-segment loop once, with no “< 0.04” beside “not below”', () => {
    const f = get('closed', 4, 2, 'falloff');
    expect(f.sentences[0]).toBe(enParts.findings.falloff.same);
    expect(f.indices.sright).toBeUndefined();
    expect(f.flags.below).toBe(false);
    expect(f.formulas).not.toContain('threeAway');
    expect(get('open', 12, 6, 'falloff').formulas).toContain('threeAway');
  });

  it('does not call m = 1.6667 (closed n = 2) about √3, by the rule the announcement shares', () => {
    const f = get('closed', 2, 0, 'centre');
    expect(num(f, 'mk')).toBeCloseTo(5 / 3, 12);
    expect(f.flags.aboutSqrt3).toBe(false);
    expect(aboutSqrt3('closed', 2, 0, 5 / 3)).toBe(false);
    expect(aboutSqrt3('closed', 11, 6, get('closed', 11, 6, 'centre').values.mk as number)).toBe(
      true,
    );
  });
});
