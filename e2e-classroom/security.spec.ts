import { expect, test } from '@playwright/test';
import WebSocket from 'ws';
import { MAX_MESSAGE, type ServerMessage } from '../src/formats/classroom.ts';
import { type ClassroomServer, freshDb, startClassroom } from './server.ts';

// What a student (or any other client) cannot do, whatever it sends: act as the teacher, export
// the results, open a socket from another site; and what a bad message gets: an error frame
// naming what is wrong, with the connection still up.

let server: ClassroomServer;
let store: ReturnType<typeof freshDb>;
test.beforeAll(async () => {
  store = freshDb();
  server = await startClassroom(store.db);
});
test.afterAll(async () => {
  await server?.stop();
  store?.done();
});

/** A plain socket client: frames as they come, and a wait for the next one that matches. */
async function client(origin = server.base) {
  const ws = new WebSocket(`ws://127.0.0.1:${server.port}/ws`, { origin });
  const frames: ServerMessage[] = [];
  const waiters: { test(m: ServerMessage): boolean; done(m: ServerMessage): void }[] = [];
  ws.on('message', (d) => {
    const m = JSON.parse(String(d)) as ServerMessage;
    frames.push(m);
    for (const w of waiters.splice(0))
      if (w.test(m)) w.done(m);
      else waiters.push(w);
  });
  await new Promise<void>((ok, fail) => {
    ws.once('open', () => ok());
    ws.once('error', fail);
  });
  const next = <T extends ServerMessage['type']>(type: T) =>
    new Promise<Extract<ServerMessage, { type: T }>>((done) => {
      waiters.push({ test: (m) => m.type === type, done: done as (m: ServerMessage) => void });
    });
  const send = (m: unknown) => ws.send(typeof m === 'string' ? m : JSON.stringify(m));
  return { ws, frames, next, send };
}

async function room() {
  const res = await fetch(`${server.base}/api/rooms`, {
    method: 'POST',
    headers: { origin: server.base },
  });
  expect(res.status).toBe(201);
  return (await res.json()) as { room: string; secret: string };
}

const student = (n: number) => n.toString(16).padStart(32, '0');

test('a student cannot pick the set, open the next question, reveal or export', async () => {
  const { room: code, secret } = await room();
  const s = await client();
  s.send({ type: 'join', room: code, role: 'student', student: student(1), nick: '' });
  await s.next('room');
  const wrong = 'f'.repeat(32);
  for (const type of ['set', 'next', 'reveal'] as const) {
    s.send(type === 'set' ? { type, set: 'basics', secret: wrong } : { type, secret: wrong });
    const e = await s.next('error');
    expect(e.code).toBe('forbidden');
  }
  // A student cannot join as the teacher without the secret either.
  const fake = await client();
  fake.send({ type: 'join', room: code, role: 'teacher', secret: wrong });
  expect((await fake.next('error')).code).toBe('forbidden');
  // Nothing moved: the room still waits, and the socket is up.
  s.send({ type: 'ping' });
  await s.next('pong');
  expect(s.frames.filter((f) => f.type === 'room')).toHaveLength(1);
  // The results: refused without the secret, or with another.
  for (const q of ['', `?token=${wrong}`, '?token=abc'])
    expect((await fetch(`${server.base}/api/rooms/${code}/results.csv${q}`)).status).toBe(403);
  expect((await fetch(`${server.base}/api/rooms/${code}/results.csv?token=${secret}`)).status).toBe(
    200,
  );
  s.ws.close();
  fake.ws.close();
});

test('bad messages get an error frame naming what is wrong, and the connection stays up', async () => {
  const { room: code } = await room();
  const s = await client();
  const cases: [unknown, RegExp][] = [
    ['not json', /not JSON/],
    [[1, 2], /not an object/],
    [{ type: 'shout' }, /"shout" is not join/],
    [{ type: 'join', room: code, role: 'student', student: 'x', nick: '' }, /join\.student/],
    [{ type: 'join', room: 'O0O0', role: 'student', student: student(2) }, /join\.room/],
    [{ type: 'ping', extra: 1 }, /unknown field "extra"/],
    [{ type: 'answer', question: 0, answer: { kind: 'where', x: 'a', y: 1 } }, /answer\.x/],
    [{ type: 'answer', question: 0, answer: { kind: 'sign', sign: 2 } }, /answer\.sign/],
    [{ type: 'answer', question: 0, answer: { kind: 'where', x: 1, y: 2 } }, /join a room first/],
  ];
  for (const [m, says] of cases) {
    s.send(m);
    const e = await s.next('error');
    expect(e.message).toMatch(says);
  }
  s.send(JSON.stringify({ type: 'nick', nick: 'x'.repeat(MAX_MESSAGE) }));
  expect((await s.next('error')).code).toBe('too-big');
  // Still up, and still able to join and answer properly.
  s.send({ type: 'join', room: code, role: 'student', student: student(3), nick: '' });
  expect((await s.next('room')).phase).toBe('waiting');
  s.send({ type: 'answer', question: 0, answer: { kind: 'sign', sign: 1 } });
  expect((await s.next('error')).code).toBe('not-open');
  // Too many at once: refused with an error frame, the socket kept.
  for (let i = 0; i < 40; i++) s.send({ type: 'ping' });
  expect((await s.next('error')).code).toBe('too-fast');
  expect(s.ws.readyState).toBe(WebSocket.OPEN);
  s.ws.close();
});

test('the WebSocket upgrade and a new room are refused from another origin', async () => {
  for (const origin of ['http://evil.example', 'null', `http://127.0.0.1:${server.port + 1}`]) {
    const ws = new WebSocket(`ws://127.0.0.1:${server.port}/ws`, { origin });
    const status = await new Promise<number>((done) => {
      ws.once('unexpected-response', (_req, res) => done(res.statusCode ?? 0));
      ws.once('open', () => done(101));
    });
    expect(status, origin).toBe(403);
  }
  const res = await fetch(`${server.base}/api/rooms`, {
    method: 'POST',
    headers: { origin: 'http://evil.example' },
  });
  expect(res.status).toBe(403);
  // No Origin at all (not a browser page of this server) is refused too.
  const bare = new WebSocket(`ws://127.0.0.1:${server.port}/ws`);
  const status = await new Promise<number>((done) => {
    bare.once('unexpected-response', (_req, r) => done(r.statusCode ?? 0));
    bare.once('open', () => done(101));
  });
  expect(status).toBe(403);
});
