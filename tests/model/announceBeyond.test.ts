import { describe, expect, it } from 'vitest';
import { enDegreeFindings } from '../../src/i18n/degrees/en.ts';
import { jaDegreeFindings } from '../../src/i18n/degrees/ja.ts';
import { en } from '../../src/i18n/index.ts';
import { ja } from '../../src/i18n/ja.ts';
import { describeBeyondMove } from '../../src/model/announceBeyond.ts';
import { buildBeyond } from '../../src/model/beyond.ts';
import { presetState } from '../../src/model/presets.ts';
import type { AppState } from '../../src/model/state.ts';
import { restate } from '../../src/parts/findings/restate.ts';
import { valueText } from '../../src/view/panels/findingsPanel.ts';
import { fixture, knotsOf, paperK } from '../spline/scipyFixture.ts';

// Issue 27: beyond the paper's uniform cubic the caption under the figure (and the aria-live
// region) speaks of the curve the figure draws, never the cubic model's √3 and −0.268. With
// uniform spacing the move is linear, so its numbers are scipy's multipliers (the fixture);
// with chord or centripetal spacing they are the re-solved curve's (respline, the figure's).

const D: [number, number] = [1.5, -0.8];
const dist = Math.hypot(...D);
const signed = (v: number) => `${v >= 0 ? '+' : '−'}${Math.abs(v).toFixed(3)}`;
const minus = (v: number) => v.toFixed(3).replace('-', '−');

const uniform = fixture.multipliers.filter(
  (c) =>
    c.spacing === 'uniform' &&
    c.degree !== 3 &&
    c.count <= 40 &&
    (c.curve === 'closed' || fixture.knots.open[String(c.count)] !== undefined) &&
    (c.curve === 'closed' ? c.end === 'mid' : c.end === 'not-a-knot'),
);

/** A loop of `count` knots on the unit circle (uniform multipliers depend on the count alone). */
const circle = (count: number) =>
  Float64Array.from({ length: 2 * count }, (_, i) =>
    (i % 2 ? Math.sin : Math.cos)((2 * Math.PI * Math.floor(i / 2)) / count),
  );

function stateOf(c: (typeof uniform)[number], d = D): AppState {
  return {
    curve: c.curve,
    knots: fixture.knots[c.curve][String(c.count)] ? knotsOf(c) : circle(c.count),
    k: paperK(c),
    d,
    degree: c.degree,
    spacing: c.spacing,
    ...(c.curve === 'open' ? { end: 'not-a-knot' as const } : {}),
  };
}

describe('describeBeyondMove', () => {
  it('with uniform spacing states scipy’s m_k and its step-by-step ratios, never √3', () => {
    expect(uniform.length).toBeGreaterThan(10);
    for (const c of uniform) {
      const label = `${c.curve} d${c.degree} n${c.count} k${c.k}`;
      const k = paperK(c);
      const text = describeBeyondMove(stateOf(c))!;
      const m = c.m;
      const j = c.k; // Q_k belongs to P_k (the fixture's column is labelled by knot)
      expect(text, label).toContain(
        en.announce.moved(
          k,
          dist.toFixed(2),
          (Math.abs(m[j]!) * dist).toFixed(2),
          m[j]!.toFixed(3),
          false,
        ),
      );
      expect(text, label).not.toMatch(/√3|about −0\.268/);
      // The neighbours on one side or the other: scipy's ΔQ and the ratios between them.
      const count = m.length;
      const at = (i: number) => m[c.curve === 'closed' ? ((i % count) + count) % count : i]!;
      const sides = [1, -1].map((side) => {
        const room =
          c.curve === 'closed' ? Math.floor((count - 1) / 2) : side > 0 ? count - 1 - j : j;
        const steps = Math.min(3, room);
        const v = Array.from({ length: steps + 1 }, (_, t) => at(j + side * t));
        return en.announce.neighbours(
          v.slice(1).map(signed).join(', '),
          v
            .slice(1)
            .map((x, t) => minus(x / v[t]!))
            .join(', '),
          false,
        );
      });
      expect(
        sides.some((s) => text.includes(s)),
        `${label}: ${text}`,
      ).toBe(true);
    }
  });

  it('with chord and centripetal spacing states the re-solved curve’s move and D (respline)', () => {
    for (const spacing of ['chord', 'centripetal'] as const)
      for (const degree of [2, 4, 5] as const) {
        const s: AppState = { ...presetState('fig2')!, degree, spacing, d: D };
        const b = buildBeyond(s, true);
        const j = s.k! - b.before.firstLabel;
        const q = Math.hypot(
          b.after.control[2 * j]! - b.before.control[2 * j]!,
          b.after.control[2 * j + 1]! - b.before.control[2 * j + 1]!,
        );
        const text = describeBeyondMove(s)!;
        expect(text).toContain(`its control point moved ${q.toFixed(2)} units`);
        // Fig. 2's k = 6 has more room to the right: the third segment away is 8 (k + 2).
        const far = 8 - b.first;
        expect(text).toContain(en.announce.far('8', `${(b.D![far]! * 100).toFixed(1)}%`));
        expect(text).not.toContain('√3');
      }
  });

  it('in Japanese too; no move, a zero move and an unsolvable state each say so', () => {
    const s: AppState = { ...presetState('fig3')!, degree: 5, spacing: 'uniform', d: D };
    expect(describeBeyondMove(s, ja.announce)).toContain(ja.announce.far('8', '').slice(0, 4));
    expect(describeBeyondMove({ ...s, k: null })).toBe(en.announce.none);
    expect(describeBeyondMove({ ...s, d: [0, 0] })).toBe(en.announce.zero(s.k!));
    // Chord spacing cannot measure two equal neighbours: the figure says why, the caption nothing.
    const knots = Float64Array.from(s.knots);
    knots[2] = knots[0]!;
    knots[3] = knots[1]!;
    expect(describeBeyondMove({ ...s, knots, spacing: 'chord', k: 5 })).toBeNull();
  });

  it('the restated findings name the re-solved m_k beside the linear response, as the caption does', () => {
    for (const spacing of ['chord', 'centripetal'] as const) {
      const s: AppState = { ...presetState('fig2')!, degree: 4, spacing, d: D };
      const b = buildBeyond(s, true);
      const j = s.k! - b.before.firstLabel;
      const want =
        ((b.after.control[2 * j]! - b.before.control[2 * j]!) * D[0] +
          (b.after.control[2 * j + 1]! - b.before.control[2 * j + 1]!) * D[1]) /
        (dist * dist);
      for (const S of [enDegreeFindings, jaDegreeFindings]) {
        const centre = restate(s, s.k!, S)!.find((f) => f.id === 'degree-centre')!;
        expect(centre.sentences).toEqual([expect.any(String), S.centre.resolved]);
        expect(centre.values.resolved).toBeCloseTo(want, 12);
        expect(centre.values.mk).toBeCloseTo(b.multipliers![j]!, 12);
        expect(centre.values.departs).toBeCloseTo(
          Math.abs(want / b.multipliers![j]! - 1) * 100,
          10,
        );
        for (const name of ['resolved', 'departs']) expect(valueText(centre, name)).toMatch(/\d/);
      }
      expect(describeBeyondMove(s)).toContain(`${want.toFixed(3)} times as far`);
      // Uniform spacing: the move is linear, and the findings say nothing more.
      const u = restate({ ...s, spacing: 'uniform' }, s.k!, enDegreeFindings)!;
      expect(u.find((f) => f.id === 'degree-centre')!.sentences).toHaveLength(1);
    }
  });
});
