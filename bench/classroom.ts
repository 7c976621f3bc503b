// npm run bench:classroom — 300 simulated students (plain WebSocket clients on loopback) join one
// room of a classroom server started for the run (its own process, a store in a temporary
// folder) and answer twice: once within 2 s (a class answering), once all in the same instant
// (a stress figure); prints p50/p95 from a student's send to the teacher's count, the answers a
// second, the server's CPU per answer and its memory. Target (issue 24): p95 ≤ 250 ms at 300
// students, for the class's round. A program that prints, not a test. `npm run bench:classroom -- --students N` (at most a room's 499).
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import WebSocket from 'ws';
import { startClassroom } from '../e2e-classroom/server.ts';
import type { ClientMessage, ServerMessage } from '../src/formats/classroom.ts';
import { MAX_ROOM_SOCKETS } from '../src/server/rooms.ts';

const arg = process.argv.indexOf('--students');
/** At most a room's sockets, less the teacher's. */
const STUDENTS = Math.min(
  MAX_ROOM_SOCKETS - 1,
  Math.max(1, Number(arg > 0 ? process.argv[arg + 1] : 300) || 300),
);
/** The whole run stops after this long, whatever it got to. */
const LIMIT_MS = 120_000;
const TARGET_MS = 250;

const dir = mkdtempSync(path.join(tmpdir(), 'knotshift-bench-'));
const server = await startClassroom(path.join(dir, 'bench.db'));
const guard = setTimeout(() => {
  console.error(`bench:classroom: stopped after ${LIMIT_MS / 1000} s`);
  void server.stop().then(() => process.exit(1));
}, LIMIT_MS);

const health = async () =>
  (await (await fetch(`${server.base}/api/health`)).json()) as {
    rooms: number;
    sockets: number;
    rss: number;
    heapUsed: number;
    cpuMs: number;
  };

interface Client {
  ws: WebSocket;
  send(m: ClientMessage): void;
  on(fn: (m: ServerMessage) => void): void;
}
function connect(): Promise<Client> {
  const ws = new WebSocket(`ws://127.0.0.1:${server.port}/ws`, { origin: server.base });
  const fns: ((m: ServerMessage) => void)[] = [];
  ws.on('message', (d) => {
    const m = JSON.parse(String(d)) as ServerMessage;
    for (const f of fns) f(m);
  });
  return new Promise((ok, fail) => {
    ws.once('open', () =>
      ok({ ws, send: (m) => ws.send(JSON.stringify(m)), on: (f) => void fns.push(f) }),
    );
    ws.once('error', fail);
  });
}
const until = (c: Client, test: (m: ServerMessage) => boolean) =>
  new Promise<ServerMessage>((done) => c.on((m) => test(m) && done(m)));

const idle = await health();
const made = (await (
  await fetch(`${server.base}/api/rooms`, { method: 'POST', headers: { origin: server.base } })
).json()) as { room: string; secret: string };
const { room, secret } = made;

const teacher = await connect();
/** When the teacher first saw each count of answers to question `index`. */
const seen = new Map<string, number>();
teacher.on((m) => {
  if (m.type !== 'class') return;
  const now = performance.now();
  for (let c = 1; c <= m.answered; c++) {
    const key = `${m.index}/${c}`;
    if (!seen.has(key)) seen.set(key, now);
  }
});
teacher.send({ type: 'join', room, role: 'teacher', secret });
await until(teacher, (m) => m.type === 'class');

// Join in batches of 50 (a class arriving, not one burst of 300 handshakes).
const students: Client[] = [];
const joinStart = performance.now();
for (let i = 0; i < STUDENTS; i += 50) {
  const batch = await Promise.all(
    Array.from({ length: Math.min(50, STUDENTS - i) }, async (_, j) => {
      const c = await connect();
      const id = (i + j + 1).toString(16).padStart(32, '0');
      c.send({ type: 'join', room, role: 'student', student: id, nick: `student ${i + j + 1}` });
      await until(c, (m) => m.type === 'room');
      return c;
    }),
  );
  students.push(...batch);
}
const joinMs = performance.now() - joinStart;
const joined = await health();

/** Opens the next question; every student answers, spread over `spread` ms (0: all at once). */
async function round(index: number, spread: number) {
  const opened = students.map((s) => until(s, (m) => m.type === 'room' && m.index === index));
  teacher.send({ type: 'next', secret });
  await Promise.all(opened);
  const sends: number[] = [];
  const acks = await Promise.all(
    students.map(
      (s, j) =>
        new Promise<{ sent: number; count: number; acked: number }>((done) => {
          const go = () => {
            const answer: ClientMessage =
              index === 0
                ? {
                    type: 'answer',
                    question: 0,
                    answer: { kind: 'where', x: 50 + (j % 17), y: 30 + (j % 13) },
                    scale: 5,
                  }
                : {
                    type: 'answer',
                    question: 1,
                    answer: { kind: 'sign', sign: j % 3 ? 1 : -1 },
                    scale: 5,
                  };
            const ack = until(s, (m) => m.type === 'ack');
            const sent = performance.now();
            sends.push(sent);
            s.send(answer);
            void ack.then((m) =>
              done({ sent, count: (m as { answered: number }).answered, acked: performance.now() }),
            );
          };
          if (spread > 0) setTimeout(go, Math.random() * spread);
          else go();
        }),
    ),
  );
  // Let the teacher's last frame in.
  await new Promise((r) => setTimeout(r, 100));
  const lat = acks
    .map((a) => (seen.get(`${index}/${a.count}`) ?? Number.NaN) - a.sent)
    .sort((a, b) => a - b);
  const q = (p: number) => lat[Math.min(lat.length - 1, Math.floor(p * lat.length))]!;
  const first = Math.min(...sends);
  const last = Math.max(...acks.map((a) => a.acked));
  return {
    p50: q(0.5),
    p95: q(0.95),
    max: lat[lat.length - 1]!,
    missing: lat.filter((v) => Number.isNaN(v)).length,
    perSecond: acks.length / ((last - first) / 1000),
  };
}

teacher.send({ type: 'set', set: 'basics', secret });
const spread = await round(0, 2000);
const beforeBurst = await health();
const burst = await round(1, 0);
const after = await health();
const cpuPerAnswer = (after.cpuMs - beforeBurst.cpuMs) / STUDENTS;
clearTimeout(guard);

const mb = (b: number) => `${(b / 1e6).toFixed(1)} MB`;
const ms = (v: number) => `${v.toFixed(1)} ms`;
console.log(`bench:classroom: ${STUDENTS} students on loopback, one room, one server process`);
console.log(
  `  joined in ${ms(joinMs)}; server holds ${joined.rooms} room, ${joined.sockets} sockets`,
);
console.log(
  `  answers spread over 2 s: send → teacher's count p50 ${ms(spread.p50)}, p95 ${ms(spread.p95)}, max ${ms(spread.max)}`,
);
console.log(
  `  answers all at once:     send → teacher's count p50 ${ms(burst.p50)}, p95 ${ms(burst.p95)}, max ${ms(burst.max)}; ${burst.perSecond.toFixed(0)} answers/s committed`,
);
console.log(
  `  server CPU in the burst: ${cpuPerAnswer.toFixed(2)} ms an answer (with its ack, the teacher's frames and the health reads): ≈ ${(1000 / cpuPerAnswer).toFixed(0)} answers/s of one core`,
);
console.log(
  `  server memory (rss / heap): ${mb(idle.rss)} / ${mb(idle.heapUsed)} idle, ${mb(joined.rss)} / ${mb(joined.heapUsed)} with ${joined.sockets} sockets, ${mb(after.rss)} / ${mb(after.heapUsed)} after ${2 * STUDENTS} answers`,
);
// The target is the class's round (every student answers within 2 s: 150 answers a second);
// the burst (all 300 in the same millisecond) is a stress figure, printed beside it.
const missing = spread.missing + burst.missing;
const ok = spread.p95 <= TARGET_MS && missing === 0;
console.log(
  `${ok ? 'ok  ' : 'FAIL'} p95 ${ms(spread.p95)} ≤ ${TARGET_MS} ms at ${STUDENTS} students answering within 2 s` +
    ` (all at once, a stress figure without a target: p95 ${ms(burst.p95)})` +
    (missing ? `; ${missing} answers never reached the teacher` : ''),
);
for (const s of [...students, teacher]) s.ws.close();
await server.stop();
rmSync(dir, { recursive: true, force: true });
