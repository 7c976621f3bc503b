import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import type {
  ClassFrame,
  ClientMessage,
  RoomFrame,
  ServerMessage,
} from '../../src/formats/classroom.ts';
import { exerciseAnswer } from '../../src/model/exerciseGrade.ts';
import { exerciseSet, questionState } from '../../src/model/exercises.ts';
import { buildModel } from '../../src/model/model.ts';
import { Classroom, type Session } from '../../src/server/rooms.ts';
import { openSqliteStore } from '../../src/server/sqlite.ts';
import type { Store } from '../../src/server/store.ts';

const SECRET = '0123456789abcdef0123456789abcdef';
const id = (n: number) => n.toString(16).padStart(32, '0');

/** A connection that records what it is sent. */
function session(): Session & {
  got: ServerMessage[];
  last<T extends ServerMessage['type']>(t: T): Extract<ServerMessage, { type: T }>;
} {
  const got: ServerMessage[] = [];
  return {
    got,
    room: null,
    role: null,
    student: null,
    send: (m) => void got.push(m),
    last: (t) => [...got].reverse().find((m) => m.type === t) as never,
  };
}
const tick = () => new Promise((r) => setImmediate(r));

async function classroom(store: Store = openSqliteStore(':memory:')) {
  let now = 1_000_000;
  const c = new Classroom(store, { now: () => now, random: () => 0.5 });
  const made = await c.createRoom(SECRET);
  const room = made!.room;
  const teacher = session();
  await c.handle(teacher, { type: 'join', room, role: 'teacher', secret: SECRET });
  const join = async (n: number) => {
    const s = session();
    await c.handle(s, { type: 'join', room, role: 'student', student: id(n), nick: '' });
    return s;
  };
  const act = (s: Session, m: ClientMessage) => c.handle(s, m);
  return { c, room, teacher, join, act, store, advance: (ms: number) => (now += ms) };
}

const truth0 = () => {
  const q = exerciseSet('basics')!.questions[0]!;
  return exerciseAnswer(q.kind, buildModel(questionState(q)!))!;
};

describe('a room', () => {
  it('runs a question: students see it without its answer, answer once each, then see the truth', async () => {
    const { teacher, join, act } = await classroom();
    const a = await join(1);
    const b = await join(2);
    await act(teacher, { type: 'set', set: 'basics', secret: SECRET });
    await act(teacher, { type: 'next', secret: SECRET });
    const open = a.last('room') as RoomFrame;
    expect(open).toMatchObject({ phase: 'question', index: 0, total: 6, truth: null, yours: null });
    expect(open.question?.kind).toBe('where');
    const t = truth0();
    if (t.kind !== 'where') throw new Error('where');
    const [x, y] = t.after;
    await act(a, {
      type: 'answer',
      question: 0,
      answer: { kind: 'where', x: x + 50, y },
      scale: 0,
    });
    await act(a, { type: 'answer', question: 0, answer: { kind: 'where', x, y }, scale: 0 }); // replaces
    await act(b, {
      type: 'answer',
      question: 0,
      answer: { kind: 'where', x: x + 50, y },
      scale: 0,
    });
    expect(a.last('ack')).toEqual({ type: 'ack', question: 0, answered: 1 });
    expect(b.last('ack')).toEqual({ type: 'ack', question: 0, answered: 2 });
    await tick();
    const before = teacher.last('class') as ClassFrame;
    expect(before).toMatchObject({ answered: 2, joined: 2, kind: 'where', correct: null });
    expect(before.points).toHaveLength(2);
    // Students never get the class's answers, nor the truth before the reveal.
    expect(a.got.some((m) => m.type === 'class')).toBe(false);
    expect(a.got.some((m) => m.type === 'room' && m.truth)).toBe(false);
    await act(teacher, { type: 'reveal', secret: SECRET });
    const shown = a.last('room') as RoomFrame;
    expect(shown.phase).toBe('revealed');
    expect(shown.truth).toEqual({ kind: 'where', point: [x, y] });
    expect(shown.yours).toEqual({ kind: 'where', x, y });
    expect((b.last('room') as RoomFrame).yours).toEqual({ kind: 'where', x: x + 50, y });
    expect((teacher.last('class') as ClassFrame).correct).toBe(1);
  });

  it('refuses the teacher’s actions to anyone without the secret, and answers that do not fit', async () => {
    const { teacher, join, act } = await classroom();
    const a = await join(1);
    for (const m of [
      { type: 'set', set: 'basics', secret: 'f'.repeat(32) },
      { type: 'next', secret: 'f'.repeat(32) },
      { type: 'reveal', secret: 'f'.repeat(32) },
    ] as ClientMessage[]) {
      await act(a, m);
      expect(a.last('error').code).toBe('forbidden');
    }
    expect((a.last('room') as RoomFrame).phase).toBe('waiting');
    await act(a, { type: 'answer', question: 0, answer: { kind: 'sign', sign: 1 }, scale: 0 });
    expect(a.last('error').code).toBe('not-open');
    await act(teacher, { type: 'set', set: 'basics', secret: SECRET });
    await act(teacher, { type: 'next', secret: SECRET });
    await act(a, { type: 'answer', question: 0, answer: { kind: 'sign', sign: 1 }, scale: 0 });
    expect(a.last('error').code).toBe('wrong-kind');
    await act(a, { type: 'answer', question: 3, answer: { kind: 'where', x: 1, y: 1 }, scale: 0 });
    expect(a.last('error').code).toBe('not-open');
    // The teacher cannot answer, a stranger cannot join a room that is not there.
    await act(teacher, {
      type: 'answer',
      question: 0,
      answer: { kind: 'where', x: 1, y: 1 },
      scale: 0,
    });
    expect(teacher.last('error').code).toBe('not-joined');
    const stranger = session();
    await act(stranger, { type: 'join', room: 'ZZZZ', role: 'student', student: id(9), nick: '' });
    expect(stranger.last('error').code).toBe('no-room');
  });

  it('acknowledges an answer only once the store has kept it', async () => {
    const inner = openSqliteStore(':memory:');
    let fail = false;
    const store: Store = {
      ...inner,
      putAnswer: (code, row) =>
        fail ? Promise.reject(new Error('disk full')) : inner.putAnswer(code, row),
    };
    const { teacher, join, act } = await classroom(store);
    const a = await join(1);
    await act(teacher, { type: 'set', set: 'basics', secret: SECRET });
    await act(teacher, { type: 'next', secret: SECRET });
    fail = true;
    await expect(
      act(a, { type: 'answer', question: 0, answer: { kind: 'where', x: 1, y: 1 }, scale: 0 }),
    ).rejects.toThrow('disk full');
    expect(a.got.some((m) => m.type === 'ack')).toBe(false);
    await tick();
    expect((teacher.last('class') as ClassFrame).answered).toBe(0);
  });

  it('goes on after a restart from the same store: where it was, every kept answer counted', async () => {
    const dir = mkdtempSync(path.join(tmpdir(), 'ks-rooms-'));
    try {
      const file = path.join(dir, 'c.db');
      const first = await classroom(openSqliteStore(file));
      const a = await first.join(1);
      const b = await first.join(2);
      await first.act(first.teacher, { type: 'set', set: 'basics', secret: SECRET });
      await first.act(first.teacher, { type: 'next', secret: SECRET });
      await first.act(a, {
        type: 'answer',
        question: 0,
        answer: { kind: 'where', x: 1, y: 2 },
        scale: 0,
      });
      await first.act(b, {
        type: 'answer',
        question: 0,
        answer: { kind: 'where', x: 3, y: 4 },
        scale: 0,
      });
      // A new process on the same file (the old one never closed it: a crash).
      const again = new Classroom(openSqliteStore(file));
      const teacher = session();
      await again.handle(teacher, {
        type: 'join',
        room: first.room,
        role: 'teacher',
        secret: SECRET,
      });
      expect(teacher.last('room')).toMatchObject({ phase: 'question', index: 0, set: 'basics' });
      expect(teacher.last('class')).toMatchObject({ answered: 2, joined: 2 });
      const back = session();
      await again.handle(back, {
        type: 'join',
        room: first.room,
        role: 'student',
        student: id(1),
        nick: '',
      });
      expect((back.last('room') as RoomFrame).yours).toEqual({ kind: 'where', x: 1, y: 2 });
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });

  it('moves through the set to its end, past no question', async () => {
    const { teacher, join, act } = await classroom();
    const a = await join(1);
    await act(teacher, { type: 'set', set: 'closed', secret: SECRET });
    const seen: number[] = [];
    for (let i = 0; i < 5; i++) {
      await act(teacher, { type: 'next', secret: SECRET });
      const f = a.last('room') as RoomFrame;
      seen.push(f.phase === 'closed' ? -1 : f.index);
    }
    expect(seen).toEqual([0, 1, 2, 3, -1]);
    await act(teacher, { type: 'set', set: 'nope', secret: SECRET });
    expect(teacher.last('error').code).toBe('bad-message');
  });

  it('exports the results only with the secret, students as s1, s2 in joining order', async () => {
    const { c, room, teacher, join, act } = await classroom();
    const a = await join(5);
    const b = await join(3);
    await act(teacher, { type: 'set', set: 'basics', secret: SECRET });
    await act(teacher, { type: 'next', secret: SECRET });
    await act(b, { type: 'answer', question: 0, answer: { kind: 'where', x: 1, y: 2 }, scale: 0 });
    await act(a, { type: 'answer', question: 0, answer: { kind: 'where', x: 3, y: 4 }, scale: 0 });
    expect(await c.exportCsv(room, 'f'.repeat(32))).toBeNull();
    const csv = (await c.exportCsv(room, SECRET))!.trim().split('\r\n');
    expect(csv.slice(1).map((r) => r.split(',').slice(0, 5).join(','))).toEqual([
      'basics,1,where,s2,1 2',
      'basics,1,where,s1,3 4',
    ]);
  });

  it('expires a room idle for 12 hours', async () => {
    const { c, room, store, advance } = await classroom();
    advance(11 * 3600_000);
    expect(await c.sweep()).toBe(0);
    advance(2 * 3600_000);
    expect(await c.sweep()).toBe(1);
    expect(await store.room(room)).toBeNull();
  });
});

describe('a room asking the set beyond (choice questions)', () => {
  it('validates each choice answer on the server, counts them per choice for the teacher, grades at the reveal', async () => {
    const { c, room, teacher, join, act } = await classroom();
    const students = await Promise.all([1, 2, 3, 4].map(join));
    await act(teacher, { type: 'set', set: 'beyond', secret: SECRET });
    await act(teacher, { type: 'next', secret: SECRET });
    const open = students[0]!.last('room') as RoomFrame;
    expect(open).toMatchObject({ phase: 'question', index: 0, total: 4, truth: null });
    expect(open.question).toMatchObject({ kind: 'degree', local: 'least' });
    // Nothing of the answer in the student's frame before the reveal.
    expect(JSON.stringify(open)).not.toMatch(/choice|changed/);
    // Before anyone answers, every choice is there with 0.
    expect((teacher.last('class') as ClassFrame).choices).toEqual({ '2': 0, '3': 0, '5': 0 });
    const [a, b, d, e] = students as [
      typeof teacher,
      typeof teacher,
      typeof teacher,
      typeof teacher,
    ];
    const degree = (choice: string) =>
      ({ type: 'answer', question: 0, answer: { kind: 'degree', choice }, scale: 0 }) as const;
    await act(a, degree('5'));
    await act(b, degree('2'));
    await act(d, degree('5'));
    // A spacing answer to a degree question is the wrong kind; not counted.
    await act(e, {
      type: 'answer',
      question: 0,
      answer: { kind: 'spacing', choice: 'stays' },
      scale: 0,
    });
    expect(e.last('error').code).toBe('wrong-kind');
    await tick();
    const counted = teacher.last('class') as ClassFrame;
    expect(counted).toMatchObject({ kind: 'degree', answered: 3, correct: null });
    expect(counted.choices).toEqual({ '2': 1, '3': 0, '5': 2 });
    await act(teacher, { type: 'reveal', secret: SECRET });
    expect((a.last('room') as RoomFrame).truth).toEqual({ kind: 'degree', choice: '5' });
    expect((teacher.last('class') as ClassFrame).correct).toBe(2);
    // Question 2: the chord ratio of the letter S varies.
    await act(teacher, { type: 'next', secret: SECRET });
    await act(a, {
      type: 'answer',
      question: 1,
      answer: { kind: 'spacing', choice: 'stays' },
      scale: 0,
    });
    await act(b, {
      type: 'answer',
      question: 1,
      answer: { kind: 'spacing', choice: 'varies' },
      scale: 0,
    });
    await tick();
    expect((teacher.last('class') as ClassFrame).choices).toEqual({ stays: 1, varies: 1 });
    await act(teacher, { type: 'reveal', secret: SECRET });
    expect((b.last('room') as RoomFrame).truth).toEqual({ kind: 'spacing', choice: 'varies' });
    expect((teacher.last('class') as ClassFrame).correct).toBe(1);
    const csv = (await c.exportCsv(room, SECRET))!.trim().split('\r\n');
    // One row per answer (ordered by time, here all at once): sorted to compare.
    expect(
      csv
        .slice(1)
        .map((r) => r.split(',').slice(0, 6).join(','))
        .sort(),
    ).toEqual([
      'beyond,1,degree,s1,5,1',
      'beyond,1,degree,s2,2,0',
      'beyond,1,degree,s3,5,1',
      'beyond,2,spacing,s1,stays,0',
      'beyond,2,spacing,s2,varies,1',
    ]);
  });

  it('keeps a choice answer across a restart of the server (the same store)', async () => {
    const dir = mkdtempSync(path.join(tmpdir(), 'knotshift-beyond-'));
    try {
      const file = path.join(dir, 'rooms.db');
      const first = await classroom(openSqliteStore(file));
      const a = await first.join(1);
      await first.act(first.teacher, { type: 'set', set: 'beyond', secret: SECRET });
      await first.act(first.teacher, { type: 'next', secret: SECRET });
      await first.act(a, {
        type: 'answer',
        question: 0,
        answer: { kind: 'degree', choice: '3' },
        scale: 0,
      });
      expect(a.last('ack')).toMatchObject({ question: 0, answered: 1 });
      await first.store.close();
      const again = new Classroom(openSqliteStore(file), { now: () => 1_000_000 });
      const t = session();
      await again.handle(t, { type: 'join', room: first.room, role: 'teacher', secret: SECRET });
      expect((t.last('class') as ClassFrame).choices).toEqual({ '2': 0, '3': 1, '5': 0 });
      const s = session();
      await again.handle(s, {
        type: 'join',
        room: first.room,
        role: 'student',
        student: id(1),
        nick: '',
      });
      expect((s.last('room') as RoomFrame).yours).toEqual({ kind: 'degree', choice: '3' });
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
