import { curveBasisClosed, curveBasisOpen, line } from 'd3-shape';
import { describe, expect, it } from 'vitest';
import { controlFromKnots, evaluate, sampleCurve, toTuples } from '../../src/spline/index.ts';
import { randomKnots, rng } from '../helpers.ts';

describe('evaluate', () => {
  for (const curve of ['open', 'closed'] as const) {
    it(`passes through every knot and is C² at every knot, the closed seam included (${curve})`, () => {
      const p = randomKnots(9, rng(21), 50);
      const q = controlFromKnots(p, curve);
      const n = q.length / 2 - 1;
      const [lo, hi] = curve === 'open' ? [1, n - 2] : [0, n];
      for (let i = lo; i <= hi; i++) {
        const s = evaluate(q, curve, i, 0);
        const j = curve === 'open' ? i - 1 : i; // knot P_i at array index
        expect(s.x).toBeCloseTo(p[2 * j]!, 11);
        expect(s.y).toBeCloseTo(p[2 * j + 1]!, 11);
        const next = curve === 'open' ? (i < hi ? i + 1 : null) : (i + 1) % (n + 1);
        if (next === null) continue;
        const e = evaluate(q, curve, i, 1);
        const b = evaluate(q, curve, next, 0);
        for (const key of ['x', 'y', 'dx', 'dy', 'ddx', 'ddy'] as const)
          expect(e[key]).toBeCloseTo(b[key], 10);
      }
      if (curve === 'open') {
        const end = evaluate(q, curve, hi, 1);
        expect(end.x).toBeCloseTo(p[p.length - 2]!, 11);
        expect(end.y).toBeCloseTo(p[p.length - 1]!, 11);
      }
    });
  }

  it('rejects segments and parameters out of range', () => {
    const q = controlFromKnots([0, 0, 1, 1, 2, 0], 'open');
    expect(() => evaluate(q, 'open', 0, 0)).toThrow(/segment must be an integer from 1 to 2/);
    expect(() => evaluate(q, 'open', 1, 1.5)).toThrow(/t must be a number from 0 to 1/);
  });

  it('reads and checks only the four control points of its segment (O(1), as label placement needs)', () => {
    const q = controlFromKnots(randomKnots(40, rng(5), 10), 'closed');
    const exact = evaluate(q, 'closed', 3, 0.25);
    // Segment 3 uses Q2…Q5: a bad value elsewhere is not read, one inside is named.
    const far = Float64Array.from(q);
    far[2 * 30] = Number.NaN;
    expect(evaluate(far, 'closed', 3, 0.25)).toEqual(exact);
    const near = Float64Array.from(q);
    near[2 * 5 + 1] = Number.POSITIVE_INFINITY;
    expect(() => evaluate(near, 'closed', 3, 0.25)).toThrow(/coordinate 11 \(point 5, y\)/);
    // The seam: segment n uses Q(n−1), Qn, Q0, Q1.
    const seam = Float64Array.from(q);
    seam[0] = Number.NaN;
    expect(() => evaluate(seam, 'closed', q.length / 2 - 1, 0)).toThrow(/point 0, x/);
  });
});

/** The numbers of an SVG path string. */
function pathNumbers(d: string): number[] {
  return (d.match(/-?\d*\.?\d+(?:e[-+]?\d+)?/gi) ?? []).map(Number);
}

describe('d3-shape cross-check', () => {
  it('curveBasisOpen on Q_0…Q_n starts at P_1, ends at P_{n−1} and joins its Béziers at the knots', () => {
    const p = randomKnots(8, rng(22), 100);
    const q = controlFromKnots(p, 'open');
    const d = line().digits(null).curve(curveBasisOpen)(toTuples(q))!;
    const nums = pathNumbers(d);
    expect(nums[0]).toBeCloseTo(p[0]!, 9);
    expect(nums[1]).toBeCloseTo(p[1]!, 9);
    // M x y, then one C (6 numbers) per segment; each segment ends at the next knot.
    const segments = (nums.length - 2) / 6;
    expect(segments).toBe(7);
    for (let s = 0; s < segments; s++) {
      const end = evaluate(q, 'open', s + 1, 1);
      expect(nums[2 + 6 * s + 4]).toBeCloseTo(end.x, 9);
      expect(nums[2 + 6 * s + 5]).toBeCloseTo(end.y, 9);
    }
  });

  it('curveBasisClosed on Q_0…Q_n passes through every knot P_0…P_n', () => {
    const p = randomKnots(7, rng(23), 100);
    const q = controlFromKnots(p, 'closed');
    const nums = pathNumbers(line().digits(null).curve(curveBasisClosed)(toTuples(q))!);
    const ends: [number, number][] = [[nums[0]!, nums[1]!]];
    for (let s = 2; s + 5 < nums.length; s += 6) ends.push([nums[s + 4]!, nums[s + 5]!]);
    for (let j = 0; j < 7; j++) {
      const hit = ends.some(
        ([x, y]) => Math.abs(x - p[2 * j]!) < 1e-9 && Math.abs(y - p[2 * j + 1]!) < 1e-9,
      );
      expect(hit, `knot ${j}`).toBe(true);
    }
  });
});

describe('sampleCurve', () => {
  it('samples every segment, matching evaluate', () => {
    const q = controlFromKnots(randomKnots(5, rng(24)), 'closed');
    const s = sampleCurve(q, 'closed', 4);
    expect(s.length).toBe(2 * 5 * 4);
    const e = evaluate(q, 'closed', 2, 0.75);
    expect(s[2 * (2 * 4 + 3)]).toBeCloseTo(e.x, 14);
    const o = sampleCurve(controlFromKnots(randomKnots(5, rng(25)), 'open'), 'open', 3);
    expect(o.length).toBe(2 * (4 * 3 + 1));
  });
});
