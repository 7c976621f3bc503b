import { describe, expect, it } from 'vitest';
import {
  CHANGED,
  COMPARED_DEGREES,
  compareDegrees,
  comparedEnd,
  comparedStretch,
  HALF,
  hasPanel,
  LONG,
} from '../../src/model/degreeCompare.ts';
import { buildModel } from '../../src/model/model.ts';
import { presetState } from '../../src/model/presets.ts';
import { curveDifferences, DECAY_RATIOS, interpolate } from '../../src/spline/degrees.ts';
import type { Curve, End } from '../../src/spline/index.ts';
import { expectClose } from '../helpers.ts';
import { fixture as F } from '../spline/scipyFixture.ts';

const knotsOf = (curve: Curve, count: number) => Float64Array.from(F.knots[curve][count]!.flat());
const scipy = (curve: Curve, degree: number, end: string, count: number) =>
  F.curves.find(
    (c) =>
      c.curve === curve &&
      c.degree === degree &&
      c.spacing === 'uniform' &&
      c.end === end &&
      c.count === count,
  )?.points;

describe('compareDegrees', () => {
  // Open 7 knots: 6 segments of 12 samples, 72 steps, scipy's 24 are every 3rd; closed 12: 144, every 6th.
  for (const [curve, count, end, every] of [
    ['open', 7, 'not-a-knot', 3],
    ['open', 7, 'natural', 3],
    ['closed', 12, 'paper', 6],
  ] as [Curve, number, End, number][])
    it(`draws each degree's curve as scipy samples it (${curve}, ${count} knots, ${end})`, () => {
      const c = compareDegrees(knotsOf(curve, count), curve, end, null, [0, 0]);
      expect(c.panels.map((p) => p.degree)).toEqual([2, 3, 5]);
      let checked = 0;
      for (const p of c.panels.filter(hasPanel)) {
        if (p.degree === 3 && curve === 'open' && end !== 'natural') continue; // scipy has no paper end
        const fixtureEnd = curve === 'closed' ? 'mid' : p.end;
        const ref = scipy(curve, p.degree, fixtureEnd, count);
        expect(ref, `${p.degree} ${fixtureEnd}`).toBeDefined();
        const ours = Array.from({ length: F.samples }, (_, j) => [
          p.before[2 * j * every]!,
          p.before[2 * j * every + 1]!,
        ]).flat();
        expectClose(ours, ref!.flat(), 1e-9);
        checked++;
      }
      expect(checked).toBeGreaterThanOrEqual(2);
    });

  it('degree 3 with the paper’s ends is the page’s own model: the same D_i', () => {
    const s = presetState('fig3')!;
    const model = buildModel(s);
    const c = compareDegrees(s.knots, s.curve, 'paper', s.k, s.d);
    const three = c.panels.find((p) => p.degree === 3);
    if (!three || !hasPanel(three)) throw new Error('no degree 3 panel');
    expectClose(three.D!, model.exact!.D, 1e-12);
    expect(three.ratio).toBe(DECAY_RATIOS[3][0]);
  });

  it('counts the segments that moved more than 1 %, as the re-solved curves measure them', () => {
    const knots = knotsOf('open', 12);
    const d: [number, number] = [0.4, -0.3];
    for (const end of ['paper', 'natural', 'not-a-knot'] as End[]) {
      const c = compareDegrees(knots, 'open', end, 6, d);
      for (const p of c.panels.filter(hasPanel)) {
        // The oracle: both curves solved afresh and compared segment by segment (not linear).
        const moved = knots.slice();
        moved[2 * 5] = moved[2 * 5]! + d[0];
        moved[2 * 5 + 1] = moved[2 * 5 + 1]! + d[1];
        const a = interpolate({ degree: p.degree, curve: 'open', knots, end: p.end });
        const b = interpolate({ degree: p.degree, curve: 'open', knots: moved, end: p.end });
        const D = curveDifferences(a, b, Math.hypot(d[0], d[1]));
        expectClose(p.D!, D, 1e-9);
        expect(p.changed).toBe(D.filter((v) => v > CHANGED).length);
      }
    }
  });

  it('a higher degree changes more segments (the issue’s answer, computed)', () => {
    const knots = knotsOf('closed', 40);
    const c = compareDegrees(knots, 'closed', 'paper', 20, [1, 0]);
    const changed = c.panels.filter(hasPanel).map((p) => p.changed!);
    expect(changed).toHaveLength(3);
    // At 1 % the count is coarse (2 and 3 may tie); the total change is strictly ordered.
    expect(changed[0]!).toBeLessThanOrEqual(changed[1]!);
    expect(changed[1]!).toBeLessThan(changed[2]!);
    const total = c.panels.filter(hasPanel).map((p) => p.D!.reduce((a, v) => a + v, 0));
    expect(total[0]!).toBeLessThan(total[1]!);
    expect(total[1]!).toBeLessThan(total[2]!);
  });

  it('the after curve passes through the moved knot, the before curve through every knot', () => {
    const knots = knotsOf('closed', 12);
    const c = compareDegrees(knots, 'closed', 'paper', 4, [0.5, 0.25]);
    for (const p of c.panels.filter(hasPanel)) {
      for (let i = 0; i < 12; i++) {
        const at = 2 * i * p.perSegment;
        expectClose([p.before[at]!, p.before[at + 1]!], [knots[2 * i]!, knots[2 * i + 1]!], 1e-12);
      }
      const at = 2 * 4 * p.perSegment;
      expectClose([p.after[at]!, p.after[at + 1]!], [knots[8]! + 0.5, knots[9]! + 0.25], 1e-12);
    }
  });

  it('says how many knots a degree needs when the curve has too few', () => {
    const knots = Float64Array.from([0, 0, 1, 1, 2, 0, 3, 1]);
    const c = compareDegrees(knots, 'open', 'not-a-knot', null, [0, 0]);
    const five = c.panels.find((p) => p.degree === 5)!;
    expect(hasPanel(five)).toBe(false);
    expect(five).toEqual({ degree: 5, fewest: 6 });
  });

  it('keeps the page’s end at degree 3 and natural at 5 only when the page is natural', () => {
    expect(comparedEnd(3, 'open', 'paper')).toBe('paper');
    expect(comparedEnd(5, 'open', 'natural')).toBe('natural');
    expect(comparedEnd(2, 'open', 'natural')).toBe('not-a-knot');
    expect(comparedEnd(5, 'open', 'paper')).toBe('not-a-knot');
    expect(comparedEnd(2, 'closed', 'paper')).toBe('paper');
    expect(COMPARED_DEGREES).toEqual([2, 3, 5]);
  });

  describe('on a long curve, the stretch round the knot', () => {
    /** D_i and counts of the whole curve against those of its stretch, degree by degree. */
    function expectSame(curve: Curve, knots: Float64Array, end: End, k: number) {
      const d: [number, number] = [0.3, 0.2];
      const whole = compareDegrees(knots, curve, end, k, d);
      const st = comparedStretch(knots, curve, end, k, 0);
      expect(st.knots.length / 2).toBeLessThanOrEqual(2 * HALF + 1);
      const part = compareDegrees(st.knots, st.curve, st.end, st.k, d);
      for (let j = 0; j < 3; j++) {
        const [a, b] = [whole.panels[j]!, part.panels[j]!];
        if (!hasPanel(a) || !hasPanel(b)) throw new Error('no panel');
        expect(b.changed, `degree ${a.degree}`).toBe(a.changed);
        // The stretch's D_i equal the curve's at the same segments (to a cut's λ^HALF effect).
        const from = st.shown!.from;
        const seg = (i: number) =>
          curve === 'open' ? from - 1 + i : (from + i) % (knots.length / 2);
        let worst = 0;
        for (let i = 0; i < b.D!.length; i++)
          worst = Math.max(worst, Math.abs(b.D![i]! - a.D![seg(i)]!));
        expect(worst, `degree ${a.degree}`).toBeLessThan(1e-6);
      }
    }
    const wave = (count: number) =>
      Float64Array.from({ length: 2 * count }, (_, j) =>
        j % 2 === 0 ? j / 2 : Math.sin(0.7 * (j / 2)) + 0.2 * Math.cos(1.9 * (j / 2)),
      );

    it('a closed curve of 400 knots, knot 3 (the stretch wraps round P_0)', () => {
      const st = comparedStretch(wave(400), 'closed', 'paper', 3, 0);
      expect(st.shown).toEqual({ from: 343, to: 63, of: 400 });
      expect(st.k).toBe(HALF + 1);
      expectSame('closed', wave(400), 'paper', 3);
    });

    it('an open curve of 300 knots, near its end and in the middle, every end condition', () => {
      for (const end of ['paper', 'natural', 'not-a-knot'] as End[])
        for (const k of [2, 150, 299]) expectSame('open', wave(300), end, k);
      expect(comparedStretch(wave(300), 'open', 'paper', 2, 0).shown).toEqual({
        from: 1,
        to: 62,
        of: 300,
      });
    });

    it('a curve of fewer than LONG knots is compared whole', () => {
      const st = comparedStretch(wave(LONG - 1), 'open', 'natural', 5, 0);
      expect(st.shown).toBeNull();
      expect(st.end).toBe('natural');
    });
  });
});
