import type { ExerciseResponse } from './exerciseGrade.ts';
import type { ExerciseQuestion } from './exercises.ts';

/**
 * Where a widget's keep map holds a room (the live classroom, docs/classroom.md): the exercise
 * part then asks the room's questions instead of running a set of its own.
 */
export const EXERCISE_REMOTE = 'exercise-remote';

/** A question a room has open (or has revealed). */
export interface RemoteQuestion {
  set: string;
  /** Its index in the set, from 0. */
  index: number;
  total: number;
  question: ExerciseQuestion;
}

/** What the room tells the exercise part to show. */
export interface ExerciseRemoteView {
  /** No question open (before the first, between sets, the set's end): `text` says why. */
  idle(text: string): void;
  /** A question open; `sent` is the student's answer already kept (a reconnect), else null. */
  ask(q: RemoteQuestion, sent: ExerciseResponse | null): void;
  /** The question revealed, with the student's kept answer (null: none sent). */
  reveal(q: RemoteQuestion, sent: ExerciseResponse | null): void;
  /** The teacher's projector: every student's guess of the point (model units). */
  cloud(points: readonly (readonly [number, number])[]): void;
}

/**
 * A room driving the exercise part: a student's (the answer controls and Send) or a teacher's
 * (the question on the projector, the class's guesses on the figure, no answer controls).
 */
export interface ExerciseRemote {
  readonly role: 'student' | 'teacher';
  /** The part shows the room from now on (the room replays where it stands at once). */
  attach(view: ExerciseRemoteView): void;
  detach(view: ExerciseRemoteView): void;
  /** A student sends their answer to question `index`; `scale` is the figure's px per model unit. */
  send(index: number, answer: ExerciseResponse, scale: number): void;
}
