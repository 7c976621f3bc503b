import { describe, expect, it } from 'vitest';
import {
  chordEnd,
  degreeAnswer,
  EXERCISE_CHOICES,
  PAPER_RATIO,
  SPACING_MARGIN,
  SPACING_TOLERANCE,
  spacingAnswer,
  spacingVerdict,
  stepRatios,
} from '../../src/model/exerciseChoice.ts';
import { exerciseAnswer, gradeExercise } from '../../src/model/exerciseGrade.ts';
import { exerciseSet, questionState } from '../../src/model/exercises.ts';
import { buildModel, type Model } from '../../src/model/model.ts';
import { presetState } from '../../src/model/presets.ts';
import { type AppState, knotsAfter } from '../../src/model/state.ts';
import { type Degree, interpolate, sampleSpline } from '../../src/spline/degrees.ts';
import { shiftMultipliers } from '../../src/spline/index.ts';
import { gaussSolve } from '../spline/dense.ts';

// Oracles for issue 27's choice questions, apart from the code they check: the degree counts
// from the re-solved curves sampled densely (no multipliers, no exact maxima), the ratios per
// step against the Euler–Frobenius roots as printed in the paper notes, and the chord spacing's
// multipliers from a dense collocation solve written here (Cox–de Boor, natural ends).

const model = (s: AppState | null) => buildModel(s!);
const preset = (id: string, patch: Partial<AppState> = {}) =>
  model({ ...presetState(id)!, ...patch });

/** Segments whose sampled |after − before| exceeds 1 % of |ΔP| at `degree` (uniform, re-solved). */
function sampledChanged(s: AppState, degree: Degree): number {
  const end = s.curve === 'closed' ? undefined : degree === 3 ? (s.end ?? 'paper') : 'not-a-knot';
  const spec = { degree, curve: s.curve, ...(end ? { end } : {}) };
  const count = s.knots.length / 2;
  const segments = s.curve === 'open' ? count - 1 : count;
  const per = 400;
  const before = sampleSpline(interpolate({ ...spec, knots: s.knots }), segments * per + 1);
  const after = sampleSpline(interpolate({ ...spec, knots: knotsAfter(s) }), segments * per + 1);
  const size = Math.hypot(s.d[0], s.d[1]);
  let changed = 0;
  for (let j = 0; j < segments; j++) {
    let most = 0;
    for (let i = j * per; i <= (j + 1) * per; i++)
      most = Math.max(
        most,
        Math.hypot(after[2 * i]! - before[2 * i]!, after[2 * i + 1]! - before[2 * i + 1]!),
      );
    if (most / size > 0.01) changed++;
  }
  return changed;
}

/** B-spline j of degree p over knot vector t at x (Cox–de Boor, half-open spans). */
function basis(t: number[], j: number, p: number, x: number): number {
  if (p === 0) return t[j]! <= x && x < t[j + 1]! ? 1 : 0;
  const a = t[j + p]! - t[j]!;
  const b = t[j + p + 1]! - t[j + 1]!;
  return (
    (a > 0 ? ((x - t[j]!) / a) * basis(t, j, p - 1, x) : 0) +
    (b > 0 ? ((t[j + p + 1]! - x) / b) * basis(t, j + 1, p - 1, x) : 0)
  );
}

/**
 * The multipliers of knot `k` (paper index, open P_1…) for the natural cubic through `knots` with
 * chord-length parameters, by a dense solve: clamped knot vector on the parameters, one row per
 * knot, the second derivative zero at both ends. Coefficient j is the paper's Q_j.
 */
function denseChordNatural(knots: Float64Array, k: number): Float64Array {
  const count = knots.length / 2;
  const x = [0];
  for (let i = 1; i < count; i++)
    x.push(
      x[i - 1]! +
        Math.hypot(knots[2 * i]! - knots[2 * i - 2]!, knots[2 * i + 1]! - knots[2 * i - 1]!),
    );
  const t = [x[0]!, x[0]!, x[0]!, ...x, x[count - 1]!, x[count - 1]!, x[count - 1]!];
  const size = count + 2;
  const a = new Float64Array(size * size);
  a[0] = 1; // the curve starts at its first coefficient (clamped)
  for (let i = 1; i < count - 1; i++)
    for (let j = 0; j < size; j++) a[i * size + j] = basis(t, j, 3, x[i]!);
  a[(count - 1) * size + size - 1] = 1;
  const [x0, x1, x2] = [x[0]!, x[1]!, x[2]!];
  const r = count * size;
  a[r] = 1 / (x1 - x0);
  a[r + 1] = -1 / (x2 - x0) - 1 / (x1 - x0);
  a[r + 2] = 1 / (x2 - x0);
  const [y0, y1, y2] = [x[count - 1]!, x[count - 2]!, x[count - 3]!];
  const e = (count + 1) * size;
  a[e + size - 1] = 1 / (y0 - y1);
  a[e + size - 2] = -1 / (y0 - y1) - 1 / (y0 - y2);
  a[e + size - 3] = 1 / (y0 - y2);
  const rhs = new Float64Array(size);
  rhs[k - 1] = 1;
  return gaussSolve(a, rhs, size, 1)!;
}

describe('degree questions: the most and least local degree', () => {
  const cases: [string, AppState][] = [
    ['fig2', presetState('fig2')!],
    ['zigzag', presetState('zigzag')!],
    ['letter-s', presetState('letter-s')!],
    ['fig3', presetState('fig3')!],
    ['circle', presetState('circle')!],
    ['fig2 k = 2, not-a-knot', { ...presetState('fig2')!, k: 2, end: 'not-a-knot' }],
  ];
  for (const [name, s] of cases)
    it(`${name}: every degree's count is the re-solved curves' sampled count; the answer the fewest or most`, () => {
      const counts = ([2, 3, 5] as const).map((d) => sampledChanged(s, d));
      const m = model(s);
      for (const local of ['most', 'least'] as const) {
        const a = degreeAnswer(m, local);
        const best = local === 'most' ? Math.min(...counts) : Math.max(...counts);
        const single = counts.filter((c) => c === best).length === 1;
        if (!single) {
          expect(a, `${name} ${local}: a tie has no answer`).toBeNull();
          continue;
        }
        expect(a!.degrees.map((d) => d.changed)).toEqual(counts);
        expect(a!.choice).toBe(String([2, 3, 5][counts.indexOf(best)]));
        expect(EXERCISE_CHOICES.degree).toContain(a!.choice);
      }
    });

  it('each degree’s ratio is its Euler–Frobenius root as the notes print it; higher degree, less local', () => {
    const a = degreeAnswer(preset('fig2'), 'least')!;
    expect(a.choice).toBe('5');
    const printed = { 2: -0.1715728753, 3: -0.2679491924, 5: -0.4305753471 };
    for (const d of a.degrees) expect(d.ratio).toBeCloseTo(printed[d.degree as 2 | 3 | 5], 9);
    // Far from the ends: 6, 6 and 10 segments; "most local" ties there.
    expect(a.degrees.map((d) => d.changed)).toEqual([6, 6, 10]);
    expect(degreeAnswer(preset('fig2'), 'most')).toBeNull();
    expect(degreeAnswer(preset('zigzag'), 'most')!.choice).toBe('2');
  });

  it('no answer without a move, or with too few knots for degree 5', () => {
    expect(degreeAnswer(preset('fig2', { k: null, d: [0, 0] }))).toBeNull();
    const five = {
      curve: 'open' as const,
      knots: Float64Array.from([0, 0, 10, 5, 20, 0, 30, 5, 40, 0]),
      k: 3,
      d: [0, 4] as [number, number],
    };
    expect(degreeAnswer(model(five), 'least')).toBeNull();
  });
});

describe('spacing questions: does chord spacing keep √3 − 2 per step?', () => {
  it('the chord multipliers are a dense natural-spline solve’s (letter S, fig. 2, zigzag)', () => {
    for (const id of ['letter-s', 'fig2', 'zigzag']) {
      const m = preset(id);
      const dense = denseChordNatural(m.knotsBefore, m.k!);
      const ratios = stepRatios(m, 'chord')!;
      for (const r of ratios)
        expect(r.ratio, `${id} m${r.to}/m${r.from}`).toBeCloseTo(dense[r.to]! / dense[r.from]!, 9);
    }
  });

  it('equal chords: chord spacing is uniform spacing, the paper’s own multipliers (closed, natural)', () => {
    // Eight knots round a circle (closed) and the zigzag (open, equal chords, natural ends).
    const circle = preset('circle');
    const paper = shiftMultipliers(circle.n, circle.k!, 'closed');
    for (const r of stepRatios(circle, 'chord')!)
      expect(r.ratio).toBeCloseTo(paper[r.to]! / paper[r.from]!, 9);
    const zig = preset('zigzag');
    const natural = shiftMultipliers(zig.n, zig.k!, 'open', undefined, 'natural');
    for (const r of stepRatios(zig, 'chord')!)
      expect(r.ratio).toBeCloseTo(natural[r.to]! / natural[r.from]!, 9);
    expect(spacingAnswer(circle)!.choice).toBe('stays');
    expect(spacingAnswer(zig)!.choice).toBe('stays');
  });

  it('stays within ±0.02 of √3 − 2, varies beyond; the worst ratio is the one reported', () => {
    expect(PAPER_RATIO).toBeCloseTo(-0.2679491924, 10);
    for (const id of ['letter-s', 'fig2', 'letter-d', 'circle', 'zigzag']) {
      const a = spacingAnswer(preset(id))!;
      const worst = Math.max(...a.ratios.map((r) => Math.abs(r.ratio + 0.2679491924)));
      expect(a.worst).toBeCloseTo(worst, 9);
      expect(a.choice, id).toBe(worst <= SPACING_TOLERANCE ? 'stays' : 'varies');
      // Two steps each side of k: m_{k+1}/m_k, m_{k+2}/m_{k+1}, m_{k−1}/m_k, m_{k−2}/m_{k−1}.
      const k = preset(id).k!;
      const n = preset(id).n + 1;
      const wrap = (i: number) => (preset(id).curve === 'closed' ? ((i % n) + n) % n : i);
      expect(a.ratios.map((r) => [r.from, r.to])).toEqual(
        [
          [k, k + 1],
          [k + 1, k + 2],
          [k, k - 1],
          [k - 1, k - 2],
        ].map(([f, t]) => [wrap(f!), wrap(t!)]),
      );
    }
    expect(spacingAnswer(preset('letter-s'))!.choice).toBe('varies');
  });

  it('a set file’s strict check: too close to call, too near an end, no steps', () => {
    // Fig. 3's chords vary a little: 0.026 from √3 − 2, within SPACING_MARGIN of ±0.02.
    const close = spacingVerdict(preset('fig3'), true);
    expect(close).toMatchObject({ problem: 'close' });
    expect(Math.abs((close as { worst: number }).worst - SPACING_TOLERANCE)).toBeLessThan(
      SPACING_MARGIN,
    );
    expect(spacingAnswer(preset('fig3'))!.choice).toBe('varies'); // not strict: graded as it is
    expect(spacingVerdict(preset('fig2', { k: 3 }), true)).toMatchObject({ problem: 'end' });
    expect(spacingVerdict(preset('fig2', { k: 2 }), true)).toEqual({ problem: 'steps' });
    expect(chordEnd({ curve: 'open', end: 'paper' })).toBe('natural');
    expect(chordEnd({ curve: 'open', end: 'not-a-knot' })).toBe('not-a-knot');
    expect(chordEnd({ curve: 'closed', end: 'paper' })).toBeUndefined();
  });
});

describe('grading a choice', () => {
  const answerOf = (m: Model, kind: 'degree' | 'spacing') =>
    exerciseAnswer(kind, m, undefined, 'least')!;
  it('is right for the computed choice only, wrong (error 1) for every other', () => {
    const degree = answerOf(preset('fig2'), 'degree');
    for (const c of EXERCISE_CHOICES.degree) {
      const g = gradeExercise(degree, { kind: 'degree', choice: c });
      expect([g.correct, g.error, g.relative]).toEqual(
        c === '5' ? [true, 0, null] : [false, 1, null],
      );
    }
    const spacing = answerOf(preset('letter-s'), 'spacing');
    expect(gradeExercise(spacing, { kind: 'spacing', choice: 'varies' }).correct).toBe(true);
    expect(gradeExercise(spacing, { kind: 'spacing', choice: 'stays' }).correct).toBe(false);
    expect(() => gradeExercise(spacing, { kind: 'degree', choice: '5' })).toThrow(
      /degree response to a spacing/,
    );
  });

  it('the set beyond: its answers as computed, never stored in the set', () => {
    const set = exerciseSet('beyond')!;
    const answers = set.questions.map(
      (q) => exerciseAnswer(q.kind, model(questionState(q)), q.limit, q.local)!,
    );
    expect(answers.map((a) => [a.kind, 'choice' in a ? a.choice : null])).toEqual([
      ['degree', '5'],
      ['spacing', 'varies'],
      ['degree', '2'],
      ['spacing', 'stays'],
    ]);
    expect(JSON.stringify(set)).not.toMatch(/choice|stays|varies/);
  });
});
