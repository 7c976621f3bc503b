import type { Curve, End } from '../spline/index.ts';
import { presetState } from './presets.ts';
import type { AppState } from './state.ts';

/**
 * What a question asks, of the move it sets up (knot k by ΔP): where Q_{k+1} goes, the sign of
 * m_{k+2}, the first segment after k whose D_i is below 4 %, and |ΔQ_k| / |ΔP|.
 */
export type ExerciseKind = 'where' | 'sign' | 'segment' | 'distance';

/** The kinds, in the order a set usually asks them. */
export const EXERCISE_KINDS: readonly ExerciseKind[] = ['where', 'sign', 'segment', 'distance'];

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
}

/** A named sequence of questions (the link's `exercise=ID`). */
export interface ExerciseSet {
  id: string;
  questions: ExerciseQuestion[];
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

/** The built-in sets: `basics` on open curves, `closed` on closed ones. */
export const EXERCISE_SETS: readonly ExerciseSet[] = [
  {
    id: 'basics',
    questions: [
      { kind: 'where', setup: { preset: 'fig2' } },
      { kind: 'sign', setup: { preset: 'fig2' } },
      { kind: 'segment', setup: { preset: 'fig2' } },
      { kind: 'distance', setup: { preset: 'fig2', k: 1, d: [0, 12] } },
      { kind: 'where', setup: { curve: 'open', knots: wave, k: 4, d: [6, -10] } },
      // Not-a-knot ends near the end: D_max is 1.10 there, so the 4 % is of it, not of 1.
      { kind: 'segment', setup: { preset: 'fig2', k: 2, end: 'not-a-knot' } },
    ],
  },
  {
    id: 'closed',
    questions: [
      { kind: 'where', setup: { preset: 'fig3' } },
      { kind: 'sign', setup: { preset: 'fig3', k: 3, d: [8, 8] } },
      { kind: 'segment', setup: { preset: 'fig3' } },
      { kind: 'where', setup: { preset: 'circle' } },
    ],
  },
];

/** The built-in exercise sets' ids (the link's exercise=ID). */
export const EXERCISE_SET_IDS: readonly string[] = EXERCISE_SETS.map((s) => s.id);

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
