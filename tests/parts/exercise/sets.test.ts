import { describe, expect, it } from 'vitest';
import { en, enTeach, ja, jaTeach } from '../../../src/i18n/all.ts';
import { describeMove } from '../../../src/model/announce.ts';
import {
  type ExerciseAnswer,
  type ExerciseResponse,
  exerciseAnswer,
  gradeExercise,
} from '../../../src/model/exerciseGrade.ts';
import { EXERCISE_SETS, type ExerciseSet, questionState } from '../../../src/model/exercises.ts';
import { buildModel, type Model } from '../../../src/model/model.ts';
import { revealLines } from '../../../src/parts/exercise/revealText.ts';

// Issue 25 §2: one reveal must not answer the next questions. After a reveal the page shows the
// panel's result lines (revealLines, the panel's own code), the live line under the figure
// (describeMove, the page's own code) and the revealed move on the figure: every control point
// before and after it and every segment's Dᵢ / D_max (the % labels). The rule, for each question
// j of a set: its answer is none of what the reveals of questions 1 … j − 1 showed —
//   where:    no point shown (before or after) is graded right for it;
//   sign:     its mᵢ is none of the numbers shown (to two decimals or more) to their digits;
//   segment:  its answer's Dᵢ / D_max (as a percentage) is none of the numbers shown, likewise;
//   distance: no number shown is graded right for it (within ±0.01).

/** A number as it was printed: its value and how many decimals it had. */
interface Shown {
  value: number;
  decimals: number;
}

/** What a revealed question put on the page. */
interface Revealed {
  points: [number, number][];
  numbers: Shown[];
  /** A choice question's kind (and a degree question's most / least) with the choice revealed. */
  choices: string[];
}

/** A choice question's key in `choices`: its kind, a degree question's ask, and the choice. */
const choiceKey = (a: ExerciseAnswer) =>
  a.kind === 'degree'
    ? `degree/${a.local}/${a.choice}`
    : a.kind === 'spacing'
      ? `spacing/${a.choice}`
      : '';

/** Every number in a text (U+2212 read as a minus), with its printed decimals. */
function numbersIn(text: string): Shown[] {
  const out: Shown[] = [];
  for (const m of text.replace(/\u2212/g, '-').matchAll(/-?\d+(?:\.(\d+))?/g))
    out.push({ value: Number(m[0]), decimals: m[1]?.length ?? 0 });
  return out;
}

/** The right response to an answer (the reveal a student who got it right sees). */
function rightResponse(a: ExerciseAnswer): ExerciseResponse {
  if (a.kind === 'where') return { kind: 'where', x: a.after[0], y: a.after[1] };
  if (a.kind === 'sign') return { kind: 'sign', sign: a.sign };
  if (a.kind === 'segment') return { kind: 'segment', segment: a.segment };
  if (a.kind === 'distance') return { kind: 'distance', value: a.ratio };
  return { kind: a.kind, choice: a.choice };
}

/** What question `answer` of `model` shows once revealed, in both languages. */
function revealed(model: Model, answer: ExerciseAnswer): Revealed {
  const grade = gradeExercise(answer, rightResponse(answer));
  const i = answer.kind === 'where' || answer.kind === 'sign' ? answer.i : 0;
  const texts = [
    ...revealLines(grade, enTeach.exercise.point(i), enTeach.exercise),
    ...revealLines(grade, jaTeach.exercise.point(i), jaTeach.exercise),
    describeMove(model, en.announce),
    describeMove(model, ja.announce),
  ];
  const numbers = texts.flatMap(numbersIn);
  let max = 0;
  for (const v of model.exact!.D) max = Math.max(max, Math.abs(v));
  for (const v of model.exact!.D) numbers.push({ value: (100 * Math.abs(v)) / max, decimals: 1 });
  const points: [number, number][] = [];
  for (const c of [model.controlBefore, model.controlAfter])
    for (let j = 0; j < c.length; j += 2) points.push([c[j]!, c[j + 1]!]);
  return { points, numbers, choices: choiceKey(answer) ? [choiceKey(answer)] : [] };
}

/** `value` printed with `decimals` decimals is the number shown. */
const printedAs = (value: number, s: Shown) =>
  Number(value.toFixed(s.decimals)) === s.value && (s.decimals > 0 || Number.isInteger(value));

/** Why question `answer` is answered by what was shown, or null when it is not. */
function answeredBy(answer: ExerciseAnswer, shown: Revealed): string | null {
  if (answer.kind === 'where') {
    const p = shown.points.find(([x, y]) => gradeExercise(answer, { kind: 'where', x, y }).correct);
    return p ? `the point (${p[0]}, ${p[1]}) was shown` : null;
  }
  if (answer.kind === 'sign') {
    const s = shown.numbers.find((s) => s.decimals >= 2 && printedAs(answer.m, s));
    return s ? `m${answer.i} = ${answer.m} was shown as ${s.value}` : null;
  }
  if (answer.kind === 'segment') {
    const s = shown.numbers.find((s) => s.decimals > 0 && printedAs(100 * answer.D, s));
    return s ? `its D = ${100 * answer.D} % was shown as ${s.value}` : null;
  }
  // A choice question: an earlier one of its kind (and ask) revealed the same choice.
  if (answer.kind === 'degree' || answer.kind === 'spacing')
    return shown.choices.includes(choiceKey(answer))
      ? `an earlier ${answer.kind} question's reveal was ${answer.choice} too`
      : null;
  const s = shown.numbers.find(
    (s) => gradeExercise(answer, { kind: 'distance', value: Math.abs(s.value) }).correct,
  );
  return s ? `${s.value} was shown, within the tolerance of ${answer.ratio}` : null;
}

/** For each question of a set after the first, what answers it from the earlier reveals. */
function leaks(set: ExerciseSet): string[] {
  const out: string[] = [];
  const shown: Revealed = { points: [], numbers: [], choices: [] };
  set.questions.forEach((q, j) => {
    const model = buildModel(questionState(q)!);
    const answer = exerciseAnswer(q.kind, model, q.limit, q.local)!;
    const why = answeredBy(answer, shown);
    if (why) out.push(`${set.id} #${j + 1} (${q.kind}): ${why}`);
    const r = revealed(model, answer);
    shown.points.push(...r.points);
    shown.numbers.push(...r.numbers);
    shown.choices.push(...r.choices);
  });
  return out;
}

describe('no reveal answers a later question of its set', () => {
  it('finds numbers as printed', () => {
    expect(numbersIn('m₈ = 0.1243; −0.464, +0.124 and 3.7 %')).toEqual([
      { value: 0.1243, decimals: 4 },
      { value: -0.464, decimals: 3 },
      { value: 0.124, decimals: 3 },
      { value: 3.7, decimals: 1 },
    ]);
  });

  it('the rule catches the sets as they were: basics asked questions 2 and 3 of question 1’s move', () => {
    const before: ExerciseSet = {
      id: 'basics-before',
      questions: [
        { kind: 'where', setup: { preset: 'fig2' } },
        { kind: 'sign', setup: { preset: 'fig2' } },
        { kind: 'segment', setup: { preset: 'fig2' } },
      ],
    };
    const found = leaks(before);
    expect(found).toHaveLength(2);
    expect(found[0]).toMatch(/#2 \(sign\): m8 = 0\.124\d+ was shown/);
    expect(found[1]).toMatch(/#3 \(segment\): its D = 3\.66\d+ % was shown/);
  });

  for (const set of EXERCISE_SETS)
    it(`${set.id}: no question is answered by an earlier reveal`, () => {
      expect(leaks(set)).toEqual([]);
    });
});
