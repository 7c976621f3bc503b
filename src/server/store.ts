import type { RoomPhase } from '../formats/classroom.ts';
import type { ExerciseResponse } from '../model/exerciseGrade.ts';
import type { ExerciseKind } from '../model/exercises.ts';

// What the classroom keeps, behind one small interface: sqlite.ts keeps it in SQLite. A move to
// Postgres is one file beside it with the same SQL (docs/classroom.md, "Past one process"):
// every method returns a promise, and the server acknowledges an answer only once putAnswer's
// promise has resolved, that is once the answer is committed.

/** A room as kept. The teacher's secret is kept only as its SHA-256. */
export interface RoomRow {
  code: string;
  secretHash: string;
  set: string | null;
  /** The open question's index in the set (−1 before the first). */
  index: number;
  phase: RoomPhase;
  created: number;
  /** The last action in the room (ms since 1970): a room idle for ROOM_IDLE_MS is removed. */
  touched: number;
}

/** A student as kept: their random id (the page's), the room's number for them, the nickname. */
export interface StudentRow {
  id: string;
  /** 1, 2, … in the order they joined: the results' anonymous "s1", "s2". */
  n: number;
  nick: string;
}

/** One answer as kept: one per student and question (a second replaces the first). */
export interface AnswerRow {
  set: string;
  index: number;
  student: string;
  kind: ExerciseKind;
  answer: ExerciseResponse;
  correct: boolean;
  at: number;
}

/** The classroom's store. */
export interface Store {
  /** Adds a room; false when the code is taken. */
  createRoom(row: RoomRow): Promise<boolean>;
  room(code: string): Promise<RoomRow | null>;
  /** Sets the room's set, question and phase, and touches it. */
  updateRoom(
    code: string,
    patch: Pick<RoomRow, 'set' | 'index' | 'phase'>,
    now: number,
  ): Promise<void>;
  /** How many rooms are kept. */
  roomCount(): Promise<number>;
  /** Adds a student to a room (or renames one there already, when `nick` is not null); their row. */
  joinStudent(code: string, id: string, nick: string | null, now: number): Promise<StudentRow>;
  students(code: string): Promise<StudentRow[]>;
  /** Keeps an answer, replacing the student's earlier one to the same question; resolves once committed. */
  putAnswer(code: string, row: AnswerRow): Promise<void>;
  /** A room's answers, to one question (`set`, `index`) or all of them, in the order given. */
  answers(code: string, question?: { set: string; index: number }): Promise<AnswerRow[]>;
  /** Removes the rooms idle since before `before` (ms), with their students and answers; how many. */
  expire(before: number): Promise<number>;
  close(): Promise<void>;
}

/** A room untouched this long (ms) is removed: 12 hours. */
export const ROOM_IDLE_MS = 12 * 60 * 60 * 1000;
