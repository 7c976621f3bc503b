import { describe, expect, it } from 'vitest';
import {
  encodeSetLink,
  MAX_SET_TEXT,
  readExerciseSet,
  setText,
} from '../../src/formats/exerciseSet.ts';
import { enTeach, jaTeach } from '../../src/i18n/all.ts';
import { EXERCISE_SET_FILES, EXERCISE_SETS } from '../../src/model/exercises.ts';

const S = enTeach.exercise.file;

/** A teacher's set of three questions of three kinds on a figure of their own. */
const knots: [number, number][] = [
  [10, 30],
  [25, 55],
  [40, 35],
  [55, 60],
  [70, 38],
  [85, 52],
];
const teacher = {
  format: 'knotshift-exercises',
  version: 1,
  id: 'wave-6',
  title: 'Six knots, knot 3 — “a wave”',
  mastery: 60,
  questions: [
    { kind: 'where', figure: { curve: 'open', knots }, k: 3, d: [0, 10], words: 'Look at Q₄.' },
    { kind: 'sign', figure: { curve: 'open', knots, end: 'natural' }, k: 2, d: [5, 5] },
    { kind: 'distance', figure: { preset: 'fig2' }, k: 5, d: [0, -9] },
  ],
};
const text = JSON.stringify(teacher);

/** The sentence for `set` (an object, or text as given). */
const error = (set: unknown, strings = S) => {
  const r = readExerciseSet(typeof set === 'string' ? set : JSON.stringify(set), strings);
  expect(r.ok).toBe(false);
  return r.ok ? '' : r.error;
};
/** One sentence: one line, one full stop at its end (numbers like 0.04 aside). */
const oneSentence = (s: string) => {
  expect(s).not.toContain('\n');
  expect(s).toMatch(/[.。]$/);
  expect(
    s
      .replace(/\d\.\d/g, '')
      .replace(/…/g, '')
      .slice(0, -1),
  ).not.toMatch(/[.。] /);
};
const withQuestion = (i: number, patch: Record<string, unknown>) => ({
  ...teacher,
  questions: teacher.questions.map((q, j) => (j === i ? { ...q, ...patch } : q)),
});

describe('readExerciseSet', () => {
  it('reads the built-in sets, written in the same format, into the sets the part asks', () => {
    for (const [j, file] of EXERCISE_SET_FILES.entries()) {
      const r = readExerciseSet(JSON.stringify(file), S);
      if (!r.ok) throw new Error(r.error);
      expect(r.warnings).toEqual([]);
      expect(r.set.id).toBe(EXERCISE_SETS[j]!.id);
      expect(r.set.questions).toEqual(EXERCISE_SETS[j]!.questions);
      // The value form (the part reads the built-in files as values) gives the same.
      expect(readExerciseSet(file, S)).toEqual(r);
    }
  });

  it('reads a teacher’s set: title, id, mastery, words, own figure and a preset', () => {
    const r = readExerciseSet(text, S);
    if (!r.ok) throw new Error(r.error);
    expect(r.set).toMatchObject({ id: 'wave-6', title: teacher.title, mastery: 60 });
    expect(r.set.questions.map((q) => q.kind)).toEqual(['where', 'sign', 'distance']);
    expect(r.set.questions[0]).toEqual({
      kind: 'where',
      setup: { curve: 'open', knots, k: 3, d: [0, 10] },
      words: 'Look at Q₄.',
    });
    expect(r.set.questions[1]!.setup.end).toBe('natural');
    expect(r.set.questions[2]!.setup).toEqual({ preset: 'fig2', k: 5, d: [0, -9] });
    expect(r.warnings).toEqual([]);
    // No id: the set is "teacher".
    const { id: _id, ...anonymous } = teacher;
    const a = readExerciseSet(JSON.stringify(anonymous), S);
    expect(a.ok && a.set.id).toBe('teacher');
  });

  it('a wrong k is one sentence naming the question and the field, with the curve’s range', () => {
    const e = error(withQuestion(0, { k: 14 }));
    expect(e).toBe('question 1: k must be a knot of the curve, 1…6 (got 14).');
    oneSentence(e);
    expect(error(withQuestion(2, { k: 2.5 }))).toBe(
      'question 3: k must be a knot of the curve, 1…11 (got 2.5).',
    );
  });

  it('an unknown kind, broken JSON and 10 MB of text: one sentence each', () => {
    const kind = error(withQuestion(1, { kind: 'colour' }));
    expect(kind).toBe(
      'question 2: kind must be one of where, sign, segment, distance, degree, spacing (got "colour").',
    );
    const json = error(`${text.slice(0, 100)},}`);
    expect(json).toBe(S.notJson);
    const big = ' '.repeat(10 * 1024 * 1024);
    const start = performance.now();
    const long = error(big);
    // Refused by its length, not parsed (a parse of 10 MB would take far longer on a slow machine).
    expect(performance.now() - start).toBeLessThan(1000);
    expect(long).toBe(
      `The exercise set is 10,485,760 characters long; the most read is ${MAX_SET_TEXT.toLocaleString('en')}.`,
    );
    for (const e of [kind, json, long]) oneSentence(e);
    // In Japanese too.
    const ja = error(withQuestion(0, { k: 14 }), jaTeach.exercise.file);
    expect(ja).toBe('第1問：k は曲線の節点 1…6 にしてください（14 とあります）。');
  });

  it('names the field of every other problem, each in one sentence', () => {
    const cases: [unknown, RegExp][] = [
      [[1, 2], /must be a JSON object/],
      [{ ...teacher, version: 2 }, /version must be 1 \(got 2\)/],
      [{ ...teacher, format: 'x' }, /format must be "knotshift-exercises"/],
      [{ ...teacher, title: '' }, /needs a title/],
      [{ ...teacher, id: 'a b' }, /id must be/],
      [{ ...teacher, mastery: 120 }, /mastery must be a per cent/],
      [{ ...teacher, questions: [] }, /1 to 50 questions in "questions" \(got 0\)/],
      [
        { ...teacher, questions: Array(51).fill(teacher.questions[0]) },
        /1 to 50 questions in "questions" \(got 51\)/,
      ],
      [{ ...teacher, colour: 1 }, /^the exercise set: there is no field “"colour"”/],
      [withQuestion(0, { hint: 'x' }), /^question 1: there is no field “"hint"”/],
      [withQuestion(0, { figure: { preset: 'nope' } }), /^question 1: there is no preset "nope"/],
      [
        withQuestion(0, { figure: { preset: 'fig2', knots } }),
        /^question 1: the figure gives a preset and knots/,
      ],
      [withQuestion(0, { figure: { curve: 'round', knots } }), /^question 1: curve must be/],
      [
        withQuestion(0, { figure: { curve: 'open', knots: [[1, 2]] } }),
        /^question 1: knots must be a list of 2 to 1000/,
      ],
      [
        withQuestion(0, { figure: { curve: 'open', knots: [...knots, [1, 'x']] } }),
        /^question 1: knot 7 must be \[x, y\]/,
      ],
      [
        withQuestion(0, { figure: { curve: 'open', knots, end: 'loose' } }),
        /^question 1: end must be one of/,
      ],
      [withQuestion(0, { d: undefined }), /^question 1: a figure of its own needs its move/],
      [withQuestion(0, { d: [0, 0] }), /^question 1: d must be ΔP/],
      [withQuestion(0, { d: [1, Number.NaN] }), /^question 1: d must be ΔP/],
      [withQuestion(0, { limit: 0.1 }), /^question 1: only a segment question takes a limit/],
      [withQuestion(0, { kind: 'segment', limit: 2 }), /^question 1: limit must be a share/],
      [withQuestion(0, { words: 'x'.repeat(1001) }), /^question 1: words must be/],
      [withQuestion(0, { d: [1.7e308, -1.7e308] }), /^question 1: the figure cannot be solved/],
      // Q_{k+2} past the open end (k = n − 1 = 6).
      [withQuestion(1, { k: 6 }), /^question 2: a sign question needs Q_\{k\+2\}/],
      [
        withQuestion(1, { kind: 'segment', k: 6, d: [0, 5] }),
        /^question 2: no segment after knot k falls below 4 %/,
      ],
      [
        withQuestion(0, { figure: { curve: 'open', knots: knots.slice(0, 3), end: 'not-a-knot' } }),
        /^question 1: not-a-knot ends need at least/,
      ],
    ];
    for (const [set, pattern] of cases) {
      const e = error(set);
      expect(e).toMatch(pattern);
      oneSentence(e);
    }
  });

  it('warns, and still runs, when a question repeats an earlier move (its reveal shows the answer)', () => {
    const twice = {
      ...teacher,
      questions: [teacher.questions[0], { ...teacher.questions[0], kind: 'distance' }],
    };
    const r = readExerciseSet(JSON.stringify(twice), S);
    if (!r.ok) throw new Error(r.error);
    expect(r.warnings).toEqual([
      'question 2 asks about the same move as question 1, whose reveal already shows its answer.',
    ]);
  });
});

describe('the link form', () => {
  it('is the compact JSON in base64url, and reads back exactly (every digit, every character)', () => {
    const r = readExerciseSet(JSON.stringify(withQuestion(0, { d: [0.1 + 0.2, -1 / 3] })), S);
    if (!r.ok) throw new Error(r.error);
    const link = encodeSetLink(r.file);
    expect(link).toMatch(/^[\w-]+$/);
    const back = readExerciseSet(setText(link), S);
    if (!back.ok) throw new Error(back.error);
    expect(back.file).toEqual(r.file);
    expect(back.set.questions[0]!.setup.d).toEqual([0.1 + 0.2, -1 / 3]);
    expect(back.set.title).toBe(teacher.title);
    // JSON text is taken as it is (the element's attribute); garbage is "not JSON".
    expect(setText(text)).toBe(text);
    expect(error(setText('%%%'))).toBe(S.notJson);
  });
});

describe('docs/exercises.md', () => {
  it('shows a set the reader accepts, with no warning', async () => {
    const { readFileSync } = await import('node:fs');
    const readme = readFileSync(new URL('../../docs/exercises.md', import.meta.url), 'utf8');
    const from = readme.indexOf('### Exercise sets written by a teacher');
    const block = /```json\n([\s\S]*?)```/.exec(readme.slice(from))![1]!;
    const r = readExerciseSet(block, S);
    if (!r.ok) throw new Error(r.error);
    expect(r.warnings).toEqual([]);
    expect(r.set.questions.map((q) => q.kind)).toEqual(['where', 'sign', 'segment']);
  });
});

describe('readExerciseSet: the choice questions beyond the paper (degree, spacing)', () => {
  const set = (...questions: Record<string, unknown>[]) => ({
    version: 1,
    title: 'Beyond',
    questions,
  });
  const zigzag = { preset: 'zigzag' };

  it('reads degree (with local) and spacing questions, and writes them back as read', () => {
    const file = set(
      { kind: 'degree', figure: { preset: 'fig2' }, local: 'least' },
      { kind: 'degree', figure: zigzag },
      { kind: 'spacing', figure: { preset: 'circle' }, words: 'Equal chords.' },
    );
    const r = readExerciseSet(JSON.stringify(file), S);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.file.questions).toEqual(file.questions);
    expect(r.set.questions.map((q) => [q.kind, q.local])).toEqual([
      ['degree', 'least'],
      ['degree', undefined],
      ['spacing', undefined],
    ]);
    // The file as written reads to the same set again.
    const again = readExerciseSet(JSON.stringify(r.file), S);
    expect(again.ok && again.file).toEqual(r.file);
  });

  it('refuses local where it does not belong, or not most / least', () => {
    const notDegree = error(set({ kind: 'spacing', figure: zigzag, local: 'most' }));
    expect(notDegree).toBe('question 1: only a degree question takes local.');
    const bad = error(set({ kind: 'degree', figure: zigzag, local: 'very' }));
    expect(bad).toBe(
      'question 1: local must be "most" or "least" (the most or the least local degree; got "very").',
    );
    const number = error(set({ kind: 'degree', figure: zigzag, local: 3 }));
    expect(number).toMatch(/got 3\)\.$/);
    // A limit is a segment question's only.
    expect(error(set({ kind: 'degree', figure: zigzag, limit: 0.1 }))).toBe(
      S.limitNotSegment('question 1'),
    );
    for (const e of [notDegree, bad, number]) oneSentence(e);
  });

  it('refuses a degree question with no single answer, naming every degree’s count', () => {
    // Fig. 2's k = 6, far from the ends: degree 2 and 3 both change 6 segments, degree 5 ten.
    const tie = error(set({ kind: 'degree', figure: { preset: 'fig2' } }));
    expect(tie).toBe(
      'question 1: two degrees tie for the most local (segments changed by more than 1 %: degree 2: 6, degree 3: 6, degree 5: 10), so the question has no single answer: ask for the least local ("local": "least"), or move a knot nearer an open end.',
    );
    oneSentence(tie);
    // Five knots: degree 5 (not-a-knot) needs six.
    const few = error(
      set({
        kind: 'degree',
        figure: { curve: 'open', knots: knots.slice(0, 5) },
        k: 3,
        d: [0, 5],
        local: 'least',
      }),
    );
    expect(few).toBe('question 1: degree 5 needs at least 6 knots; give the figure more.');
    oneSentence(few);
  });

  it('refuses a spacing question without two steps each side, too near an end, or too close to call', () => {
    const steps = error(set({ kind: 'spacing', figure: { preset: 'fig2' }, k: 2 }));
    expect(steps).toBe(S.noAnswer.spacingSteps('question 1'));
    // Two knots coincide: no chord to measure.
    const same = error(
      set({
        kind: 'spacing',
        figure: {
          curve: 'closed',
          knots: [
            [0, 0],
            [10, 0],
            [10, 0],
            [10, 10],
            [0, 10],
            [-5, 5],
          ],
        },
        k: 3,
        d: [1, 1],
      }),
    );
    expect(same).toBe(S.noAnswer.spacingSteps('question 1'));
    // Fig. 2's k = 3: the natural end is two steps away, where even uniform spacing is off.
    const end = error(set({ kind: 'spacing', figure: { preset: 'fig2' }, k: 3 }));
    expect(end).toMatch(
      /^question 1: k is so near an end that even uniform spacing’s ratios there are up to 0\.\d{3} from −0\.268/,
    );
    // Fig. 3's chords vary a little: its ratios are 0.026 from −0.268, too near ±0.02.
    const close = error(set({ kind: 'spacing', figure: { preset: 'fig3' } }));
    expect(close).toBe(
      'question 1: the chord ratios are at most 0.026 from −0.268, too near the tolerance 0.02 to call: choose knots whose chords are clearly equal or clearly uneven.',
    );
    for (const e of [steps, same, end, close]) oneSentence(e);
  });

  it('names the new kinds in an unknown kind’s sentence, in Japanese too', () => {
    expect(error(set({ kind: 'degrees', figure: zigzag }))).toBe(
      'question 1: kind must be one of where, sign, segment, distance, degree, spacing (got "degrees").',
    );
    const ja = error(
      set({ kind: 'spacing', figure: zigzag, local: 'most' }),
      jaTeach.exercise.file,
    );
    expect(ja).toBe('第1問：local を取るのは次数の問題だけです。');
  });
});
