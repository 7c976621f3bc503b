import type { RoomFrame } from '../../formats/classroom.ts';
import type { ExerciseResponse } from '../../model/exerciseGrade.ts';
import type {
  ExerciseRemote,
  ExerciseRemoteView,
  RemoteQuestion,
} from '../../model/exerciseRemote.ts';

/**
 * A room as the exercise part sees it (EXERCISE_REMOTE in its keep map): the newest room frame,
 * played to every mounted part (a language switch mounts a new one, which gets it at once).
 */
export class RoomRemote implements ExerciseRemote {
  private readonly views = new Set<ExerciseRemoteView>();
  private frame: RoomFrame | null = null;
  private points: readonly (readonly [number, number])[] = [];

  constructor(
    readonly role: 'student' | 'teacher',
    private readonly texts: () => { waiting: string; over: string },
    private readonly sendAnswer: (index: number, answer: ExerciseResponse, scale: number) => void,
  ) {}

  attach(view: ExerciseRemoteView): void {
    this.views.add(view);
    this.play(view);
  }

  detach(view: ExerciseRemoteView): void {
    this.views.delete(view);
  }

  send(index: number, answer: ExerciseResponse, scale: number): void {
    this.sendAnswer(index, answer, scale);
  }

  /** The room moved (a frame from the server). */
  update(frame: RoomFrame): void {
    this.frame = frame;
    for (const v of this.views) this.play(v);
  }

  /** The class's guesses (the teacher's projector). */
  cloud(points: readonly (readonly [number, number])[]): void {
    this.points = points;
    for (const v of this.views) v.cloud(points);
  }

  /** The open question, or null. */
  get question(): RemoteQuestion | null {
    const f = this.frame;
    return f?.question && f.set
      ? { set: f.set, index: f.index, total: f.total, question: f.question }
      : null;
  }

  private play(v: ExerciseRemoteView): void {
    const f = this.frame;
    const q = this.question;
    if (!f || !q) {
      const t = this.texts();
      v.idle(f?.phase === 'closed' ? t.over : t.waiting);
      return;
    }
    if (f.phase === 'revealed') v.reveal(q, f.yours);
    else v.ask(q, f.yours);
    if (this.role === 'teacher') v.cloud(this.points);
  }
}
