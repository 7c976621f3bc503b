import { describe, expect, it } from 'vitest';
import {
  addQuestion,
  checkDraft,
  type Draft,
  draftFile,
  emptyDraft,
  fileName,
  moveQuestion,
  questionFromState,
  removeQuestion,
} from '../../src/formats/authoring.ts';
import { readExerciseSet } from '../../src/formats/exerciseSet.ts';
import { enTeach, jaTeach } from '../../src/i18n/all.ts';
import { enAuthor } from '../../src/i18n/author/en.ts';
import { jaAuthor } from '../../src/i18n/author/ja.ts';
import type { ExerciseKind } from '../../src/model/exercises.ts';
import { presetState } from '../../src/model/presets.ts';
import type { AppState } from '../../src/model/state.ts';

// The authoring view's rules (src/formats/authoring.ts): a question from the figure shown, the
// refusals (no move, a control point's move, the same move again, a move with no answer), and the
// set it makes, read back by the element's own reader.

const S = enTeach.exercise.file;
const A = enAuthor;
const fig2 = presetState('fig2')!;
/** Fig. 2's knots with knot k moved by d instead of the preset's move. */
const moved = (k: number, d: [number, number], extra: Partial<AppState> = {}): AppState => ({
  ...fig2,
  k,
  d,
  ...extra,
});

/** A draft of questions of these kinds on these moves, every one accepted. */
function build(moves: [ExerciseKind, AppState][]): Draft {
  let draft = emptyDraft('Lesson 3');
  for (const [kind, state] of moves) {
    const q = questionFromState(state, kind, '', A);
    if (!q.ok) throw new Error(q.error);
    const r = addQuestion(draft, q.question, S, A);
    if (!r.ok) throw new Error(r.error);
    draft = r.draft;
  }
  return draft;
}

describe('questionFromState', () => {
  it('writes the figure as it is: its own knots, curve, end, k and ΔP, and the words trimmed', () => {
    const s = moved(4, [1.25, -3.5], { end: 'natural' });
    const q = questionFromState(s, 'sign', '  Think first.  ', A);
    expect(q).toEqual({
      ok: true,
      question: {
        kind: 'sign',
        figure: {
          curve: 'open',
          knots: Array.from({ length: 11 }, (_, j) => [s.knots[2 * j], s.knots[2 * j + 1]]),
          end: 'natural',
        },
        k: 4,
        d: [1.25, -3.5],
        words: 'Think first.',
      },
    });
  });

  it('no move, or a control point’s move, is one sentence and no question', () => {
    expect(questionFromState({ ...fig2, k: null, d: [0, 0] }, 'where', '', A)).toEqual({
      ok: false,
      error: A.noMove,
    });
    expect(questionFromState(moved(3, [0, 0]), 'where', '', A)).toEqual({
      ok: false,
      error: A.noMove,
    });
    expect(questionFromState(moved(3, [0, 5], { mode: 'control' }), 'where', '', A)).toEqual({
      ok: false,
      error: A.controlMode,
    });
  });
});

describe('addQuestion', () => {
  it('three kinds on three moves make a set the element’s reader takes as it is', () => {
    const draft = build([
      ['where', moved(6, [0, 14])],
      ['sign', moved(4, [5, 5])],
      ['segment', moved(3, [0, -8])],
    ]);
    const r = checkDraft(draft, S);
    expect(r.ok && r.warnings).toEqual([]);
    const file = draftFile(draft);
    expect(file.format).toBe('knotshift-exercises');
    expect(file.version).toBe(1);
    expect(file.title).toBe('Lesson 3');
    expect(file.questions.map((q) => [q.kind, q.k, q.d])).toEqual([
      ['where', 6, [0, 14]],
      ['sign', 4, [5, 5]],
      ['segment', 3, [0, -8]],
    ]);
    // The JSON file reads back to the same set.
    const back = readExerciseSet(JSON.stringify(file), S);
    expect(back.ok && back.file).toEqual(file);
  });

  it('refuses the same move again, saying which earlier question’s reveal would answer it', () => {
    const draft = build([
      ['where', moved(6, [0, 14])],
      ['sign', moved(4, [5, 5])],
    ]);
    const q = questionFromState(moved(4, [5, 5]), 'distance', '', A);
    if (!q.ok) throw new Error(q.error);
    const r = addQuestion(draft, q.question, S, A);
    expect(r).toEqual({ ok: false, error: A.sameMove(3, 2) });
    expect(A.sameMove(3, 2)).toContain('question 2 asks about this same move');
    // A different ΔP is a different move.
    const other = questionFromState(moved(4, [5, 6]), 'distance', '', A);
    expect(other.ok && addQuestion(draft, other.question, S, A).ok).toBe(true);
    // Nothing is lost: the draft given is as it was.
    expect(draft.questions).toHaveLength(2);
  });

  it('refuses a move without an answer for its kind, with the reader’s sentence naming the question', () => {
    const draft = build([['where', moved(6, [0, 14])]]);
    // Knot 11 is the last of Fig. 2: there is no Q₁₃ for a sign question.
    const q = questionFromState(moved(11, [0, 6]), 'sign', '', A);
    if (!q.ok) throw new Error(q.error);
    const r = addQuestion(draft, q.question, S, A);
    expect(r).toEqual({ ok: false, error: A.refused(S.noAnswer.sign(S.question(2))) });
    expect(r.ok || r.error).toMatch(/^Not added: question 2: a sign question needs Q_\{k\+2\}/);
  });

  it('in Japanese too', () => {
    const J = jaTeach.exercise.file;
    const one = questionFromState(moved(6, [0, 14]), 'where', '', jaAuthor);
    if (!one.ok) throw new Error(one.error);
    const d = addQuestion(emptyDraft('x'), one.question, J, jaAuthor);
    if (!d.ok) throw new Error(d.error);
    const again = addQuestion(d.draft, one.question, J, jaAuthor);
    expect(again.ok || again.error).toBe(jaAuthor.sameMove(2, 1));
  });
});

describe('reorder and remove', () => {
  const draft = build([
    ['where', moved(6, [0, 14])],
    ['sign', moved(4, [5, 5])],
    ['segment', moved(3, [0, -8])],
  ]);
  const kinds = (d: Draft) => d.questions.map((q) => q.kind);

  it('moves a question up or down, not past either end, and never changes the draft given', () => {
    expect(kinds(moveQuestion(draft, 2, -1))).toEqual(['where', 'segment', 'sign']);
    expect(kinds(moveQuestion(draft, 0, 1))).toEqual(['sign', 'where', 'segment']);
    expect(moveQuestion(draft, 0, -1)).toBe(draft);
    expect(moveQuestion(draft, 2, 1)).toBe(draft);
    expect(kinds(draft)).toEqual(['where', 'sign', 'segment']);
  });

  it('removes one; the rest keep their order and still make a set', () => {
    const two = removeQuestion(draft, 1);
    expect(kinds(two)).toEqual(['where', 'segment']);
    expect(checkDraft(two, S).ok).toBe(true);
    expect(kinds(draft)).toHaveLength(3);
  });

  it('an empty title or a bad pass mark is the reader’s sentence; the questions stay', () => {
    const r = checkDraft({ ...draft, title: '  ' }, S);
    expect(r.ok || r.error).toBe(S.badTitle(200, '""'));
    const m = checkDraft({ ...draft, mastery: 120 }, S);
    expect(m.ok || m.error).toBe(S.badMastery('120'));
    expect(draftFile({ ...draft, mastery: 80 }).mastery).toBe(80);
  });
});

describe('fileName', () => {
  it('a slug of the title, else the fallback', () => {
    expect(fileName('Lesson 3: Knots & Curves!', 'x')).toBe('lesson-3-knots-curves');
    expect(fileName('私の問題', 'knotshift-exercises')).toBe('knotshift-exercises');
  });
});

describe('issue 27’s kinds from the authoring view', () => {
  it('a degree question (the zigzag) and a spacing one (the circle) are added, and read back', () => {
    let draft: Draft = emptyDraft('Beyond');
    for (const [kind, id] of [
      ['degree', 'zigzag'],
      ['spacing', 'circle'],
    ] as const) {
      const q = questionFromState(presetState(id)!, kind, '', A);
      expect(q.ok, kind).toBe(true);
      if (!q.ok) return;
      const added = addQuestion(draft, q.question, S, A);
      expect(added.ok && added.draft.questions.at(-1)!.kind, kind).toBe(kind);
      if (added.ok) draft = added.draft;
    }
    const r = readExerciseSet(draftFile(draft), S);
    expect(r.ok && r.set.questions.map((q) => q.kind)).toEqual(['degree', 'spacing']);
  });

  it('a degree question with no single answer (Fig. 2: degrees 2 and 3 tie) is refused in words', () => {
    const q = questionFromState(fig2, 'degree', '', A);
    expect(q.ok).toBe(true);
    if (!q.ok) return;
    const added = addQuestion(emptyDraft('x'), q.question, S, A);
    expect(!added.ok && added.error).toMatch(
      /^Not added: question 1: two degrees tie for the most local/,
    );
  });
});
