import { describe, expect, it } from 'vitest';
import { formatLink, parseLink } from '../../src/formats/link.ts';
import { RESAMPLE_DIGITS, resample } from '../../src/model/edit.ts';
import { presetState } from '../../src/model/presets.ts';
import { controlFromKnots, evaluate, segmentCount } from '../../src/spline/index.ts';

/** Decimals a number prints with ("55.32" → 2, "55.32000000000001" → 14). */
const decimals = (v: number) => (String(v).split('.')[1] ?? '').length;

describe('resample (issue 10, defect 4: no float noise in knots or links)', () => {
  for (const [id, counts] of [
    ['fig2', [2, 3, 5, 7, 9, 23, 40]],
    ['fig3', [3, 5, 8, 17]],
    ['letter-s', [4, 12, 50]],
  ] as const) {
    it(`${id}: knots rounded to ${RESAMPLE_DIGITS} digits of their spacing, near the curve, in an exact link`, () => {
      const s = presetState(id)!;
      const q = controlFromKnots(s.knots, s.curve);
      const n = q.length / 2 - 1;
      const segs = segmentCount(n, s.curve);
      const first = s.curve === 'open' ? 1 : 0;
      for (const count of counts) {
        const out = resample(s.knots, s.curve, count);
        expect(out.length).toBe(2 * count);
        let [x0, x1, y0, y1] = [Infinity, -Infinity, Infinity, -Infinity];
        for (let j = 0; j < count; j++) {
          [x0, x1] = [Math.min(x0, out[2 * j]!), Math.max(x1, out[2 * j]!)];
          [y0, y1] = [Math.min(y0, out[2 * j + 1]!), Math.max(y1, out[2 * j + 1]!)];
        }
        const spacing = Math.max(x1 - x0, y1 - y0) / count;
        const places = Math.max(0, RESAMPLE_DIGITS - 1 - Math.floor(Math.log10(spacing)));
        for (let j = 0; j < count; j++) {
          // The oracle: the point evaluate() gives at the same parameter, unrounded.
          const t = s.curve === 'open' ? (j * segs) / (count - 1) : (j * segs) / count;
          const seg = Math.min(segs - 1, Math.floor(t));
          const p = evaluate(q, s.curve, seg + first, Math.min(1, t - seg));
          for (const [v, want] of [
            [out[2 * j]!, p.x],
            [out[2 * j + 1]!, p.y],
          ]) {
            expect(decimals(v!), `${id} ${count} knots: ${v}`).toBeLessThanOrEqual(places);
            expect(Math.abs(v! - want!)).toBeLessThanOrEqual(10 ** -places / 2 + 1e-12);
          }
        }
        const link = formatLink({ curve: s.curve, knots: out, k: null, d: [0, 0] });
        expect(link).not.toMatch(/\d\.\d*(0000|9999)\d/);
        const back = parseLink(link);
        expect(back.ok && Array.from(back.state.knots)).toEqual(Array.from(out));
      }
    });
  }

  it('keeps a large curve’s and a tiny curve’s knots distinct and in scale', () => {
    for (const scale of [1e-6, 1e6]) {
      const knots = Float64Array.from([0, 0, 1, 2, 3, 1, 4, 4].map((v) => v * scale));
      const out = resample(knots, 'open', 100);
      for (let j = 1; j < 100; j++)
        expect(
          Math.hypot(out[2 * j]! - out[2 * j - 2]!, out[2 * j + 1]! - out[2 * j - 1]!),
        ).toBeGreaterThan(0);
      expect(out[2 * 99]).toBeCloseTo(4 * scale, 9);
    }
  });
});
