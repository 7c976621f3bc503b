import {
  type ChoiceKind,
  type DegreeAnswer,
  degreeAnswer,
  type LocalAsk,
  type SpacingAnswer,
  spacingAnswer,
} from './exerciseChoice.ts';
import type { ExerciseKind } from './exercises.ts';
import type { Model } from './model.ts';

/** The share of the move's largest D_i a segment must fall below ("first segment below 4 %"), unless the question gives its own. */
export const SEGMENT_LIMIT = 0.04;
/** A guess of Q_{k+1}′ counts as right within this fraction of |ΔQ_{k+1}| of the true point. */
export const WHERE_TOLERANCE = 0.2;
/**
 * …or within this many screen pixels of it at the figure's scale, whichever is more: on a phone
 * |ΔQ_{k+1}| is 16–24 px, so 20 % of it (3–5 px) is less than a finger can place.
 */
export const WHERE_FLOOR_PX = 12;
/** A guess of |ΔQ_k| / |ΔP| counts as right within this (absolute). */
export const DISTANCE_TOLERANCE = 0.01;

/** A question's answer, computed from the model of its move (knot k by ΔP, knot mode). */
export type ExerciseAnswer =
  | {
      kind: 'where';
      k: number;
      /** The control point asked about, Q_{k+1} (a closed curve wraps). */
      i: number;
      /** m_i, ΔQ_i = m_i ΔP. */
      m: number;
      before: [number, number];
      after: [number, number];
      /** |ΔQ_i|, model units. */
      moved: number;
    }
  | { kind: 'sign'; i: number; m: number; sign: 1 | -1 }
  | {
      kind: 'segment';
      segment: number;
      /** D_i / D_max of the answer's segment and of the one before it (the figure's labels). */
      D: number;
      previous: number;
      /** D_i / D_max from segment k on to the answer's, in order (the why's numbers). */
      path: number[];
      /** The share of D_max asked below (SEGMENT_LIMIT unless the question gave its own). */
      limit: number;
    }
  | { kind: 'distance'; k: number; ratio: number; why: DistanceWhy }
  | DegreeAnswer
  | SpacingAnswer;

/**
 * Which row explains m_k: an open end's with the paper's Q_0 = Q_1 (`end` the doubled control
 * point, `other` the neighbour on the inner side), an open end under another end condition, or
 * an inner knot's (both neighbours; every knot of a closed curve).
 */
export type DistanceWhy =
  | { place: 'paperEnd'; end: number; other: number }
  | { place: 'otherEnd' }
  | { place: 'inner'; before: number; after: number };

/**
 * What the student answered: a point (model units), a sign, a number, or one of a choice
 * question's choices (EXERCISE_CHOICES: a degree "2", "3", "5"; "stays" or "varies").
 */
export type ExerciseResponse =
  | { kind: 'where'; x: number; y: number }
  | { kind: 'sign'; sign: 1 | -1 }
  | { kind: 'segment'; segment: number }
  | { kind: 'distance'; value: number }
  | { kind: ChoiceKind; choice: string };

/** How far off the response was: right or wrong, and for a point or a number the error. */
export interface ExerciseGrade {
  correct: boolean;
  answer: ExerciseAnswer;
  /** where: distance from the true point (model units); distance: |value − ratio|; else 0 or 1 (right, wrong). */
  error: number;
  /** where: error / |ΔQ_{k+1}|; otherwise null. */
  relative: number | null;
}

/** Control point k + j's index (a closed curve wraps round Q_0…Q_n), or null past an open end. */
export function controlIndex(
  model: Pick<Model, 'curve' | 'n'>,
  k: number,
  j: number,
): number | null {
  const i = k + j;
  if (model.curve === 'closed') return ((i % (model.n + 1)) + model.n + 1) % (model.n + 1);
  return i >= 0 && i <= model.n ? i : null;
}

/** Segment i's array index in `D` (open segments 1…n−2 start at index 0; closed 0…n at 0). */
const segmentSlot = (model: Pick<Model, 'first'>, i: number) => i - model.first;

/**
 * The answer of a question of `kind` from the model of its move, or null when the model has no
 * move, is in control mode, or the question does not fit the curve (Q_{k+2} past an open end, no
 * segment after k below `limit` of D_max, SEGMENT_LIMIT unless the question says; two degrees
 * tied for the most or least `local`; no two chord steps each side of k). `strict` (the set
 * file's check) also refuses a spacing question too close to its tolerance to call.
 */
export function exerciseAnswer(
  kind: ExerciseKind,
  model: Model,
  limit = SEGMENT_LIMIT,
  local: LocalAsk = 'most',
  strict = false,
): ExerciseAnswer | null {
  const { k, exact } = model;
  if (k === null || !exact || model.mode !== 'knot') return null;
  if (kind === 'degree') return degreeAnswer(model, local);
  if (kind === 'spacing') return spacingAnswer(model, strict);
  if (kind === 'where') {
    const i = controlIndex(model, k, 1);
    if (i === null) return null;
    const b = model.controlBefore;
    const a = model.controlAfter;
    const before: [number, number] = [b[2 * i]!, b[2 * i + 1]!];
    const after: [number, number] = [a[2 * i]!, a[2 * i + 1]!];
    const moved = Math.hypot(after[0] - before[0], after[1] - before[1]);
    return moved > 0 ? { kind, k, i, m: exact.m[i]!, before, after, moved } : null;
  }
  if (kind === 'sign') {
    const i = controlIndex(model, k, 2);
    if (i === null) return null;
    const m = exact.m[i]!;
    return m === 0 ? null : { kind, i, m, sign: m > 0 ? 1 : -1 };
  }
  if (kind === 'segment') {
    // Away from k to the right (segment k runs from P_k to P_{k+1}); a closed curve wraps, but
    // only half way round (beyond that the other side is nearer). D_i is measured against the
    // move's largest, as the question and the figure's labels say (not-a-knot: D_max = 1.10).
    const count = exact.D.length;
    let max = 0;
    for (const v of exact.D) max = Math.max(max, Math.abs(v));
    if (!(max > 0)) return null;
    const steps = model.curve === 'closed' ? Math.floor(count / 2) : count;
    const path: number[] = [];
    for (let j = 0; j < steps; j++) {
      let i = k + j;
      if (model.curve === 'closed') i %= count;
      const slot = segmentSlot(model, i);
      if (slot < 0 || slot >= count) return null;
      const D = Math.abs(exact.D[slot]!) / max;
      path.push(D);
      if (D < limit)
        return j === 0 ? null : { kind, segment: i, D, previous: path[j - 1]!, path, limit };
    }
    return null;
  }
  const atEnd = model.curve === 'open' && (k === 1 || k === model.n - 1);
  const why: DistanceWhy = !atEnd
    ? { place: 'inner', before: controlIndex(model, k, -1)!, after: controlIndex(model, k, 1)! }
    : model.end === 'paper'
      ? { place: 'paperEnd', end: k === 1 ? 0 : model.n, other: k === 1 ? 2 : model.n - 2 }
      : { place: 'otherEnd' };
  return { kind, k, ratio: Math.abs(exact.m[k]!), why };
}

/**
 * Grades a response against the answer (which the caller computed from the model). A point is
 * right within WHERE_TOLERANCE of the move or within WHERE_FLOOR_PX on screen, whichever is more:
 * `pxPerUnit` is the figure's scale when the guess was placed (screen pixels per model unit; left
 * out, the 20 % rule alone).
 */
export function gradeExercise(
  answer: ExerciseAnswer,
  response: ExerciseResponse,
  pxPerUnit = 0,
): ExerciseGrade {
  if (answer.kind === 'where' && response.kind === 'where') {
    const error = Math.hypot(response.x - answer.after[0], response.y - answer.after[1]);
    const relative = error / answer.moved;
    const floor = pxPerUnit > 0 && Number.isFinite(pxPerUnit) ? WHERE_FLOOR_PX / pxPerUnit : 0;
    const correct = relative <= WHERE_TOLERANCE || error <= floor;
    return { correct, answer, error, relative };
  }
  if (answer.kind === 'sign' && response.kind === 'sign') {
    const correct = response.sign === answer.sign;
    return { correct, answer, error: correct ? 0 : 1, relative: null };
  }
  if (answer.kind === 'segment' && response.kind === 'segment') {
    const error = Math.abs(response.segment - answer.segment);
    return { correct: error === 0, answer, error, relative: null };
  }
  if (answer.kind === 'distance' && response.kind === 'distance') {
    const error = Math.abs(response.value - answer.ratio);
    return { correct: error <= DISTANCE_TOLERANCE, answer, error, relative: null };
  }
  if ((answer.kind === 'degree' || answer.kind === 'spacing') && response.kind === answer.kind) {
    const correct = response.choice === answer.choice;
    return { correct, answer, error: correct ? 0 : 1, relative: null };
  }
  throw new Error(`gradeExercise(): a ${response.kind} response to a ${answer.kind} question`);
}
