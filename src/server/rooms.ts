import { createHash, timingSafeEqual } from 'node:crypto';
import {
  type ClassFrame,
  type ClientMessage,
  type ErrorCode,
  formatResultsCsv,
  makeRoomCode,
  type RoomFrame,
  type ServerMessage,
  truthOf,
} from '../formats/classroom.ts';
import { EXERCISE_CHOICES } from '../model/exerciseChoice.ts';
import { type ExerciseAnswer, exerciseAnswer, gradeExercise } from '../model/exerciseGrade.ts';
import { type ExerciseSet, exerciseSet, questionState } from '../model/exercises.ts';
import { buildModel, unsolvable } from '../model/model.ts';
import { type AnswerRow, ROOM_IDLE_MS, type RoomRow, type Store } from './store.ts';

/** Sockets one room takes (students and teacher tabs): a lecture hall and then some. */
export const MAX_ROOM_SOCKETS = 500;
/** Rooms one process keeps at once (expired ones do not count). */
export const MAX_ROOMS = 1000;

/** One connection as the rooms see it: where to send, and who it said it is. */
export interface Session {
  send(message: ServerMessage): void;
  room: string | null;
  role: 'student' | 'teacher' | null;
  /** A student's random id (the page keeps it, so a reconnect is the same student). */
  student: string | null;
}

/** A room in memory: its row, its connections and the open question's answers. */
interface Hub {
  row: RoomRow;
  students: Set<Session>;
  teachers: Set<Session>;
  /** The open question's answers, by student (one each). */
  answers: Map<string, AnswerRow>;
  joined: number;
  nicks: Map<string, string>;
  /** A class frame is on its way to the teachers (several answers in one tick send one). */
  pending: boolean;
}

const sha256 = (s: string) => createHash('sha256').update(s).digest('hex');
const sameHash = (a: string, b: string) =>
  a.length === b.length && timingSafeEqual(Buffer.from(a), Buffer.from(b));

/** A question's answer from the model of its move, or null when it does not fit. */
function answerOf(set: ExerciseSet, index: number): ExerciseAnswer | null {
  const q = set.questions[index];
  const state = q && questionState(q);
  if (!q || !state || unsolvable(state) !== null) return null;
  return exerciseAnswer(q.kind, buildModel(state), q.limit, q.local);
}

/** What a refused action says. */
class Refused extends Error {
  constructor(
    readonly code: ErrorCode,
    message: string,
  ) {
    super(message);
  }
}

/**
 * The rooms of one process: a teacher creates one (a code and a secret), students join it, the
 * teacher picks a set and opens its questions one by one, students answer, the teacher reveals.
 * Every change goes to the store first; a student's answer is acknowledged once kept. Grading is
 * the exercise part's own (exerciseAnswer, gradeExercise), from the set's moves.
 */
export class Classroom {
  private readonly hubs = new Map<string, Hub>();
  private readonly loading = new Map<string, Promise<Hub | null>>();
  /** Answers computed once per set and question. */
  private readonly truths = new Map<string, ExerciseAnswer | null>();

  constructor(
    private readonly store: Store,
    private readonly options: { now?: () => number; random?: () => number } = {},
  ) {}

  private now(): number {
    return this.options.now?.() ?? Date.now();
  }

  /** A new room: its code and the teacher's secret (32 hex digits), or null when the process is full. */
  async createRoom(secret: string): Promise<{ room: string } | null> {
    await this.store.expire(this.now() - ROOM_IDLE_MS);
    if ((await this.store.roomCount()) >= MAX_ROOMS) return null;
    const random = this.options.random ?? Math.random;
    const now = this.now();
    for (let tries = 0; tries < 20; tries++) {
      const code = makeRoomCode(random);
      const row: RoomRow = {
        code,
        secretHash: sha256(secret),
        set: null,
        index: -1,
        phase: 'waiting',
        created: now,
        touched: now,
      };
      if (await this.store.createRoom(row)) return { room: code };
    }
    return null;
  }

  /** The room's results as CSV, or null when the secret is not the room's (or there is no room). */
  async exportCsv(code: string, secret: string): Promise<string | null> {
    const row = await this.store.room(code);
    if (!row || !sameHash(row.secretHash, sha256(secret))) return null;
    const n = new Map((await this.store.students(code)).map((s) => [s.id, s.n]));
    const rows = (await this.store.answers(code)).map((a) => ({
      set: a.set,
      question: a.index + 1,
      kind: a.kind,
      student: `s${n.get(a.student) ?? 0}`,
      answer: a.answer,
      correct: a.correct,
      at: a.at,
    }));
    return formatResultsCsv(rows);
  }

  /** Removes rooms idle for ROOM_IDLE_MS, and their connections' hubs. */
  async sweep(): Promise<number> {
    const before = this.now() - ROOM_IDLE_MS;
    for (const [code, hub] of this.hubs)
      if (hub.row.touched < before && hub.students.size + hub.teachers.size === 0)
        this.hubs.delete(code);
    return this.store.expire(before);
  }

  /** Acts on one frame of a connection; a refusal goes back to it as an error frame. */
  async handle(session: Session, message: ClientMessage): Promise<void> {
    try {
      await this.act(session, message);
    } catch (e) {
      if (!(e instanceof Refused)) throw e;
      session.send({ type: 'error', code: e.code, message: e.message });
    }
  }

  /** A connection closed. */
  leave(session: Session): void {
    const hub = session.room ? this.hubs.get(session.room) : undefined;
    if (!hub) return;
    hub.students.delete(session);
    hub.teachers.delete(session);
  }

  /** Connections and rooms in memory (the bench prints them). */
  get counts(): { rooms: number; sockets: number } {
    let sockets = 0;
    for (const h of this.hubs.values()) sockets += h.students.size + h.teachers.size;
    return { rooms: this.hubs.size, sockets };
  }

  private async hub(code: string): Promise<Hub | null> {
    const had = this.hubs.get(code);
    if (had) return had;
    let p = this.loading.get(code);
    if (!p) {
      p = this.load(code);
      this.loading.set(code, p);
      p.finally(() => this.loading.delete(code));
    }
    return p;
  }

  /** A room's hub from the store (after a restart: where the room stood, its answers). */
  private async load(code: string): Promise<Hub | null> {
    const row = await this.store.room(code);
    if (!row) return null;
    const students = await this.store.students(code);
    const hub: Hub = {
      row,
      students: new Set(),
      teachers: new Set(),
      answers: new Map(),
      joined: students.length,
      nicks: new Map(students.filter((s) => s.nick).map((s) => [s.id, s.nick])),
      pending: false,
    };
    if (row.set !== null && row.index >= 0)
      for (const a of await this.store.answers(code, { set: row.set, index: row.index }))
        hub.answers.set(a.student, a);
    this.hubs.set(code, hub);
    return hub;
  }

  private truth(set: ExerciseSet, index: number): ExerciseAnswer | null {
    const key = `${set.id}/${index}`;
    if (!this.truths.has(key)) this.truths.set(key, answerOf(set, index));
    return this.truths.get(key)!;
  }

  private async joined(session: Session): Promise<Hub> {
    const hub = session.room ? await this.hub(session.room) : null;
    if (!hub) throw new Refused('not-joined', 'join a room first');
    return hub;
  }

  private async teacher(session: Session, secret: string): Promise<Hub> {
    const hub = await this.joined(session);
    if (!sameHash(hub.row.secretHash, sha256(secret)))
      throw new Refused('forbidden', "only the room's teacher may do that");
    return hub;
  }

  private async act(session: Session, m: ClientMessage): Promise<void> {
    if (m.type === 'ping') return session.send({ type: 'pong' });
    if (m.type === 'join') {
      const hub = await this.hub(m.room);
      if (!hub) throw new Refused('no-room', `there is no room ${m.room}`);
      if (m.role === 'teacher' && !sameHash(hub.row.secretHash, sha256(m.secret)))
        throw new Refused('forbidden', `that is not room ${m.room}'s secret`);
      const again = session.room === m.room;
      if (!again && hub.students.size + hub.teachers.size >= MAX_ROOM_SOCKETS)
        throw new Refused(
          'room-full',
          `room ${m.room} has ${MAX_ROOM_SOCKETS} connections already`,
        );
      if (session.room && !again) this.leave(session);
      session.room = m.room;
      session.role = m.role;
      if (m.role === 'teacher') {
        session.student = null;
        hub.students.delete(session);
        hub.teachers.add(session);
      } else {
        const s = await this.store.joinStudent(m.room, m.student, m.nick || null, this.now());
        hub.joined = Math.max(hub.joined, s.n);
        if (s.nick) hub.nicks.set(s.id, s.nick);
        session.student = m.student;
        hub.teachers.delete(session);
        hub.students.add(session);
      }
      session.send({ type: 'joined', role: m.role });
      session.send(this.roomFrame(hub, session));
      if (m.role === 'teacher') session.send(this.classFrame(hub));
      else this.tellTeachers(hub);
      return;
    }
    if (m.type === 'nick') {
      const hub = await this.joined(session);
      if (session.role !== 'student' || !session.student)
        throw new Refused('not-joined', 'only a student has a nickname');
      await this.store.joinStudent(hub.row.code, session.student, m.nick, this.now());
      if (m.nick) hub.nicks.set(session.student, m.nick);
      else hub.nicks.delete(session.student);
      this.tellTeachers(hub);
      return;
    }
    if (m.type === 'answer') {
      const hub = await this.joined(session);
      if (session.role !== 'student' || !session.student)
        throw new Refused('not-joined', 'only a student answers');
      const row = hub.row;
      const set = row.set ? exerciseSet(row.set) : null;
      if (row.phase !== 'question' || !set || m.question !== row.index)
        throw new Refused('not-open', `question ${m.question + 1} is not open`);
      const truth = this.truth(set, row.index);
      if (!truth) throw new Refused('not-open', `question ${m.question + 1} has no answer`);
      if (truth.kind !== m.answer.kind)
        throw new Refused(
          'wrong-kind',
          `question ${m.question + 1} asks for ${truth.kind}, not ${m.answer.kind}`,
        );
      const grade = gradeExercise(truth, m.answer, m.scale);
      const answer: AnswerRow = {
        set: set.id,
        index: row.index,
        student: session.student,
        kind: truth.kind,
        answer: m.answer,
        correct: grade.correct,
        at: this.now(),
      };
      await this.store.putAnswer(row.code, answer);
      row.touched = answer.at;
      // The room may have moved on while the answer was kept: it is kept, but not counted here.
      if (hub.row.index === answer.index && hub.row.set === answer.set)
        hub.answers.set(session.student, answer);
      session.send({ type: 'ack', question: m.question, answered: hub.answers.size });
      this.tellTeachers(hub);
      return;
    }
    const hub = await this.teacher(session, m.secret);
    const row = hub.row;
    if (m.type === 'set') {
      const set = exerciseSet(m.set);
      if (!set) throw new Refused('bad-message', `there is no exercise set "${m.set}"`);
      await this.move(hub, { set: set.id, index: -1, phase: 'waiting' });
      return;
    }
    const set = row.set ? exerciseSet(row.set) : null;
    if (!set) throw new Refused('not-open', 'pick an exercise set first');
    if (m.type === 'next') {
      // Past a question that does not fit (a bad setup) to the next that does.
      let i = row.index + 1;
      while (i < set.questions.length && !this.truth(set, i)) i++;
      await this.move(
        hub,
        i < set.questions.length
          ? { set: set.id, index: i, phase: 'question' }
          : { set: set.id, index: set.questions.length, phase: 'closed' },
      );
      return;
    }
    if (row.phase !== 'question') throw new Refused('not-open', 'no question is open');
    await this.move(hub, { set: set.id, index: row.index, phase: 'revealed' });
  }

  /** The room moves (kept first), and every connection is told. */
  private async move(hub: Hub, p: Pick<RoomRow, 'set' | 'index' | 'phase'>): Promise<void> {
    const now = this.now();
    const same = p.set === hub.row.set && p.index === hub.row.index;
    await this.store.updateRoom(hub.row.code, p, now);
    Object.assign(hub.row, p, { touched: now });
    if (!same) hub.answers.clear();
    for (const s of hub.students) s.send(this.roomFrame(hub, s));
    for (const s of hub.teachers) s.send(this.roomFrame(hub, s));
    hub.pending = false;
    const frame = this.classFrame(hub);
    for (const s of hub.teachers) s.send(frame);
  }

  /** The room as `session` may see it: the truth only once revealed, a student's own answer only. */
  private roomFrame(hub: Hub, session: Session): RoomFrame {
    const r = hub.row;
    const set = r.set ? exerciseSet(r.set) : null;
    const open = set && (r.phase === 'question' || r.phase === 'revealed');
    const truth = open && r.phase === 'revealed' ? this.truth(set, r.index) : null;
    const yours =
      open && session.student ? (hub.answers.get(session.student)?.answer ?? null) : null;
    return {
      type: 'room',
      room: r.code,
      phase: r.phase,
      set: r.set,
      index: r.index,
      total: set?.questions.length ?? 0,
      question: open ? (set.questions[r.index] ?? null) : null,
      truth: truth ? truthOf(truth) : null,
      yours,
    };
  }

  /** The class's answers to the open question (the teachers' projector). */
  private classFrame(hub: Hub): ClassFrame {
    const r = hub.row;
    const set = r.set ? exerciseSet(r.set) : null;
    const open = set && (r.phase === 'question' || r.phase === 'revealed');
    const frame: ClassFrame = {
      type: 'class',
      joined: hub.joined,
      answered: open ? hub.answers.size : 0,
      index: open ? r.index : -1,
      kind: open ? (set.questions[r.index]?.kind ?? null) : null,
      points: [],
      signs: [0, 0],
      segments: {},
      values: [],
      choices: {},
      correct: null,
      nicks: [...hub.nicks.values()],
    };
    if (!open) return frame;
    const kind = frame.kind;
    if (kind === 'degree' || kind === 'spacing')
      for (const c of EXERCISE_CHOICES[kind]) frame.choices[c] = 0;
    let correct = 0;
    for (const a of hub.answers.values()) {
      if (a.correct) correct++;
      const v = a.answer;
      if (v.kind === 'where') frame.points.push([v.x, v.y]);
      else if (v.kind === 'sign') frame.signs[v.sign > 0 ? 0 : 1]++;
      else if (v.kind === 'segment')
        frame.segments[v.segment] = (frame.segments[v.segment] ?? 0) + 1;
      else if (v.kind === 'distance') frame.values.push(v.value);
      else frame.choices[v.choice] = (frame.choices[v.choice] ?? 0) + 1;
    }
    if (r.phase === 'revealed') frame.correct = correct;
    return frame;
  }

  /** The teachers get the class's answers once this tick's frames are handled (one frame for many answers). */
  private tellTeachers(hub: Hub): void {
    if (hub.pending || hub.teachers.size === 0) return;
    hub.pending = true;
    setImmediate(() => {
      if (!hub.pending) return;
      hub.pending = false;
      const frame = this.classFrame(hub);
      for (const s of hub.teachers) s.send(frame);
    });
  }
}
