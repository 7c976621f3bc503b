import type { ExerciseKind } from './exercises.ts';

/**
 * What `knotshift-exercise` carries (and embed.html's `knotshift:exercise` message): one revealed
 * question, or the end of the set (`done`, with `kind`, `answer`, `truth` and `correct` null).
 * `answer` is the student's and `truth` the model's: a point [x, y] in model units (where Q_{k+1}
 * goes), a sign 1 or −1 (m_{k+2}), a segment's paper number, |ΔQ_k| / |ΔP| at full precision, a
 * degree 2, 3 or 5 (which is the most or least local), or "stays" / "varies" (the chord ratio).
 * `question` counts from 1 (on `done`, the set's last); `score` includes this question.
 */
export interface KnotShiftExerciseDetail {
  /** The set's id (`basics`, `closed`, `beyond`, or a teacher's set's own). */
  set: string;
  question: number;
  of: number;
  kind: ExerciseKind | null;
  answer: [number, number] | number | string | null;
  truth: [number, number] | number | string | null;
  correct: boolean | null;
  score: { correct: number; total: number };
  done: boolean;
}
