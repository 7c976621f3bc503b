import type { TeachMessages } from '../i18n/index.ts';
import { degreeCounts, LOCAL_ASKS, spacingVerdict } from '../model/exerciseChoice.ts';
import { exerciseAnswer, SEGMENT_LIMIT } from '../model/exerciseGrade.ts';
import {
  EXERCISE_FORMAT,
  EXERCISE_KINDS,
  EXERCISE_VERSION,
  type ExerciseQuestionFile,
  type ExerciseSet,
  type ExerciseSetFile,
  questionOfFile,
  questionState,
} from '../model/exercises.ts';
import { MAX_KNOTS } from '../model/limits.ts';
import { buildModel, type Model, unsolvable } from '../model/model.ts';
import { presets } from '../model/presets.ts';
import { fewestKnots, sameState } from '../model/state.ts';
import { ENDS, knotRange, minKnots, nFromKnotCount } from '../spline/index.ts';

/** The longest exercise set text read: 1 MB (a set of 50 questions of 200 knots each is ~0.3 MB). */
export const MAX_SET_TEXT = 1_000_000;
/** The most questions in a set. */
export const MAX_QUESTIONS = 50;
/** The most knots of one question's own figure (a lesson's figure, not a stress test). */
export const MAX_SET_KNOTS = Math.min(1_000, MAX_KNOTS);
/** The longest title and the longest words of a question. */
export const MAX_TITLE = 200;
export const MAX_WORDS = 1_000;

/** The set read: the set the exercise part runs, and warnings (the set still runs). */
export type ParsedSet =
  | { ok: true; set: ExerciseSet; file: ExerciseSetFile; warnings: string[] }
  | { ok: false; error: string };

type S = TeachMessages['exercise']['file'];

class Reject extends Error {}

/** The presets a question may start from: not the stress tests of many thousand knots. */
const LESSON_PRESETS = presets.filter((p) => !p.stress && p.knots.length / 2 <= MAX_SET_KNOTS);

const SET_KEYS = ['format', 'version', 'id', 'title', 'mastery', 'questions'];
const QUESTION_KEYS = ['kind', 'figure', 'k', 'd', 'limit', 'local', 'words'];
const FIGURE_KEYS = ['preset', 'curve', 'knots', 'end'];

const show = (v: unknown) => {
  const s = v === undefined ? 'nothing' : (JSON.stringify(v) ?? String(v));
  return s.length > 30 ? `${s.slice(0, 30)}…` : s;
};
const isObject = (v: unknown): v is Record<string, unknown> =>
  typeof v === 'object' && v !== null && !Array.isArray(v);
const finite = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);
const isPair = (v: unknown): v is [number, number] =>
  Array.isArray(v) && v.length === 2 && finite(v[0]) && finite(v[1]);

function onlyKeys(o: Record<string, unknown>, known: string[], where: string, S: S): void {
  for (const key of Object.keys(o))
    if (!known.includes(key)) throw new Reject(S.unknownKey(where, show(key), known.join(', ')));
}

/** One question of the file, checked: its figure, its move, and that the move answers its kind. */
function readQuestion(v: unknown, where: string, S: S): ExerciseQuestionFile {
  if (!isObject(v)) throw new Reject(S.notQuestion(where));
  onlyKeys(v, QUESTION_KEYS, where, S);
  const kind = v.kind;
  if (typeof kind !== 'string' || !(EXERCISE_KINDS as readonly string[]).includes(kind))
    throw new Reject(S.badKind(where, show(kind), EXERCISE_KINDS.join(', ')));
  const f = v.figure;
  if (!isObject(f)) throw new Reject(S.badFigure(where));
  onlyKeys(f, FIGURE_KEYS, where, S);
  const end = f.end;
  if (end !== undefined && !(typeof end === 'string' && (ENDS as readonly string[]).includes(end)))
    throw new Reject(S.badEnd(where, show(end), ENDS.join(', ')));
  let figure: ExerciseQuestionFile['figure'];
  let count: number;
  let curve: 'open' | 'closed';
  if (f.preset !== undefined) {
    if (f.curve !== undefined || f.knots !== undefined) throw new Reject(S.presetAndKnots(where));
    const p = LESSON_PRESETS.find((x) => x.id === f.preset);
    if (!p)
      throw new Reject(
        S.unknownPreset(where, show(f.preset), LESSON_PRESETS.map((x) => x.id).join(', ')),
      );
    figure = { preset: p.id };
    curve = p.curve;
    count = p.knots.length / 2;
  } else {
    if (f.curve !== 'open' && f.curve !== 'closed') {
      if (f.curve === undefined && f.knots === undefined) throw new Reject(S.badFigure(where));
      throw new Reject(S.badCurve(where, show(f.curve)));
    }
    curve = f.curve;
    const knots = f.knots;
    const min = minKnots(curve);
    if (!Array.isArray(knots) || knots.length < min || knots.length > MAX_SET_KNOTS)
      throw new Reject(
        S.badKnots(
          where,
          min,
          MAX_SET_KNOTS,
          Array.isArray(knots) ? String(knots.length) : show(knots),
        ),
      );
    const first = curve === 'open' ? 1 : 0;
    knots.forEach((p, j) => {
      if (!isPair(p)) throw new Reject(S.badKnot(where, j + first, show(p)));
    });
    figure = { curve, knots: (knots as [number, number][]).map(([x, y]) => [x, y]) };
    count = knots.length;
  }
  if (end !== undefined && curve === 'open') {
    const min = fewestKnots(curve, end as (typeof ENDS)[number]);
    if (count < min) throw new Reject(S.tooFewForEnd(where, end as string, min, count));
  }
  if (end !== undefined) figure.end = end as (typeof ENDS)[number];
  const q: ExerciseQuestionFile = { kind: kind as ExerciseQuestionFile['kind'], figure };
  if (!('preset' in figure) && (v.k === undefined || v.d === undefined))
    throw new Reject(S.noMove(where));
  if (v.k !== undefined) {
    const [lo, hi] = knotRange(nFromKnotCount(count, curve), curve);
    const k = v.k;
    if (!Number.isInteger(k) || (k as number) < lo || (k as number) > hi)
      throw new Reject(S.badK(where, lo, hi, show(k)));
    q.k = k as number;
  }
  if (v.d !== undefined) {
    if (!isPair(v.d) || (v.d[0] === 0 && v.d[1] === 0)) throw new Reject(S.badD(where, show(v.d)));
    q.d = [v.d[0], v.d[1]];
  }
  if (v.limit !== undefined) {
    if (kind !== 'segment') throw new Reject(S.limitNotSegment(where));
    if (!finite(v.limit) || v.limit <= 0 || v.limit >= 1)
      throw new Reject(S.badLimit(where, show(v.limit)));
    q.limit = v.limit;
  }
  if (v.local !== undefined) {
    if (kind !== 'degree') throw new Reject(S.localNotDegree(where));
    if (!(LOCAL_ASKS as readonly unknown[]).includes(v.local))
      throw new Reject(S.badLocal(where, show(v.local)));
    q.local = v.local as (typeof LOCAL_ASKS)[number];
  }
  if (v.words !== undefined) {
    if (typeof v.words !== 'string' || v.words.length > MAX_WORDS)
      throw new Reject(S.badWords(where, MAX_WORDS));
    q.words = v.words;
  }
  // The move must solve and must answer the question (Q_{k+2} on an open curve, a segment below
  // the limit): what the part would otherwise skip is refused here, with the question named.
  const state = questionState(questionOfFile(q))!;
  const problem = unsolvable(state);
  if (problem) throw new Reject(S.unsolvable(where, problem));
  const model = buildModel(state);
  if (!exerciseAnswer(q.kind, model, q.limit, q.local, true))
    throw new Reject(noAnswer(q, model, where, S));
  return q;
}

/** Why question `q`'s move has no answer, in one sentence naming the question. */
function noAnswer(q: ExerciseQuestionFile, model: Model, where: string, S: S): string {
  const N = S.noAnswer;
  if (q.kind === 'segment')
    return N.segment(where, String(Math.round(100 * (q.limit ?? SEGMENT_LIMIT) * 100) / 100));
  if (q.kind === 'degree') {
    const counts = degreeCounts(model);
    if (!Array.isArray(counts)) return N.degreeFew(where, counts.degree, counts.fewest);
    const list = counts.map((c): [number, number] => [c.degree, c.changed]);
    return N.degreeTie(where, q.local ?? 'most', list);
  }
  if (q.kind === 'spacing') {
    const v = spacingVerdict(model, true);
    const off = (x: number) => x.toFixed(3);
    if ('problem' in v && v.problem === 'end') return N.spacingEnd(where, off(v.worst));
    if ('problem' in v && v.problem === 'close') return N.spacingClose(where, off(v.worst));
    return N.spacingSteps(where);
  }
  return N[q.kind](where);
}

/** The file's top level and each question, in order; the first problem found is thrown. */
function read(value: unknown, S: S): { file: ExerciseSetFile; warnings: string[] } {
  if (!isObject(value)) throw new Reject(S.notObject);
  onlyKeys(value, SET_KEYS, S.set, S);
  if (value.format !== undefined && value.format !== EXERCISE_FORMAT)
    throw new Reject(S.badFormat(show(value.format)));
  if (value.version !== EXERCISE_VERSION) throw new Reject(S.badVersion(show(value.version)));
  const title = value.title;
  if (typeof title !== 'string' || title.trim() === '' || title.length > MAX_TITLE)
    throw new Reject(S.badTitle(MAX_TITLE, show(title)));
  const id = value.id;
  if (id !== undefined && !(typeof id === 'string' && /^[\w-]{1,40}$/.test(id)))
    throw new Reject(S.badId(show(id)));
  const mastery = value.mastery;
  if (mastery !== undefined && !(finite(mastery) && mastery >= 0 && mastery <= 100))
    throw new Reject(S.badMastery(show(mastery)));
  const list = value.questions;
  if (!Array.isArray(list) || list.length === 0 || list.length > MAX_QUESTIONS)
    throw new Reject(
      S.badQuestions(MAX_QUESTIONS, Array.isArray(list) ? String(list.length) : show(list)),
    );
  const questions = list.map((q, i) => readQuestion(q, S.question(i + 1), S));
  const file: ExerciseSetFile = {
    format: EXERCISE_FORMAT,
    version: EXERCISE_VERSION,
    ...(id === undefined ? {} : { id: id as string }),
    title,
    ...(mastery === undefined ? {} : { mastery }),
    questions,
  };
  return { file, warnings: repeats(questions, S) };
}

/**
 * The built-in sets' rule (src/model/exercises.ts: no question is answered by an earlier reveal),
 * for a teacher's set a warning, not a refusal: a teacher may mean to ask the same move twice (its
 * point, then its sign). Checked here is the plain case, a move identical to an earlier one's.
 */
function repeats(questions: ExerciseQuestionFile[], S: S): string[] {
  const states = questions.map((q) => questionState(questionOfFile(q))!);
  const out: string[] = [];
  states.forEach((s, i) => {
    const j = states.findIndex((t) => sameState(t, s));
    if (j < i) out.push(S.repeats(S.question(i + 1), j + 1));
  });
  return out;
}

/**
 * Reads an exercise set: JSON text (a teacher's file, the element's `exercise-set`) or a value
 * already parsed (the built-in sets). Untrusted input: at most MAX_SET_TEXT characters and
 * MAX_QUESTIONS questions, known fields only, every figure solved and every question answerable.
 * A bad set gives one sentence in `strings`' language naming the question and the field.
 */
export function readExerciseSet(input: unknown, strings: S): ParsedSet {
  const S = strings;
  let value = input;
  if (typeof input === 'string') {
    if (input.length > MAX_SET_TEXT)
      return {
        ok: false,
        error: S.tooLong(input.length.toLocaleString('en'), MAX_SET_TEXT.toLocaleString('en')),
      };
    try {
      value = JSON.parse(input);
    } catch {
      return { ok: false, error: S.notJson };
    }
  }
  try {
    const { file, warnings } = read(value, S);
    const set: ExerciseSet = {
      id: file.id ?? 'teacher',
      title: file.title,
      questions: file.questions.map(questionOfFile),
    };
    if (file.mastery !== undefined) set.mastery = file.mastery;
    return { ok: true, set, file, warnings };
  } catch (e) {
    if (e instanceof Reject) return { ok: false, error: e.message };
    throw e;
  }
}

/** The set as compact JSON in base64url (UTF-8): the link's `exercise-set=` value, exact. */
export function encodeSetLink(file: ExerciseSetFile): string {
  const bytes = new TextEncoder().encode(JSON.stringify(file));
  let binary = '';
  for (const b of bytes) binary += String.fromCharCode(b);
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/**
 * The JSON text of an `exercise-set` value: itself when it is JSON (starts with "{"), else
 * decoded from base64url (the link's form); undecodable text is returned as it is, for the
 * reader to refuse as not JSON.
 */
export function setText(value: string): string {
  // Too long to read at all: as it is, for the reader's "too long" (not trimmed to nothing).
  if (value.length > MAX_SET_TEXT) return value;
  const t = value.trim();
  if (t.startsWith('{')) return t;
  try {
    const binary = atob(t.replace(/-/g, '+').replace(/_/g, '/'));
    const bytes = Uint8Array.from(binary, (c) => c.charCodeAt(0));
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    return t;
  }
}
