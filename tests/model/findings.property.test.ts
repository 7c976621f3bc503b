// @vitest-environment happy-dom
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { describeMove } from '../../src/model/announce.ts';
import { type Finding, findings } from '../../src/model/findings.ts';
import { buildModel } from '../../src/model/model.ts';
import { ABOUT, OVERSHOOT } from '../../src/model/rules.ts';
import {
  type Curve,
  minKnots,
  nFromKnotCount,
  segmentDifferences,
  shiftMultipliers,
} from '../../src/spline/index.ts';
import { createFindingsPanel, valueText } from '../../src/view/panels/findingsPanel.ts';

// Every (curve, n ≤ 40, k): each number a finding's sentences state is checked against the exact
// multipliers and differences, its shown digits against the number, and the sentences against
// each other. The rules are restated here from the sentences' own words, not taken from src.

const S3 = Math.sqrt(3);
const RATIO = -(2 - S3);
const near = (x: number, target: number) => Math.abs(x / target - 1) <= 0.02; // "within 2%"

interface Case {
  curve: Curve;
  n: number;
  k: number;
}
const CASES: Case[] = [];
for (const curve of ['open', 'closed'] as const) {
  for (let n = nFromKnotCount(minKnots(curve), curve); n <= 40; n++) {
    const [lo, hi] = curve === 'open' ? [1, n - 1] : [0, n];
    for (let k = lo; k <= hi; k++) CASES.push({ curve, n, k });
  }
}

/** The placeholders of a template in the order the panel fills them: `{name}` in text and subscripts. */
function placeholders(template: string): { name: string; inSub: boolean }[] {
  const out: { name: string; inSub: boolean }[] = [];
  for (const m of template.matchAll(/_\{((?:[^{}]|\{\w+\})*)\}|\{(\w+)\}/g)) {
    if (m[2] !== undefined) out.push({ name: m[2], inSub: false });
    else for (const s of m[1]!.matchAll(/\{(\w+)\}/g)) out.push({ name: s[1]!, inSub: true });
  }
  return out;
}

const LIMITS = [1, 2, 3].map((j) => shiftMultipliers(120, j, 'open')[j]!); // large n, exact solve
let last: { c: Case; m: Float64Array; d: Float64Array } | null = null;

/** The exact m and D of a case, solved once per case. */
function solved(c: Case): Case & { m: Float64Array; d: Float64Array } {
  if (last?.c !== c)
    last = { c, m: shiftMultipliers(c.n, c.k, c.curve), d: segmentDifferences(c.n, c.k, c.curve) };
  return { ...c, m: last.m, d: last.d };
}

/** What each placeholder means, computed from the exact m and D of the case (not from findings.ts). */
function oracle(c: Case, f: Finding, name: string): number | number[] {
  const { curve, n, k, m, d } = solved(c);
  const N = n + 1;
  const at = (i: number) => m[curve === 'closed' ? ((i % N) + N) % N : i]!;
  const first = curve === 'open' ? 1 : 0;
  const D = (s: number) => d[s - first]!;
  const I = f.indices;
  const steps = (side: 1 | -1) => {
    const reach = curve === 'closed' ? Math.floor((N - 1) / 2) : 3;
    const out: number[] = [];
    for (let s = 1; s <= Math.min(3, reach); s++) {
      const i = k + side * s;
      if (curve === 'open' && (i < 1 || i > n - 1)) break;
      out.push(at(i) / at(i - side));
    }
    return out;
  };
  const j = curve === 'open' ? Math.min(k, n - k) : Infinity;
  const table: Record<string, () => number | number[]> = {
    k: () => k,
    mk: () => m[k]!,
    sqrt3: () => S3,
    off: () => Math.abs(m[k]! / S3 - 1) * 100,
    j: () => j,
    printed: () => [90 / 71, 120 / 71, 1.73][j - 1]!,
    pnum: () => [90, 120][j - 1]!,
    pden: () => 71,
    limit: () => LIMITS[j - 1]!,
    asym: () => {
      const reach = curve === 'closed' ? Math.floor(N / 2) : Math.min(k - 1, n - 1 - k);
      let a = 0;
      for (let i = 1; i <= reach; i++) a = Math.max(a, Math.abs(at(k - i) - at(k + i)));
      return a;
    },
    asymPct: () => ((table.asym!() as number) / m[k]!) * 100,
    ileft: () => I.ileft!,
    iright: () => 2 * k - I.ileft!,
    mleft: () => at(I.ileft!),
    mright: () => at(I.iright!),
    expected: () => RATIO,
    right: () => steps(1),
    left: () => steps(-1),
    firstI: () => 1,
    firstRatio: () => -1 / 5,
    lastI: () => n - 1,
    lastRatio: () => -1 / 5,
    farI: () => (k + (N - 1) / 2) % N,
    farJ: () => (k - (N - 1) / 2 + N) % N,
    farRatio: () => -1 / 5,
    nearOppositeI: () => (k + N / 2 - 1) % N,
    nearOppositeJ: () => (k - N / 2 + 1 + N) % N,
    opposite: () => (k + N / 2) % N,
    nearOppositeRatio: () => -2 / 7,
    sleft: () => (curve === 'closed' ? (k - 3 + N) % N : k - 3),
    sright: () => (curve === 'closed' ? (k + 2) % N : k + 2),
    dleft: () => D(I.sleft!),
    dright: () => D(I.sright!),
    smax: () => first + d.indexOf(Math.max(...d)),
    snext: () => (curve === 'closed' ? (I.smax! + 1) % N : I.smax! + 1),
    overshoot: () => Math.max(...d) - 1,
  };
  const fn = table[name];
  if (!fn) throw new Error(`no oracle for {${name}}`);
  return fn();
}

/** A shown number back to a value, and half a unit in its last shown digit. */
function parse(text: string): { v: number; half: number } {
  const t = text.replace(/−/g, '-').trim();
  const v = Number(t);
  expect(Number.isFinite(v), `"${text}" is a number`).toBe(true);
  const [mant, exp] = t.split('e');
  const decimals = mant!.includes('.') ? mant!.split('.')[1]!.length : 0;
  return { v, half: 0.5 * 10 ** (-decimals + (exp ? Number(exp) : 0)) };
}

const counts = { cases: 0, sentences: 0, numbers: 0, shown: 0 };

describe('the findings, for every curve with n ≤ 40 and every k', () => {
  it('state only numbers the exact solve gives, shown to the digits they have', {
    timeout: 60_000,
  }, () => {
    for (const c of CASES) {
      counts.cases++;
      for (const f of findings(c.curve, c.n, c.k)) {
        for (const sentence of f.sentences) {
          counts.sentences++;
          for (const { name, inSub } of placeholders(sentence)) {
            const where = `${c.curve} n=${c.n} k=${c.k} ${f.id} {${name}}`;
            const stated = name in f.indices ? f.indices[name]! : f.values[name]!;
            const truth = oracle(c, f, name);
            const a = typeof stated === 'number' ? [stated] : [...stated];
            const b = typeof truth === 'number' ? [truth] : truth;
            expect(a.length, where).toBe(b.length);
            a.forEach((v, i) => {
              counts.numbers++;
              const tol = 1e-12 * Math.max(1, Math.abs(b[i]!));
              expect(Math.abs(v - b[i]!), where).toBeLessThanOrEqual(tol);
            });
            if (inSub || a.length === 0) continue; // subscripts are indices, shown as integers
            const shown = valueText(f, name);
            const parts = typeof stated === 'number' ? [shown] : shown.split(', ');
            parts.forEach((p, i) => {
              counts.shown++;
              const { v, half } = parse(p);
              expect(Math.abs(v - a[i]!), `${where} shown "${p}"`).toBeLessThanOrEqual(
                half * 1.0001,
              );
            });
            // No false precision: the paper's "≈ 1.73" has two decimals.
            if (f.decimals[name] !== undefined) expect(shown).toBe(a[0]!.toFixed(f.decimals[name]));
          }
        }
      }
    }
    expect(counts.cases).toBe(CASES.length);
    console.info(
      `findings property: ${counts.cases} cases, ${counts.sentences} sentences, ` +
        `${counts.numbers} numbers checked against the solve, ${counts.shown} shown numbers checked`,
    );
  });

  it('are drawn by the panel with exactly those numbers (every case with n ≤ 12)', {
    timeout: 60_000,
  }, () => {
    const panel = createFindingsPanel(document.createElement('div'));
    for (const c of CASES.filter((c) => c.n <= 12)) {
      panel.update(c.curve, c.n, c.k);
      for (const f of findings(c.curve, c.n, c.k)) {
        const li = panel.element.querySelector(`[data-testid="finding-${f.id}"]`)!;
        const spans = [...li.querySelectorAll('.ks-finding-text > .ks-value')].map(
          (s) => s.textContent,
        );
        const expected = f.sentences.flatMap((t) =>
          placeholders(t)
            .filter((p) => !p.inSub)
            .map((p) => valueText(f, p.name)),
        );
        expect(spans, `${c.curve} n=${c.n} k=${c.k} ${f.id}`).toEqual(expected);
      }
    }
  });

  it('never contradict one another, nor the announcement', { timeout: 120_000 }, () => {
    let steps = 0;
    let special = 0;
    for (const c of CASES) {
      const [centre, symmetry, ratio, falloff] = findings(c.curve, c.n, c.k);
      const S = (f: Finding) => f.sentences.join(' ');
      const m = shiftMultipliers(c.n, c.k, c.curve);
      const where = `${c.curve} n=${c.n} k=${c.k}`;
      // Finding 1: "about √3" (and its formula) exactly where the rule holds.
      const j = c.curve === 'open' ? Math.min(c.k, c.n - c.k) : Infinity;
      const aboutS3 = j > 3 && near(m[c.k]!, S3);
      const claims = S(centre!).includes('about √3 =') && !S(centre!).includes('not yet');
      expect(claims, where).toBe(aboutS3);
      expect(centre!.formulas.includes('centre'), where).toBe(aboutS3);
      expect(m[c.k]!, where).toBeGreaterThan(0); // "moves the same way"
      // The announcement says "about √3" by the same rule.
      const knots = Array.from({ length: (c.curve === 'open' ? c.n - 1 : c.n + 1) * 2 }, (_, i) =>
        i % 2 ? 40 * Math.sin(i) : 30 * (i >> 1),
      );
      const model = buildModel({
        curve: c.curve,
        knots: Float64Array.from(knots),
        k: c.k,
        d: [3, 4],
      });
      expect(describeMove(model).includes('about √3'), where).toBe(aboutS3);
      // Finding 2: "exactly", "nearly" and "not nearly" by the stated rule.
      const sy = S(symmetry!);
      if (symmetry!.applies) {
        const pct = symmetry!.values.asymPct as number;
        if (symmetry!.flags.exact) expect(pct, where).toBeLessThan(1e-12);
        else if (sy.includes('not nearly')) expect(pct, where).toBeGreaterThan(ABOUT * 100);
        else {
          expect(sy, where).toContain('nearly symmetrically');
          expect(pct, where).toBeLessThanOrEqual(ABOUT * 100);
        }
      }
      // Finding 3: every step flips the sign and shrinks; "about" only for the steps not named.
      const r = ratio!;
      const listed = [...(r.values.right as number[]), ...(r.values.left as number[])];
      steps += listed.length;
      for (const x of listed) {
        expect(x, where).toBeLessThan(0);
        expect(Math.abs(x), where).toBeLessThan(1);
      }
      const named = Object.keys(r.values).filter((n) => n.endsWith('Ratio'));
      special += named.length;
      const namedValues = named.map((n) => r.values[n] as number);
      for (const v of namedValues)
        expect(near(v, RATIO), `${where} a named step is no "about" one`).toBe(false);
      // Steps not named are about −(2 − √3); a named value may stand for a mirrored pair.
      const unnamed = listed.filter((x) => !namedValues.some((v) => Math.abs(v - x) < 1e-12));
      for (const x of unnamed) expect(near(x, RATIO), `${where} step ${x}`).toBe(true);
      const rs = S(r);
      if (rs.includes('Each is about')) expect(named, where).toHaveLength(0);
      if (rs.includes('The others are about'))
        expect(unnamed.length * named.length, where).toBeGreaterThan(0);
      if (unnamed.length > 0)
        expect(/Each is about|The others are about/.test(rs), where).toBe(true);
      // Finding 4: no segment named twice, "below 4%" true, its formula only with it, overshoot visible.
      const f4 = falloff!;
      if (f4.indices.sleft !== undefined && f4.indices.sright !== undefined)
        expect(f4.indices.sleft, where).not.toBe(f4.indices.sright);
      const shown = ['dleft', 'dright']
        .filter((n) => n in f4.values)
        .map((n) => f4.values[n] as number);
      const fs = S(f4);
      if (fs.includes('is below 4%')) for (const v of shown) expect(v, where).toBeLessThan(0.04);
      if (fs.includes('not below 4%'))
        expect(
          shown.some((v) => v >= 0.04),
          where,
        ).toBe(true);
      expect(f4.formulas.includes('threeAway'), where).toBe(fs.includes('is below 4%'));
      const dmax = Math.max(...segmentDifferences(c.n, c.k, c.curve));
      expect(fs.includes('overshoots'), where).toBe(dmax - 1 >= OVERSHOOT);
      expect(f4.values.excess, where).toBe(dmax - 1);
    }
    console.info(
      `findings property: ${steps} listed steps, ${special} named as not about −(2 − √3)`,
    );
  });

  it('hold for random knots and moves too (seeded): the announcement agrees with the panel', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...CASES),
        fc.array(fc.double({ min: -500, max: 500, noNaN: true }), { minLength: 82, maxLength: 82 }),
        fc.tuple(
          fc.double({ min: -50, max: 50, noNaN: true }),
          fc.double({ min: 1, max: 50, noNaN: true }),
        ),
        (c, coords, d) => {
          const count = (c.curve === 'open' ? c.n - 1 : c.n + 1) * 2;
          const model = buildModel({
            curve: c.curve,
            knots: Float64Array.from(coords.slice(0, count)),
            k: c.k,
            d,
          });
          const centre = findings(c.curve, c.n, c.k)[0]!;
          expect(describeMove(model).includes('about √3')).toBe(centre.flags.aboutSqrt3);
        },
      ),
      { seed: 1987, numRuns: 300 },
    );
  });
});
