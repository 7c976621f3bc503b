import type { Curve, End } from '../spline/index.ts';
import type { LocalAsk } from './exerciseChoice.ts';
import { presetState } from './presets.ts';
import type { AppState } from './state.ts';

/**
 * What a question asks, of the move it sets up (knot k by ΔP): where Q_{k+1} goes, the sign of
 * m_{k+2}, the first segment after k whose D_i is below 4 %, |ΔQ_k| / |ΔP|; beyond the paper
 * (issue 27, src/model/exerciseChoice.ts), which of degree 2, 3 and 5 is the most (or least)
 * local, and whether chord-length spacing keeps the ratio √3 − 2 per step.
 */
export type ExerciseKind = 'where' | 'sign' | 'segment' | 'distance' | 'degree' | 'spacing';

/** The kinds, in the order a set usually asks them. */
export const EXERCISE_KINDS: readonly ExerciseKind[] = [
  'where',
  'sign',
  'segment',
  'distance',
  'degree',
  'spacing',
];

/**
 * A question's move: a preset's knots (its own k and ΔP unless given) or knots of its own, in
 * paper order, as plain JSON (a later issue lets teachers write their own sets).
 */
export interface ExerciseSetup {
  /** A preset id (src/model/presets.ts); or, without one, `curve` and `knots`. */
  preset?: string;
  curve?: Curve;
  /** Knots [x, y] in paper order (open P_1…P_{n−1}, closed P_0…P_n), model units, y up. */
  knots?: [number, number][];
  /** The moved knot (paper index); the preset's when left out. */
  k?: number;
  /** ΔP_k in model units; the preset's when left out. */
  d?: [number, number];
  /** The open curve's end condition; the paper's when left out. */
  end?: End;
}

/** One question: what it asks, of which move. The answer is never stored: it comes from the model. */
export interface ExerciseQuestion {
  kind: ExerciseKind;
  setup: ExerciseSetup;
  /** A segment question's share of D_max the segment must fall below; 4 % when left out. */
  limit?: number;
  /** A degree question asks for the most local degree or the least; `most` when left out. */
  local?: LocalAsk;
  /** The teacher's own words, shown above the question. */
  words?: string;
}

/** A named sequence of questions (the link's `exercise=ID`, or a teacher's set). */
export interface ExerciseSet {
  id: string;
  /** The name shown (a teacher's set); a built-in set is named in the reader's language. */
  title?: string;
  questions: ExerciseQuestion[];
  /** The score (per cent) that passes, for a gradebook (SCORM's mastery score); none: completed. */
  mastery?: number;
}

/** The `format` of an exercise set file. */
export const EXERCISE_FORMAT = 'knotshift-exercises';
/** The exercise set file version written and read. */
export const EXERCISE_VERSION = 1;

/**
 * A question as an exercise set file writes it (README, "Exercise sets"): the kind, the starting
 * figure (a preset, or a curve and its knots; either with an end condition), the move (k, d =
 * ΔP_k; a preset's own when left out), and optionally a segment question's limit, a degree
 * question's `local` (most or least) and words.
 */
export interface ExerciseQuestionFile {
  kind: ExerciseKind;
  figure: { preset: string; end?: End } | { curve: Curve; knots: [number, number][]; end?: End };
  k?: number;
  d?: [number, number];
  limit?: number;
  local?: LocalAsk;
  words?: string;
}

/** An exercise set file (JSON): the two built-in sets are written in it, and so are a teacher's. */
export interface ExerciseSetFile {
  format?: typeof EXERCISE_FORMAT;
  version: typeof EXERCISE_VERSION;
  id?: string;
  title: string;
  mastery?: number;
  questions: ExerciseQuestionFile[];
}

/** A file's question as the exercise part asks it (the file read and checked already). */
export function questionOfFile(q: ExerciseQuestionFile): ExerciseQuestion {
  const setup: ExerciseSetup = { ...q.figure };
  if (q.k !== undefined) setup.k = q.k;
  if (q.d !== undefined) setup.d = q.d;
  const out: ExerciseQuestion = { kind: q.kind, setup };
  if (q.limit !== undefined) out.limit = q.limit;
  if (q.local !== undefined) out.local = q.local;
  if (q.words !== undefined) out.words = q.words;
  return out;
}

/** A few knots of an open curve of our own (not a preset), so the sets are not all Fig. 2. */
const wave: [number, number][] = [
  [10, 40],
  [22, 60],
  [34, 45],
  [46, 62],
  [58, 40],
  [70, 58],
  [82, 42],
  [94, 55],
];

/** Six knots round a closed curve of our own (n = 5): short enough that m₃ is 0.1333, not 0.124. */
const hexagon: [number, number][] = [
  [50, 80],
  [76, 65],
  [76, 35],
  [50, 20],
  [24, 35],
  [24, 65],
];

/** Seven knots round a closed curve of our own (n = 6): its D_{k+2} is 3.86 %, not Fig. 3's 3.66 %. */
const heptagon: [number, number][] = [
  [50, 85],
  [78, 72],
  [85, 42],
  [66, 18],
  [34, 18],
  [15, 42],
  [22, 72],
];

/**
 * The built-in sets: `basics` on open curves, `closed` on closed ones, `beyond` (issue 27) the
 * degree and spacing questions beyond the paper. The rule they keep: **no
 * question is answered by an earlier reveal of its set.** A reveal shows its move whole (the
 * panel's result and why, the live line, every control point before and after, every segment's
 * Dᵢ), so each question's answer — Q_{k+1}′, m_{k+2}, the answer segment's Dᵢ / D_max, m_k — must be
 * none of the points and numbers (to the digits shown) that the earlier questions' reveals showed:
 * its move is not an earlier one's (another curve, n, end condition or knot), and where a long
 * curve's numbers agree with another's to the digits shown, a short curve or one near its end.
 * A choice question (degree, spacing) has a choice, not a number, for its answer: no earlier
 * question of its kind (and, for degree, asking the same most or least local) was revealed with
 * the same choice, so a student cannot copy the earlier answer.
 * tests/parts/exercise/sets.test.ts walks each set and checks it. They are written in the exercise
 * set file format a teacher writes (ExerciseSetFile).
 */
export const EXERCISE_SET_FILES: readonly ExerciseSetFile[] = [
  {
    format: EXERCISE_FORMAT,
    version: 1,
    id: 'basics',
    title: 'Basics: open curves',
    questions: [
      { kind: 'where', figure: { preset: 'fig2' } },
      // Two from the end of a curve of 8 knots: m₈ = 0.0910, not the 0.1243 inside Fig. 2.
      { kind: 'sign', figure: { curve: 'open', knots: wave }, k: 6, d: [0, 10] },
      // The first six of those knots (n = 7): segment 5 is the first below 4 %, with 3.86 %.
      { kind: 'segment', figure: { curve: 'open', knots: wave.slice(0, 6) }, k: 3, d: [0, -8] },
      { kind: 'distance', figure: { preset: 'fig2' }, k: 1, d: [0, 12] },
      { kind: 'where', figure: { curve: 'open', knots: wave }, k: 4, d: [6, -10] },
      // Not-a-knot ends, k = 2: D_max is 1.10 (segment 1). Segment 3 moves 10.52 % of |ΔP| but
      // 9.57 % of D_max, so "below 10 % of the largest" is segment 3, "of |ΔP|" would be 4. (At 4 %
      // the two rules give the same segment for every open curve and k: see the tests.)
      { kind: 'segment', figure: { preset: 'fig2', end: 'not-a-knot' }, k: 2, limit: 0.1 },
    ],
  },
  {
    format: EXERCISE_FORMAT,
    version: 1,
    id: 'closed',
    title: 'Closed curves',
    questions: [
      { kind: 'where', figure: { preset: 'fig3' } },
      { kind: 'sign', figure: { curve: 'closed', knots: hexagon }, k: 1, d: [8, 8] },
      { kind: 'segment', figure: { curve: 'closed', knots: heptagon }, k: 2, d: [-6, 8] },
      { kind: 'where', figure: { preset: 'circle' } },
    ],
  },
  {
    format: EXERCISE_FORMAT,
    version: 1,
    id: 'beyond',
    title: 'Beyond the paper: degrees and spacing',
    questions: [
      // Fig. 2's move at degree 2, 3 and 5: 6, 6 and 10 segments move more than 1 %. (Far from
      // the ends degree 2 and 3 both change 6 at 1 %, so "most local" has no single answer here.)
      { kind: 'degree', figure: { preset: 'fig2' }, local: 'least' },
      // The letter S's chords are uneven: its chord ratios near P₅ are −0.258 … −0.326.
      { kind: 'spacing', figure: { preset: 'letter-s' } },
      // The zigzag's nine knots, P₅: the ends are near enough that degree 2 changes 6, 3 and 5 each 8.
      { kind: 'degree', figure: { preset: 'zigzag' }, local: 'most' },
      // Eight knots round a circle: equal chords, so chord spacing is uniform spacing (−0.268).
      { kind: 'spacing', figure: { preset: 'circle' } },
    ],
  },
];

/**
 * The built-in sets as the part asks them: EXERCISE_SET_FILES converted without the file checks
 * (the exercise part reads the files through the same reader as a teacher's, and the tests check
 * that both agree).
 */
export const EXERCISE_SETS: readonly ExerciseSet[] = EXERCISE_SET_FILES.map((f) => ({
  id: f.id!,
  questions: f.questions.map(questionOfFile),
}));

export { EXERCISE_SET_IDS } from './exerciseIds.ts';

/** The built-in set with this id, or null. */
export function exerciseSet(id: string): ExerciseSet | null {
  return EXERCISE_SETS.find((s) => s.id === id) ?? null;
}

/**
 * The state a question sets up (the move shown on the figure), or null when its setup names no
 * preset we have and gives no knots.
 */
export function questionState(q: ExerciseQuestion): AppState | null {
  const s = q.setup;
  const base: AppState | null = s.preset
    ? presetState(s.preset)
    : s.curve && s.knots
      ? { curve: s.curve, knots: Float64Array.from(s.knots.flat()), k: null, d: [0, 0] }
      : null;
  if (!base) return null;
  const state: AppState = {
    curve: base.curve,
    knots: base.knots,
    k: s.k ?? base.k,
    d: s.d ? [s.d[0], s.d[1]] : [base.d[0], base.d[1]],
  };
  if (s.end && s.end !== 'paper') state.end = s.end;
  return state;
}
