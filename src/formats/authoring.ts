// The authoring view's set in the making (share dialog, "Make a question from this figure"): a
// question from the figure and move shown, reorder, remove, and the set file it makes. Pure: the
// view (src/view/share/authoring.ts) and its wiring (src/app/authoring.ts) hold no rules.
import type { AuthorMessages } from '../i18n/author/en.ts';
import type { TeachMessages } from '../i18n/index.ts';
import {
  EXERCISE_FORMAT,
  EXERCISE_VERSION,
  type ExerciseKind,
  type ExerciseQuestionFile,
  type ExerciseSetFile,
  questionOfFile,
  questionState,
} from '../model/exercises.ts';
import { type AppState, sameState } from '../model/state.ts';
import { type ParsedSet, readExerciseSet } from './exerciseSet.ts';

/** A set being written: its title, pass mark (per cent, or null) and questions, in order. */
export interface Draft {
  title: string;
  mastery: number | null;
  questions: readonly ExerciseQuestionFile[];
}

/** What adding a question gives: the longer draft, or one sentence why it was refused. */
export type Added = { ok: true; draft: Draft } | { ok: false; error: string };

type FileWords = TeachMessages['exercise']['file'];

/** An empty draft titled `title`. */
export function emptyDraft(title: string): Draft {
  return { title, mastery: null, questions: [] };
}

/**
 * A question of `kind` on the figure and move of `state` (its own knots, curve, end, k and ΔP,
 * every number as it is), or the sentence why there is none: no move yet, or a control point's.
 */
export function questionFromState(
  state: AppState,
  kind: ExerciseKind,
  words: string,
  A: AuthorMessages,
): { ok: true; question: ExerciseQuestionFile } | { ok: false; error: string } {
  if (state.mode === 'control') return { ok: false, error: A.controlMode };
  if (state.k === null || (state.d[0] === 0 && state.d[1] === 0))
    return { ok: false, error: A.noMove };
  const knots: [number, number][] = [];
  for (let i = 0; i < state.knots.length; i += 2)
    knots.push([state.knots[i]!, state.knots[i + 1]!]);
  const figure: ExerciseQuestionFile['figure'] = { curve: state.curve, knots };
  if (state.end && state.end !== 'paper') figure.end = state.end;
  const question: ExerciseQuestionFile = { kind, figure, k: state.k, d: [state.d[0], state.d[1]] };
  const w = words.trim();
  if (w) question.words = w;
  return { ok: true, question };
}

/** The draft as an exercise set file (`knotshift-exercises` v1), as the JSON download writes it. */
export function draftFile(draft: Draft): ExerciseSetFile {
  return {
    format: EXERCISE_FORMAT,
    version: EXERCISE_VERSION,
    title: draft.title.trim(),
    ...(draft.mastery === null ? {} : { mastery: draft.mastery }),
    questions: draft.questions.map((q) => structuredClone(q)),
  };
}

/** The draft read as a teacher's file is (the element's reader): the set, or its one sentence. */
export function checkDraft(draft: Draft, S: FileWords): ParsedSet {
  return readExerciseSet(draftFile(draft), S);
}

/**
 * The draft with `question` added last, or why not: the rule of the built-in sets (no earlier
 * reveal answers a later question; src/model/exercises.ts), in its plain case a move identical to
 * an earlier question's, refused here rather than warned of as the reader does for a file; then
 * every check of the reader (a move without an answer for its kind, too many questions …).
 */
export function addQuestion(
  draft: Draft,
  question: ExerciseQuestionFile,
  S: FileWords,
  A: AuthorMessages,
): Added {
  const n = draft.questions.length + 1;
  const state = questionState(questionOfFile(question));
  if (state) {
    const j = draft.questions.findIndex((q) => {
      const t = questionState(questionOfFile(q));
      return t !== null && sameState(t, state);
    });
    if (j >= 0) return { ok: false, error: A.sameMove(n, j + 1) };
  }
  const next: Draft = { ...draft, questions: [...draft.questions, question] };
  // The title and pass mark are checked with the outputs, not here: a question is never lost to them.
  const r = checkDraft({ ...next, title: 'x', mastery: null }, S);
  if (!r.ok) return { ok: false, error: A.refused(r.error) };
  return { ok: true, draft: next };
}

/** The draft with question `i` (0-based) moved `by` places (−1 up, +1 down), or as it is at an end. */
export function moveQuestion(draft: Draft, i: number, by: -1 | 1): Draft {
  const j = i + by;
  if (i < 0 || j < 0 || i >= draft.questions.length || j >= draft.questions.length) return draft;
  const questions = [...draft.questions];
  [questions[i], questions[j]] = [questions[j]!, questions[i]!];
  return { ...draft, questions };
}

/** The draft without question `i` (0-based). */
export function removeQuestion(draft: Draft, i: number): Draft {
  return { ...draft, questions: draft.questions.filter((_, j) => j !== i) };
}

/** A file name from the set's title: lower-case letters, digits and '-', else `fallback`. */
export function fileName(title: string, fallback: string): string {
  const slug = title
    .normalize('NFKD')
    .toLowerCase()
    .replace(/[^a-z0-9]+/g, '-')
    .replace(/^-+|-+$/g, '')
    .slice(0, 40);
  return slug || fallback;
}
