import { describe, expect, it } from 'vitest';
import { enDegreeFindings } from '../../src/i18n/degrees/en.ts';
import { jaDegreeFindings } from '../../src/i18n/degrees/ja.ts';
import {
  degreeFindings,
  degreeLimit,
  degreeRatio,
  longRatios,
  longReach,
  REACH,
} from '../../src/model/degreeFindings.ts';
import type { Finding } from '../../src/model/findings.ts';
import type { AppState } from '../../src/model/state.ts';
import { restate } from '../../src/parts/findings/restate.ts';
import { valueText } from '../../src/view/panels/findingsPanel.ts';
import { fixture, knotsOf, paperK } from '../spline/scipyFixture.ts';

// Issue 27: beyond the paper's uniform cubic the findings speak of the degree's own numbers.
// Oracles: scipy's multipliers (dense solves of make_interp_spline's collocation matrix, in
// tests/spline/fixtures/scipy-degrees.json) and the closed forms λ₂ = 2√2 − 3, λ₃ = √3 − 2,
// m = √2 and √3 of the long quadratic and cubic.

const byId = (list: readonly Finding[], id: string) => list.find((f) => f.id === id)!;
const num = (f: Finding, name: string) => f.values[name] as number;
const list = (f: Finding, name: string) => f.values[name] as readonly number[];

/** The fixture's cases the restated findings are for: every one but the paper's uniform cubic. */
const cases = fixture.multipliers.filter(
  (c) =>
    !(c.degree === 3 && c.spacing === 'uniform') &&
    (c.curve === 'closed' ? c.end === 'mid' : c.end === 'not-a-knot'),
);

/** A loop of `count` knots on the unit circle (uniform multipliers depend on the count alone). */
const circle = (count: number) =>
  Float64Array.from({ length: 2 * count }, (_, i) =>
    (i % 2 ? Math.sin : Math.cos)((2 * Math.PI * Math.floor(i / 2)) / count),
  );

function stateOf(c: (typeof cases)[number]): AppState {
  const own = fixture.knots[c.curve][String(c.count)];
  if (!own && c.spacing !== 'uniform') throw new Error(`no knots for ${c.curve} ${c.count}`);
  return {
    curve: c.curve,
    knots: own ? knotsOf(c) : circle(c.count),
    k: paperK(c),
    d: [0, 0],
    degree: c.degree,
    spacing: c.spacing,
    ...(c.curve === 'open' ? { end: 'not-a-knot' as const } : {}),
  };
}

describe('the long uniform curve of each degree', () => {
  it('has the closed forms at degree 2 and 3, and |λ| grows with the degree', () => {
    expect(degreeRatio(2)).toBeCloseTo(2 * Math.SQRT2 - 3, 14);
    expect(degreeRatio(3)).toBeCloseTo(Math.sqrt(3) - 2, 14);
    expect(degreeLimit(2)).toBeCloseTo(Math.SQRT2, 13);
    expect(degreeLimit(3)).toBeCloseTo(Math.sqrt(3), 13);
    for (const r of [...longRatios(2), ...longRatios(3)])
      expect([degreeRatio(2), degreeRatio(3)].some((l) => Math.abs(r - l) < 1e-13)).toBe(true);
    const mags = ([2, 3, 4, 5] as const).map((d) => Math.abs(degreeRatio(d)));
    expect(mags).toEqual([...mags].sort((a, b) => a - b));
    // The second root of degree 4 and 5 shows in the first ratios and fades.
    for (const d of [4, 5] as const) {
      const r = longRatios(d, 8);
      expect(Math.abs(r[0]! / degreeRatio(d) - 1)).toBeGreaterThan(0.02);
      expect(r[7]!).toBeCloseTo(degreeRatio(d), 6);
    }
    expect(([2, 3, 4, 5] as const).map(longReach)).toEqual([2, 3, 5, 6]);
  });
});

describe('degreeFindings against scipy’s multipliers', () => {
  it('states m_k, the ratios and the reach of scipy’s column, for every degree and spacing', () => {
    expect(cases.length).toBeGreaterThan(60);
    for (const c of cases) {
      const label = `${c.curve} d${c.degree} ${c.spacing} n${c.count} k${c.k}`;
      const found = restate(stateOf(c), paperK(c), enDegreeFindings);
      expect(found, label).not.toBeNull();
      const m = c.m;
      const j = c.k; // the fixture's column is labelled by knot (0-based), as Q_k belongs to P_k
      const centre = byId(found!, 'degree-centre');
      expect(Math.abs(num(centre, 'mk') - m[j]!), label).toBeLessThan(1e-9 * Math.abs(m[j]!));
      const ratio = byId(found!, 'degree-ratio');
      const right = ratio.applies ? list(ratio, 'right') : [];
      right.forEach((r, i) => {
        const want = m[(j + i + 1) % m.length]! / m[(j + i) % m.length]!;
        expect(Math.abs(r - want), `${label} right ${i}`).toBeLessThanOrEqual(
          1e-8 * Math.abs(want) + 1e-12,
        );
      });
      // The reach: the farthest control point (the shorter way round a loop) moving ≥ 1 %.
      let reach = 0;
      m.forEach((v, i) => {
        const d = Math.abs(i - j);
        if (Math.abs(v) >= REACH)
          reach = Math.max(reach, c.curve === 'closed' ? Math.min(d, m.length - d) : d);
      });
      expect(byId(found!, 'degree-reach').indices.reach, label).toBe(reach);
    }
  });

  it('on a long uniform loop finds the degree’s own value and ratios, “about” within 2 %', () => {
    for (const c of cases.filter((c) => c.curve === 'closed' && c.count === 1000)) {
      const found = restate(stateOf(c), paperK(c), enDegreeFindings)!;
      const centre = byId(found, 'degree-centre');
      expect(num(centre, 'mk')).toBeCloseTo(degreeLimit(c.degree), 10);
      expect(centre.flags.about).toBe(true);
      const ratio = byId(found, 'degree-ratio');
      expect(ratio.flags.about).toBe(true);
      expect(ratio.flags.flips).toBe(true);
      expect(num(ratio, 'expected')).toBe(degreeRatio(c.degree));
      expect(ratio.sentences[1]).toBe(
        c.degree >= 4 ? enDegreeFindings.ratio.aboutTwo : enDegreeFindings.ratio.about,
      );
      const reach = byId(found, 'degree-reach');
      expect(reach.indices.reach).toBe(longReach(c.degree));
      expect(reach.sentences[1]).toBe(
        c.degree < 3 ? enDegreeFindings.reach.more : enDegreeFindings.reach.less,
      );
    }
  });

  it('with chord or centripetal spacing says the ratio is not one number, from lo to hi', () => {
    const uneven = cases.filter((c) => c.spacing !== 'uniform');
    expect(uneven.length).toBe(16);
    for (const c of uneven) {
      const ratio = byId(restate(stateOf(c), paperK(c), enDegreeFindings)!, 'degree-ratio');
      if (ratio.flags.about) continue; // a curve may happen to be near-uniform
      expect(ratio.sentences[1]).toBe(enDegreeFindings.ratio.spacing(c.spacing));
      const shown = [...list(ratio, 'right'), ...list(ratio, 'left')];
      expect(num(ratio, 'lo')).toBe(Math.min(...shown));
      expect(num(ratio, 'hi')).toBe(Math.max(...shown));
    }
    expect(
      uneven.some(
        (c) => !byId(restate(stateOf(c), paperK(c), enDegreeFindings)!, 'degree-ratio').flags.about,
      ),
    ).toBe(true);
  });

  it('fills every placeholder of every sentence, in both languages', () => {
    for (const c of cases)
      for (const S of [enDegreeFindings, jaDegreeFindings]) {
        for (const f of restate(stateOf(c), paperK(c), S)!)
          for (const sentence of f.sentences)
            for (const [, name] of sentence.matchAll(/\{(\w+)\}/g))
              expect(() => valueText(f, name!), `${f.id} {${name}}`).not.toThrow();
      }
  });

  it('gives null where the state cannot be solved (too few knots for the degree)', () => {
    const s: AppState = {
      curve: 'open',
      knots: Float64Array.of(0, 0, 1, 1, 2, 0),
      k: 2,
      d: [0, 0],
      degree: 5,
    };
    expect(restate(s, 2, enDegreeFindings)).toBeNull();
  });

  it('refuses a knot without a control point', () => {
    expect(() =>
      degreeFindings({
        degree: 2,
        spacing: 'uniform',
        curve: 'open',
        k: 9,
        multipliers: new Float64Array(5),
        firstLabel: 1,
      }),
    ).toThrow(RangeError);
  });
});
