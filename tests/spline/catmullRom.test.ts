import {
  curveCardinal,
  curveCardinalClosed,
  curveCatmullRom,
  curveCatmullRomClosed,
  line,
} from 'd3-shape';
import { describe, expect, it } from 'vitest';
import {
  type Curve,
  catmullRomBezier,
  catmullRomDifferences,
  catmullRomSecondJumps,
  SplineError,
  toTuples,
} from '../../src/spline/index.ts';
import { expectClose, randomKnots, rng } from '../helpers.ts';

/** The numbers of an SVG path string. */
function pathNumbers(d: string): number[] {
  return (d.match(/-?\d*\.?\d+(?:e[-+]?\d+)?/gi) ?? []).map(Number);
}

const curveOf = (curve: Curve) =>
  curve === 'open' ? curveCatmullRom.alpha(0) : curveCatmullRomClosed.alpha(0);

/** d3-shape's path of the knots as Bézier segments [B0x, B0y, …, B3x, B3y], in our segment order. */
function d3Segments(knots: Float64Array, curve: Curve): number[][] {
  const nums = pathNumbers(line().digits(null).curve(curveOf(curve))(toTuples(knots))!);
  const c = knots.length / 2;
  if (curve === 'open' && c === 2) {
    // M P1 L P2: the straight line, as a cubic with its handles on its ends.
    const [a, b, e, f] = nums as [number, number, number, number];
    return [[a, b, a, b, e, f, e, f]];
  }
  const segs: number[][] = [];
  let x = nums[0]!;
  let y = nums[1]!;
  for (let s = 2; s + 5 < nums.length; s += 6) {
    segs.push([x, y, ...nums.slice(s, s + 6)]);
    x = nums[s + 4]!;
    y = nums[s + 5]!;
  }
  // Closed: d3 starts at P_1 and ends with the segment P_0 → P_1; ours start at segment 0.
  if (curve === 'closed') segs.unshift(segs.pop()!);
  return segs;
}

/** A point of a Bézier segment [B0x, B0y, …] at t. */
function bezierAt(b: ArrayLike<number>, t: number): [number, number] {
  const s = 1 - t;
  const w = [s * s * s, 3 * s * s * t, 3 * s * t * t, t * t * t];
  return [0, 1].map((x) => w.reduce((acc, wi, j) => acc + wi * b[2 * j + x]!, 0)) as [
    number,
    number,
  ];
}

const CASES: [Curve, number][] = [
  ['open', 2],
  ['open', 3],
  ['open', 4],
  ['open', 9],
  ['open', 23],
  ['closed', 3],
  ['closed', 4],
  ['closed', 5],
  ['closed', 12],
];

describe('catmullRomBezier', () => {
  for (const [curve, c] of CASES) {
    it(`is d3-shape's curveCatmullRom.alpha(0) path, number for number (${curve}, ${c} knots)`, () => {
      for (let seed = 0; seed < 5; seed++) {
        const p = randomKnots(c, rng(100 * c + seed), 80);
        const ours = catmullRomBezier(p, curve);
        const theirs = d3Segments(p, curve);
        expect(ours.length).toBe(8 * theirs.length);
        expectClose(ours, theirs.flat(), 1e-12);
      }
    });
  }

  it('is curveCardinal.tension(0) too, character for character (what the figure draws with)', () => {
    for (const c of [2, 3, 7]) {
      const p = toTuples(randomKnots(c, rng(3 + c), 10));
      const open = line().digits(null);
      expect(open.curve(curveCardinal.tension(0))(p)).toBe(open.curve(curveCatmullRom.alpha(0))(p));
      const closed = line().digits(null);
      expect(closed.curve(curveCardinalClosed.tension(0))(p)).toBe(
        closed.curve(curveCatmullRomClosed.alpha(0))(p),
      );
    }
  });

  it('rejects too few knots', () => {
    expect(() => catmullRomBezier([0, 0, 1, 1], 'closed')).toThrow(SplineError);
    expect(() => catmullRomBezier([0, 0], 'open')).toThrow(/at least 2 points/);
    expect(() => catmullRomDifferences(2.5, 1, 'open')).toThrow(SplineError);
  });
});

describe('catmullRomDifferences', () => {
  it('far from the ends: 4 segments change, by exactly 1, 1, 2/27, 2/27; every other by exactly 0', () => {
    for (const [curve, c, k] of [
      ['open', 12, 6],
      ['open', 30, 4],
      ['closed', 12, 6],
      ['closed', 9, 0],
      ['closed', 9, 8],
    ] as [Curve, number, number][]) {
      const d = catmullRomDifferences(c, k, curve);
      const first = curve === 'open' ? 1 : 0;
      const at = (i: number) => d[(((i - first) % d.length) + d.length) % d.length]!;
      // Segment i runs from P_i to P_{i+1}: k−1 and k touch P_k, k−2 and k+1 are next.
      expect(at(k - 1)).toBe(1);
      expect(at(k)).toBe(1);
      expect(at(k - 2)).toBeCloseTo(2 / 27, 15);
      expect(at(k + 1)).toBeCloseTo(2 / 27, 15);
      const nonzero = [...d].filter((x) => x !== 0);
      expect(nonzero.length, `${curve} ${c} ${k}`).toBe(4);
    }
  });

  it('at an open end, as d3 draws it (phantom P_0 = P_2): k = 1 changes 2 segments, k = 2 three', () => {
    const c = 10;
    const z = new Array(c - 1).fill(0);
    const k1 = catmullRomDifferences(c, 1, 'open');
    expectClose(k1, [1, 2 / 27, ...z.slice(2)], 1e-15);
    const k2 = catmullRomDifferences(c, 2, 'open');
    expectClose(k2, [1, 1, 2 / 27, ...z.slice(3)], 1e-15);
    // The mirror at the far end.
    expectClose(catmullRomDifferences(c, c, 'open'), [...k1].reverse(), 1e-15);
    expectClose(catmullRomDifferences(c, c - 1, 'open'), [...k2].reverse(), 1e-15);
    // Two knots: a straight line, which moves by 1 at the moved end.
    expect([...catmullRomDifferences(2, 1, 'open')]).toEqual([1]);
  });

  for (const [curve, c] of CASES) {
    it(`is max |after − before| / |ΔP| of d3's own paths, sampled at 2,000 t per segment (${curve}, ${c} knots)`, () => {
      const random = rng(7 * c + (curve === 'open' ? 1 : 2));
      const first = curve === 'open' ? 1 : 0;
      for (let j = 0; j < c; j++) {
        const before = randomKnots(c, random, 50);
        const dp = [40 * random() - 20, 40 * random() - 20] as const;
        const after = before.slice();
        after[2 * j] = after[2 * j]! + dp[0];
        after[2 * j + 1] = after[2 * j + 1]! + dp[1];
        const b = d3Segments(before, curve);
        const a = d3Segments(after, curve);
        const len = Math.hypot(dp[0], dp[1]);
        const exact = catmullRomDifferences(c, j + first, curve);
        const sampled = b.map((seg, s) => {
          let worst = 0;
          for (let i = 0; i <= 2000; i++) {
            const [x0, y0] = bezierAt(seg, i / 2000);
            const [x1, y1] = bezierAt(a[s]!, i / 2000);
            worst = Math.max(worst, Math.hypot(x1 - x0, y1 - y0) / len);
          }
          return worst;
        });
        // Sampling can only miss the maximum, by O(1/2000²).
        for (let s = 0; s < sampled.length; s++) {
          expect(sampled[s]!).toBeLessThanOrEqual(exact[s]! + 1e-12);
          expect(exact[s]! - sampled[s]!).toBeLessThan(1e-6);
        }
      }
    });
  }

  it('is linear in ΔP: every point of every segment moves by a multiple of ΔP', () => {
    const before = randomKnots(11, rng(9), 30);
    const k = 5;
    const ratios: number[] = [];
    for (const scale of [0.5, 1, 3, -7]) {
      const dp = [3 * scale, -2 * scale];
      const after = before.slice();
      after[2 * (k - 1)] = after[2 * (k - 1)]! + dp[0]!;
      after[2 * (k - 1) + 1] = after[2 * (k - 1) + 1]! + dp[1]!;
      const b = catmullRomBezier(before, 'open');
      const a = catmullRomBezier(after, 'open');
      // Segment k (P_k → P_{k+1}) at t = 0.3: the change is parallel to ΔP, its size ∝ |ΔP|.
      const [x0, y0] = bezierAt(b.subarray(8 * (k - 1), 8 * k), 0.3);
      const [x1, y1] = bezierAt(a.subarray(8 * (k - 1), 8 * k), 0.3);
      expect((x1 - x0) * dp[1]! - (y1 - y0) * dp[0]!).toBeCloseTo(0, 10);
      ratios.push((x1 - x0) / dp[0]!);
    }
    for (const r of ratios) expect(r).toBeCloseTo(ratios[0]!, 12);
  });

  it('rejects bad arguments with a SplineError', () => {
    expect(() => catmullRomDifferences(1, 1, 'open')).toThrow(/at least 2 knots/);
    expect(() => catmullRomDifferences(5, 0, 'open')).toThrow(/k must be an integer from 1 to 5/);
    expect(() => catmullRomDifferences(5, 5, 'closed')).toThrow(SplineError);
  });
});

describe('second-derivative jumps', () => {
  for (const [curve, c] of CASES.filter(([, c]) => c >= 3)) {
    it(`Catmull–Rom's are d3's own path's C''(0) − C''(1) at each knot; (${curve}, ${c} knots)`, () => {
      const p = randomKnots(c, rng(curve === 'open' ? 41 + c : 42 + c), 20);
      const jumps = catmullRomSecondJumps(p, curve);
      // C''(0) = 6(B0 − 2B1 + B2), C''(1) = 6(B1 − 2B2 + B3) of d3's Bézier segments.
      const segs = d3Segments(p, curve);
      const dd = (b: number[], end: boolean, x: number) => {
        const o = end ? 2 : 0;
        return 6 * (b[o + x]! - 2 * b[o + 2 + x]! + b[o + 4 + x]!);
      };
      for (let j = 0; j < c; j++) {
        if (curve === 'open' && (j === 0 || j === c - 1)) {
          expect(jumps[j]).toBe(0);
          continue;
        }
        const a = segs[j % segs.length]!;
        const b = segs[(j - 1 + segs.length) % segs.length]!;
        const d = [0, 1].map((x) => dd(a, false, x) - dd(b, true, x)) as [number, number];
        expect(jumps[j]).toBeCloseTo(Math.hypot(...d), 9);
      }
      expect(Math.max(...jumps)).toBeGreaterThan(1);
    });
  }
});
