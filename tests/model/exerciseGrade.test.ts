import { describe, expect, it } from 'vitest';
import {
  DISTANCE_TOLERANCE,
  type ExerciseAnswer,
  exerciseAnswer,
  gradeExercise,
  SEGMENT_LIMIT,
  WHERE_FLOOR_PX,
  WHERE_TOLERANCE,
} from '../../src/model/exerciseGrade.ts';
import { type ExerciseKind, exerciseSet, questionState } from '../../src/model/exercises.ts';
import { buildModel, type Model, unsolvable } from '../../src/model/model.ts';
import { presetState } from '../../src/model/presets.ts';
import { type AppState, knotsAfter } from '../../src/model/state.ts';
import { denseControl, denseMultipliers, gaussSolve } from '../spline/dense.ts';

/** Closed curve by the dense cyclic solve: Q_{i−1} + 4Q_i + Q_{i+1} = 6P_i, i = 0…n (wrapping). */
function denseClosedControl(knots: Float64Array): Float64Array {
  const size = knots.length / 2;
  const a = new Float64Array(size * size);
  for (let i = 0; i < size; i++) {
    a[i * size + ((i + size - 1) % size)] = 1;
    a[i * size + i] = 4;
    a[i * size + ((i + 1) % size)] = 1;
  }
  return gaussSolve(
    a,
    knots.map((v) => 6 * v),
    size,
    2,
  )!;
}

/** Control points before and after the move, by the dense solve (not the app's). */
function denseBeforeAfter(s: AppState): [Float64Array, Float64Array] {
  const solve = (k: Float64Array) =>
    s.curve === 'open' ? denseControl(k, s.end ?? 'paper')! : denseClosedControl(k);
  return [solve(s.knots), solve(knotsAfter(s))];
}

/** m_i of a knot move from the dense control points: ΔQ_i / ΔP along ΔP's direction. */
function denseM(s: AppState): Float64Array {
  const [b, a] = denseBeforeAfter(s);
  const dd = s.d[0] * s.d[0] + s.d[1] * s.d[1];
  const m = new Float64Array(b.length / 2);
  for (let i = 0; i < m.length; i++)
    m[i] = ((a[2 * i]! - b[2 * i]!) * s.d[0] + (a[2 * i + 1]! - b[2 * i + 1]!) * s.d[1]) / dd;
  return m;
}

/** D_i sampled: max over t of |Σ b_j(t) m_j| on segment i (uniform cubic B-spline basis). */
function sampledD(m: Float64Array, curve: 'open' | 'closed', segment: number): number {
  const at = (j: number) => m[curve === 'closed' ? (j + m.length) % m.length : j]!;
  const q = [at(segment - 1), at(segment), at(segment + 1), at(segment + 2)];
  let best = 0;
  for (let s = 0; s <= 2000; s++) {
    const t = s / 2000;
    const u = 1 - t;
    const v =
      (u * u * u * q[0]! +
        (3 * t * t * t - 6 * t * t + 4) * q[1]! +
        (-3 * t * t * t + 3 * t * t + 3 * t + 1) * q[2]! +
        t * t * t * q[3]!) /
      6;
    best = Math.max(best, Math.abs(v));
  }
  return best;
}

const answer = (kind: ExerciseKind, s: AppState) => exerciseAnswer(kind, buildModel(s))!;
const fig2 = presetState('fig2')!;
const fig3 = presetState('fig3')!;
const wave = questionState({
  kind: 'where',
  setup: {
    curve: 'open',
    knots: [
      [10, 40],
      [22, 60],
      [34, 45],
      [46, 62],
      [58, 40],
      [70, 58],
      [82, 42],
      [94, 55],
    ],
    k: 4,
    d: [6, -10],
  },
})!;

describe('the answers come from the solve', () => {
  for (const [name, s] of [
    ['open Fig. 2', fig2],
    ['closed Fig. 3', fig3],
    ['an open curve of our own, a slanted ΔP', wave],
    ['closed, k = n (Q_{k+1} wraps to Q_0)', { ...fig3, k: 11, d: [3, -4] } as AppState],
  ] as const) {
    it(`where Q_{k+1} goes (${name}): the dense solve's Q_{k+1} after the move`, () => {
      const a = answer('where', s);
      if (a.kind !== 'where') throw new Error(a.kind);
      const [before, after] = denseBeforeAfter(s);
      const n = before.length / 2 - 1;
      const i = s.curve === 'closed' ? (s.k! + 1) % (n + 1) : s.k! + 1;
      expect(a.i).toBe(i);
      expect(a.before[0]).toBeCloseTo(before[2 * i]!, 10);
      expect(a.before[1]).toBeCloseTo(before[2 * i + 1]!, 10);
      expect(a.after[0]).toBeCloseTo(after[2 * i]!, 10);
      expect(a.after[1]).toBeCloseTo(after[2 * i + 1]!, 10);
      expect(a.moved).toBeCloseTo(
        Math.hypot(after[2 * i]! - before[2 * i]!, after[2 * i + 1]! - before[2 * i + 1]!),
        10,
      );
      expect(a.m).toBeCloseTo(denseM(s)[i]!, 10);
    });

    it(`the sign of m_{k+2} (${name}): the dense solve's`, () => {
      const a = answer('sign', s);
      if (a.kind !== 'sign') throw new Error(a.kind);
      const m = denseM(s);
      const i = s.curve === 'closed' ? (s.k! + 2) % m.length : s.k! + 2;
      expect(a.i).toBe(i);
      expect(a.m).toBeCloseTo(m[i]!, 10);
      expect(a.sign).toBe(Math.sign(m[i]!));
    });
  }

  for (const [name, s, expected] of [
    ['open Fig. 2 (Table 2(a): 100 %, 13.67 %, 3.66 %)', fig2, 8],
    ['closed Fig. 3 (Table 2(b))', fig3, 8],
  ] as const) {
    it(`the first segment below 4 % (${name}) is the sampled D_i's`, () => {
      const a = answer('segment', s);
      if (a.kind !== 'segment') throw new Error(a.kind);
      expect(a.segment).toBe(expected);
      const m = denseMultipliers(12, 6, 'paper')!;
      const dm = s.curve === 'open' ? m : denseM(s);
      // Sampled from the dense multipliers: below the limit here, and not one segment earlier.
      expect(sampledD(dm, s.curve, a.segment)).toBeLessThan(SEGMENT_LIMIT);
      expect(sampledD(dm, s.curve, a.segment - 1)).toBeGreaterThan(SEGMENT_LIMIT);
      expect(a.D).toBeCloseTo(sampledD(dm, s.curve, a.segment), 6);
      expect(a.previous).toBeCloseTo(sampledD(dm, s.curve, a.segment - 1), 6);
    });
  }

  it('how far Q_1 moves for k = 1: m_1 of the dense solve, near 90/71 and 3 − √3', () => {
    const s = { ...fig2, k: 1, d: [0, 12] as [number, number] };
    const a = answer('distance', s);
    if (a.kind !== 'distance') throw new Error(a.kind);
    expect(a.ratio).toBeCloseTo(denseMultipliers(12, 1, 'paper')![1]!, 12);
    expect(a.ratio).toBeCloseTo(denseM(s)[1]!, 10);
    expect(Math.abs(a.ratio - 90 / 71)).toBeLessThan(1e-3);
    expect(Math.abs(a.ratio - (3 - Math.sqrt(3)))).toBeLessThan(1e-4);
  });

  for (const end of ['not-a-knot', 'natural'] as const) {
    it(`the first segment below the question's share of D_max, not of 1 (${end} ends, k = 2): the sampled D_i / D_max`, () => {
      const q = exerciseSet('basics')!.questions.find((x) => x.setup.end === 'not-a-knot')!;
      const s = { ...questionState(q)!, end };
      expect([q.kind, s.k, q.limit]).toEqual(['segment', 2, 0.1]);
      const m = buildModel(s);
      const a = exerciseAnswer('segment', m, q.limit);
      if (a?.kind !== 'segment') throw new Error(String(a));
      const count = m.n - 2;
      const dm = denseMultipliers(m.n, 2, end)!;
      const sampled = Array.from({ length: count }, (_, j) => sampledD(dm, 'open', j + 1));
      const max = Math.max(...sampled);
      // Not-a-knot: D_max is 1.10 (segment 1, the figure's 100 %); natural: 1.0065.
      expect(max).toBeCloseTo(end === 'not-a-knot' ? 1.1 : 1.0065, 3);
      const rel = sampled.map((v) => v / max);
      const expected = rel.findIndex((v, j) => j + 1 > 2 && v < q.limit!) + 1;
      expect(a.segment).toBe(expected);
      expect(a.limit).toBe(q.limit);
      expect(a.D).toBeCloseTo(rel[expected - 1]!, 6);
      expect(a.previous).toBeCloseTo(rel[expected - 2]!, 6);
      expect(a.path.length).toBe(expected - 1);
      for (const [j, v] of a.path.entries())
        expect(v, `segment ${j + 2}`).toBeCloseTo(rel[j + 1]!, 6);
    });
  }

  /** The first segment from k on whose D_i (of |ΔP|, not of D_max) is below `limit`, or null. */
  const firstOfOne = (m: Model, limit: number): number | null => {
    const D = m.exact!.D;
    for (let i = m.k! + 1; i - m.first < D.length; i++)
      if (Math.abs(D[i - m.first]!) < limit) return i;
    return null;
  };

  it('issue 25 §17: basics’ not-a-knot question tells “of D_max” from “of |ΔP|”: the two rules give different segments', () => {
    const q = exerciseSet('basics')!.questions.find((x) => x.setup.end === 'not-a-knot')!;
    const m = buildModel(questionState(q)!);
    const a = exerciseAnswer('segment', m, q.limit)!;
    if (a.kind !== 'segment') throw new Error(a.kind);
    const ofOne = firstOfOne(m, q.limit!);
    expect(ofOne).not.toBeNull();
    expect(a.segment).not.toBe(ofOne);
    // The segment between: below the share of D_max, not below that share of |ΔP|.
    const D = Math.abs(m.exact!.D[a.segment - m.first]!);
    expect(a.D).toBeLessThan(q.limit!);
    expect(D).toBeGreaterThanOrEqual(q.limit!);
  });

  it('…which no 4 % question could: at 4 % the rules agree for every open curve up to n = 30, every k and end', () => {
    // Why the set asks for 10 % there: D_max is at most 1.10, and no Dᵢ falls in [4 %, 4.4 %).
    const knots = (count: number) =>
      Float64Array.from({ length: 2 * count }, (_, j) => (j % 2 ? 5 * Math.sin(j) : 10 * j));
    let asked = 0;
    for (const end of ['paper', 'natural', 'not-a-knot'] as const)
      for (let count = 3; count <= 29; count++)
        for (let k = 1; k <= count; k++) {
          const s: AppState = { curve: 'open', knots: knots(count), k, d: [0, 10] };
          if (end !== 'paper') s.end = end;
          if (unsolvable(s) !== null) continue;
          const m = buildModel(s);
          const a = exerciseAnswer('segment', m);
          if (a?.kind !== 'segment') continue;
          asked++;
          expect(firstOfOne(m, SEGMENT_LIMIT), `${end} n = ${m.n}, k = ${k}`).toBe(a.segment);
        }
    expect(asked).toBeGreaterThan(500);
  });

  it('why m_k is what it is: the paper end’s row next to an open end, an inner row elsewhere', () => {
    const why = (s: AppState) => {
      const a = answer('distance', s);
      if (a.kind !== 'distance') throw new Error(a.kind);
      return a.why;
    };
    expect(why({ ...fig2, k: 1 })).toEqual({ place: 'paperEnd', end: 0, other: 2 });
    expect(why({ ...fig2, k: 11 })).toEqual({ place: 'paperEnd', end: 12, other: 10 });
    expect(why({ ...fig2, k: 1, end: 'natural' })).toEqual({ place: 'otherEnd' });
    expect(why(fig2)).toEqual({ place: 'inner', before: 5, after: 7 });
    // Closed: no ends, and the neighbours wrap (Fig. 3 has Q_0 … Q_11).
    expect(why({ ...fig3, k: 0 })).toEqual({ place: 'inner', before: 11, after: 1 });
  });

  it('how far Q_k moves on a closed curve: √3 (Fig. 3’s m_6 = 1.7321)', () => {
    const a = answer('distance', fig3);
    if (a.kind !== 'distance') throw new Error(a.kind);
    expect(a.ratio).toBeCloseTo(denseM(fig3)[6]!, 10);
    expect(a.ratio).toBeCloseTo(Math.sqrt(3), 4);
  });

  it('there is no answer without a move, in control mode, or past an open end', () => {
    expect(exerciseAnswer('where', buildModel({ ...fig2, k: null, d: [0, 0] }))).toBeNull();
    expect(exerciseAnswer('where', buildModel({ ...fig2, mode: 'control' }))).toBeNull();
    // Open n = 12: Q_{k+2} past Q_12 for k = 11.
    expect(exerciseAnswer('sign', buildModel({ ...fig2, k: 11 }))).toBeNull();
  });
});

describe('grading', () => {
  const model: Model = buildModel(fig2);
  const where = exerciseAnswer('where', model)! as Extract<ExerciseAnswer, { kind: 'where' }>;

  it('a guess of Q_{k+1}′: the distance, and its share of |ΔQ_{k+1}|; right within 20 %', () => {
    const [x, y] = where.after;
    const exact = gradeExercise(where, { kind: 'where', x, y });
    expect([exact.correct, exact.error, exact.relative]).toEqual([true, 0, 0]);
    // The guess "it stays" (the marker where it starts) is off by the whole move.
    const stay = gradeExercise(where, { kind: 'where', x: where.before[0], y: where.before[1] });
    expect(stay.correct).toBe(false);
    expect(stay.relative).toBeCloseTo(1, 12);
    expect(stay.error).toBeCloseTo(Math.abs(14 * model.exact!.m[7]!), 10);
    const off = (r: number) => gradeExercise(where, { kind: 'where', x: x + r * where.moved, y });
    expect(off(WHERE_TOLERANCE * 0.99).correct).toBe(true);
    expect(off(WHERE_TOLERANCE * 1.01).correct).toBe(false);
    expect(off(0.5).error).toBeCloseTo(0.5 * where.moved, 12);
  });

  it('a guess of Q_{k+1}′ on a small figure: right within 12 screen pixels, whatever 20 % is', () => {
    const [x, y] = where.after;
    // |ΔQ_7| = 14 × 0.4641 = 6.50 units; at 3 px per unit (a phone) 20 % of it is 3.9 px.
    const phone = 3;
    expect(WHERE_TOLERANCE * where.moved * phone).toBeLessThan(WHERE_FLOOR_PX);
    const px = (p: number) => (r: number) =>
      gradeExercise(where, { kind: 'where', x: x + r / p, y }, p);
    expect(px(phone)(WHERE_FLOOR_PX * 0.99).correct).toBe(true);
    expect(px(phone)(WHERE_FLOOR_PX * 1.01).correct).toBe(false);
    // The error and its share are the same numbers with or without the floor.
    const g = px(phone)(10);
    expect(g.error).toBeCloseTo(10 / phone, 12);
    expect(g.relative).toBeCloseTo(10 / phone / where.moved, 12);
    expect(g.relative!).toBeGreaterThan(WHERE_TOLERANCE);
    // On a large figure (40 px per unit) 20 % of the move is 52 px: that rule is the wider one.
    const big = 40;
    expect(px(big)(WHERE_TOLERANCE * where.moved * big * 0.99).correct).toBe(true);
    expect(px(big)(WHERE_TOLERANCE * where.moved * big * 1.01).correct).toBe(false);
    // No scale (or a bad one): the 20 % rule alone.
    const near = { kind: 'where', x: x + 0.3 * where.moved, y } as const; // 1.95 units off
    expect(gradeExercise(where, near, 1).correct).toBe(true); // 1.95 px at 1 px per unit
    expect(gradeExercise(where, near).correct).toBe(false);
    for (const bad of [0, Number.NaN, Number.POSITIVE_INFINITY, -1])
      expect(gradeExercise(where, near, bad).correct, String(bad)).toBe(false);
  });

  it('a sign: right or wrong', () => {
    const a = exerciseAnswer('sign', model)!;
    expect(gradeExercise(a, { kind: 'sign', sign: 1 }).correct).toBe(true); // m_8 = +0.1243
    expect(gradeExercise(a, { kind: 'sign', sign: -1 }).correct).toBe(false);
  });

  it('a segment: only the right one', () => {
    const a = exerciseAnswer('segment', model)!;
    expect(gradeExercise(a, { kind: 'segment', segment: 8 }).correct).toBe(true);
    expect(gradeExercise(a, { kind: 'segment', segment: 7 }).correct).toBe(false);
    expect(gradeExercise(a, { kind: 'segment', segment: 9 }).error).toBe(1);
  });

  it('a distance: within ±0.01 (so 90/71 and 1.27 count, √3 does not)', () => {
    const a = exerciseAnswer('distance', buildModel({ ...fig2, k: 1, d: [0, 12] }))!;
    const g = (value: number) => gradeExercise(a, { kind: 'distance', value });
    expect(g(90 / 71).correct).toBe(true);
    expect(g(1.27).correct).toBe(true);
    expect(g(1.268 + DISTANCE_TOLERANCE * 1.2).correct).toBe(false);
    expect(g(Math.sqrt(3)).correct).toBe(false);
    expect(g(1.5).error).toBeCloseTo(1.5 - (3 - Math.sqrt(3)), 4);
  });

  it('refuses a response of another kind', () => {
    expect(() => gradeExercise(where, { kind: 'sign', sign: 1 })).toThrow(/sign response/);
  });
});
