import { describe, expect, it } from 'vitest';
import { DECAY_WINDOW, decayLabels, maxDifference } from '../../src/model/decayLabels.ts';
import { buildModel } from '../../src/model/model.ts';
import { presetState } from '../../src/model/presets.ts';
import { denseMultipliers } from '../spline/dense.ts';

/** D_i of a segment by sampling the B-spline of multipliers m (Q_{i−1} … Q_{i+2}) at 4001 t. */
function sampledD(m: ArrayLike<number>, a: number): number {
  let max = 0;
  for (let s = 0; s <= 4000; s++) {
    const t = s / 4000;
    const [u, t2, t3] = [1 - t, t * t, t * t * t];
    const v =
      (u * u * u * m[a]! +
        (3 * t3 - 6 * t2 + 4) * m[a + 1]! +
        (-3 * t3 + 3 * t2 + 3 * t + 1) * m[a + 2]! +
        t3 * m[a + 3]!) /
      6;
    max = Math.max(max, Math.abs(v));
  }
  return max;
}

describe('decayLabels', () => {
  const fig2 = buildModel(presetState('fig2')!);

  it('Fig. 2 (n = 12, k = 6): Dᵢ / D_max of a dense solve, nearest segments first', () => {
    const labels = decayLabels(fig2);
    // Segments k − 1 and k, then one further on each side: all ten of n = 12.
    expect(labels.map((l) => l.segment)).toEqual([5, 6, 4, 7, 3, 8, 2, 9, 1, 10]);
    const m = denseMultipliers(12, 6, 'paper')!;
    const dense = labels.map((l) => sampledD(m, l.segment - 1));
    const max = Math.max(...Array.from({ length: 10 }, (_, j) => sampledD(m, j)));
    labels.forEach((l, j) => {
      expect(l.value).toBeCloseTo(dense[j]!, 6);
      expect(l.ratio).toBeCloseTo(dense[j]! / max, 6);
    });
  });

  it("Fig. 2: the ratios are the paper's Table 2(a) (D_max = 1), to its four decimals", () => {
    const table2a = [0.0028, 0.0098, 0.0367, 0.1368, 1, 1, 0.1367, 0.0366, 0.0099, 0.0028];
    for (const l of decayLabels(fig2))
      expect(Math.abs(l.ratio - table2a[l.segment - 1]!)).toBeLessThan(2e-4);
  });

  it('a long curve: only the window of DECAY_WINDOW segments each side of k', () => {
    const model = buildModel(presetState('wave-1000')!);
    const labels = decayLabels(model);
    expect(labels).toHaveLength(2 * DECAY_WINDOW);
    const k = model.k!;
    for (const l of labels) {
      expect(l.segment).toBeGreaterThanOrEqual(k - DECAY_WINDOW);
      expect(l.segment).toBeLessThanOrEqual(k + DECAY_WINDOW - 1);
      expect(l.value).toBe(model.exact!.D[l.segment - 1]);
    }
    expect(maxDifference(model.exact!.D)).toBe(Math.max(...model.exact!.D));
    // Past its first step (100 → 14 %) Dᵢ falls by 2 + √3 ≈ 3.73 a step (DECAY_WINDOW's
    // comment), to 0.28 % at the window's edge. Segment s is D[s − 1]; k's own are k − 1 and k.
    const D = model.exact!.D;
    const seg = (s: number) => D[s - 1]!;
    for (let d = 2; d < DECAY_WINDOW; d++) {
      expect(seg(k - d) / seg(k - 1 - d)).toBeCloseTo(2 + Math.sqrt(3), 1);
      expect(seg(k + d - 1) / seg(k + d)).toBeCloseTo(2 + Math.sqrt(3), 1);
    }
    const last = seg(k - DECAY_WINDOW) / maxDifference(D);
    expect(last).toBeGreaterThan(0.002);
    expect(last).toBeLessThan(0.004);
  });

  it('a closed curve: the window wraps around the loop, each segment once', () => {
    const s = presetState('fig3')!;
    const model = buildModel({ ...s, k: 1 });
    const segments = decayLabels(model, 8).map((l) => l.segment);
    expect(new Set(segments).size).toBe(segments.length);
    expect(segments).toContain(11); // segment −1 ≡ 11 on Q_0 … Q_11
    for (const l of decayLabels(model)) expect(l.value).toBe(model.exact!.D[l.segment]);
  });

  it('control mode: the segments Q_k leaves in place (Dᵢ = 0) get no label', () => {
    const s = presetState('fig2')!;
    const model = buildModel({ ...s, mode: 'control', k: 6, d: [0, 5] });
    const labels = decayLabels(model);
    // Segment i is drawn by Q_{i−1} … Q_{i+2}: Q_6 is in segments 4 … 7 only.
    expect(labels.map((l) => l.segment).sort((a, b) => a - b)).toEqual([4, 5, 6, 7]);
    expect(Math.max(...labels.map((l) => l.ratio))).toBe(1);
  });

  it('no move, no labels', () => {
    expect(decayLabels(buildModel({ ...presetState('fig2')!, k: null, d: [0, 0] }))).toEqual([]);
  });
});
