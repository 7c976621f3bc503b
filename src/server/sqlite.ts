import Database from 'better-sqlite3';
import type { RoomPhase } from '../formats/classroom.ts';
import type { ExerciseKind } from '../model/exercises.ts';
import type { AnswerRow, RoomRow, Store, StudentRow } from './store.ts';

// The classroom's store in SQLite (better-sqlite3 12.x), WAL mode, synchronous=FULL: a promise
// that resolved has committed, and an answer it kept survives a kill -9 of the process (and a
// power cut). The SQL is plain enough to run on Postgres as written (docs/classroom.md).

const SCHEMA = `
CREATE TABLE IF NOT EXISTS rooms (
  code TEXT PRIMARY KEY,
  secret_hash TEXT NOT NULL,
  set_id TEXT,
  idx INTEGER NOT NULL,
  phase TEXT NOT NULL,
  created INTEGER NOT NULL,
  touched INTEGER NOT NULL
);
CREATE TABLE IF NOT EXISTS students (
  room TEXT NOT NULL REFERENCES rooms(code) ON DELETE CASCADE,
  id TEXT NOT NULL,
  n INTEGER NOT NULL,
  nick TEXT NOT NULL,
  joined INTEGER NOT NULL,
  PRIMARY KEY (room, id)
);
CREATE TABLE IF NOT EXISTS answers (
  room TEXT NOT NULL REFERENCES rooms(code) ON DELETE CASCADE,
  set_id TEXT NOT NULL,
  idx INTEGER NOT NULL,
  student TEXT NOT NULL,
  kind TEXT NOT NULL,
  answer TEXT NOT NULL,
  correct INTEGER NOT NULL,
  at INTEGER NOT NULL,
  PRIMARY KEY (room, set_id, idx, student)
);
CREATE INDEX IF NOT EXISTS rooms_touched ON rooms (touched);
`;

interface RoomRecord {
  code: string;
  secret_hash: string;
  set_id: string | null;
  idx: number;
  phase: RoomPhase;
  created: number;
  touched: number;
}
interface AnswerRecord {
  set_id: string;
  idx: number;
  student: string;
  kind: ExerciseKind;
  answer: string;
  correct: number;
  at: number;
}

const roomOf = (r: RoomRecord): RoomRow => ({
  code: r.code,
  secretHash: r.secret_hash,
  set: r.set_id,
  index: r.idx,
  phase: r.phase,
  created: r.created,
  touched: r.touched,
});
const answerOf = (r: AnswerRecord): AnswerRow => ({
  set: r.set_id,
  index: r.idx,
  student: r.student,
  kind: r.kind,
  answer: JSON.parse(r.answer),
  correct: r.correct === 1,
  at: r.at,
});

/** Opens (or creates) the store in `file` (':memory:' for tests). */
export function openSqliteStore(file: string): Store {
  const db = new Database(file);
  db.pragma('journal_mode = WAL');
  db.pragma('synchronous = FULL');
  db.pragma('foreign_keys = ON');
  db.pragma('busy_timeout = 5000');
  db.exec(SCHEMA);
  const q = {
    insertRoom: db.prepare(
      `INSERT INTO rooms (code, secret_hash, set_id, idx, phase, created, touched)
       VALUES (@code, @secretHash, @set, @index, @phase, @created, @touched)
       ON CONFLICT (code) DO NOTHING`,
    ),
    room: db.prepare<[string], RoomRecord>('SELECT * FROM rooms WHERE code = ?'),
    updateRoom: db.prepare(
      'UPDATE rooms SET set_id = ?, idx = ?, phase = ?, touched = ? WHERE code = ?',
    ),
    touch: db.prepare('UPDATE rooms SET touched = ? WHERE code = ?'),
    roomCount: db.prepare<[], { c: number }>('SELECT count(*) AS c FROM rooms'),
    student: db.prepare<[string, string], { id: string; n: number; nick: string }>(
      'SELECT id, n, nick FROM students WHERE room = ? AND id = ?',
    ),
    nextN: db.prepare<[string], { n: number }>(
      'SELECT coalesce(max(n), 0) + 1 AS n FROM students WHERE room = ?',
    ),
    insertStudent: db.prepare(
      'INSERT INTO students (room, id, n, nick, joined) VALUES (?, ?, ?, ?, ?)',
    ),
    rename: db.prepare('UPDATE students SET nick = ? WHERE room = ? AND id = ?'),
    students: db.prepare<[string], StudentRow>(
      'SELECT id, n, nick FROM students WHERE room = ? ORDER BY n',
    ),
    putAnswer: db.prepare(
      `INSERT INTO answers (room, set_id, idx, student, kind, answer, correct, at)
       VALUES (?, ?, ?, ?, ?, ?, ?, ?)
       ON CONFLICT (room, set_id, idx, student)
       DO UPDATE SET kind = excluded.kind, answer = excluded.answer,
         correct = excluded.correct, at = excluded.at`,
    ),
    answersAll: db.prepare<[string], AnswerRecord>(
      'SELECT set_id, idx, student, kind, answer, correct, at FROM answers WHERE room = ? ORDER BY at, student',
    ),
    answersOne: db.prepare<[string, string, number], AnswerRecord>(
      `SELECT set_id, idx, student, kind, answer, correct, at FROM answers
       WHERE room = ? AND set_id = ? AND idx = ? ORDER BY at, student`,
    ),
    expire: db.prepare('DELETE FROM rooms WHERE touched < ?'),
  };
  const join = db.transaction(
    (code: string, id: string, nick: string | null, now: number): StudentRow => {
      const had = q.student.get(code, id);
      if (had) {
        if (nick !== null && nick !== had.nick) q.rename.run(nick, code, id);
        q.touch.run(now, code);
        return nick === null ? had : { ...had, nick };
      }
      const n = q.nextN.get(code)!.n;
      q.insertStudent.run(code, id, n, nick ?? '', now);
      q.touch.run(now, code);
      return { id, n, nick: nick ?? '' };
    },
  );
  const put = db.transaction((rows: readonly { code: string; row: AnswerRow }[]) => {
    for (const { code, row: r } of rows) {
      q.putAnswer.run(
        code,
        r.set,
        r.index,
        r.student,
        r.kind,
        JSON.stringify(r.answer),
        r.correct ? 1 : 0,
        r.at,
      );
      q.touch.run(r.at, code);
    }
  });
  // Group commit: the answers that arrive in one turn of the event loop go in one transaction
  // (one fsync for a class answering at once, not one each); each promise resolves once it has
  // committed, and rejects with it when it has not.
  let batch: { code: string; row: AnswerRow; done(): void; fail(e: unknown): void }[] = [];
  const flush = () => {
    const rows = batch;
    batch = [];
    try {
      put(rows);
    } catch {
      // One bad row (its room removed meanwhile) must not cost the others: each on its own.
      for (const r of rows) {
        try {
          put([r]);
        } catch (e) {
          r.fail(e);
          continue;
        }
        r.done();
      }
      return;
    }
    for (const r of rows) r.done();
  };
  return {
    createRoom: async (row) => q.insertRoom.run(row).changes === 1,
    room: async (code) => {
      const r = q.room.get(code);
      return r ? roomOf(r) : null;
    },
    updateRoom: async (code, p, now) => {
      q.updateRoom.run(p.set, p.index, p.phase, now, code);
    },
    roomCount: async () => q.roomCount.get()!.c,
    joinStudent: async (code, id, nick, now) => join(code, id, nick, now),
    students: async (code) => q.students.all(code),
    putAnswer: (code, row) =>
      new Promise<void>((done, fail) => {
        if (batch.length === 0) setImmediate(flush);
        batch.push({ code, row, done, fail });
      }),
    answers: async (code, question) =>
      (question
        ? q.answersOne.all(code, question.set, question.index)
        : q.answersAll.all(code)
      ).map(answerOf),
    expire: async (before) => q.expire.run(before).changes,
    close: async () => {
      db.close();
    },
  };
}
