import { randomBytes } from 'node:crypto';
import type { IncomingMessage, Server } from 'node:http';
import type { Duplex } from 'node:stream';
import { serve } from '@hono/node-server';
import { serveStatic } from '@hono/node-server/serve-static';
import { Hono } from 'hono';
import { type WebSocket, WebSocketServer } from 'ws';
import { MAX_MESSAGE, readClientMessage, readRoomCode } from '../formats/classroom.ts';
import { Classroom, type Session } from './rooms.ts';
import type { Store } from './store.ts';

/** Frames a socket may send per second, on average (a burst of BURST is let through). */
export const MESSAGES_PER_SECOND = 10;
const BURST = 20;
/** The most bytes the socket reads of one frame; past MAX_MESSAGE it is refused but the socket stays. */
const MAX_FRAME = 64 * 1024;
/** Sockets one process takes in all. */
export const MAX_SOCKETS = 5000;

/** What the server is started with. */
export interface ServerOptions {
  store: Store;
  /** The built site (dist/) to serve, or null for the API alone. */
  site: string | null;
  port: number;
  host: string;
}

/** A running classroom server. */
export interface Running {
  server: Server;
  classroom: Classroom;
  port: number;
  close(): Promise<void>;
}

/**
 * Whether a request comes from a page of this server: its Origin's host is the Host it asked.
 * A page elsewhere (another site) may not open a socket or a room here.
 */
export function sameOrigin(origin: string | undefined, host: string | undefined): boolean {
  if (!origin || !host) return false;
  try {
    const u = new URL(origin);
    return (u.protocol === 'http:' || u.protocol === 'https:') && u.host === host;
  } catch {
    return false;
  }
}

/** The HTTP side: rooms made and exported, and the built site. */
function httpApp(classroom: Classroom, site: string | null): Hono {
  const app = new Hono();
  app.use('*', async (c, next) => {
    await next();
    c.header('X-Content-Type-Options', 'nosniff');
  });
  app.post('/api/rooms', async (c) => {
    if (!sameOrigin(c.req.header('origin'), c.req.header('host')))
      return c.json({ error: 'a room is started from this server’s own classroom page' }, 403);
    const secret = randomBytes(16).toString('hex');
    const made = await classroom.createRoom(secret);
    if (!made) return c.json({ error: 'this server has as many rooms as it takes' }, 503);
    return c.json({ room: made.room, secret }, 201);
  });
  app.get('/api/rooms/:code/results.csv', async (c) => {
    const code = readRoomCode(c.req.param('code'));
    const token = c.req.query('token') ?? '';
    const csv =
      code && /^[0-9a-f]{32}$/.test(token) ? await classroom.exportCsv(code, token) : null;
    if (csv === null) return c.text('Only the room’s teacher may export its results.\n', 403);
    c.header('Content-Type', 'text/csv; charset=utf-8');
    c.header('Content-Disposition', `attachment; filename="knotshift-room-${code}.csv"`);
    c.header('Cache-Control', 'no-store');
    return c.body(csv);
  });
  // What the process holds now (the bench reads it): rooms and sockets in memory, and its memory.
  app.get('/api/health', (c) => {
    const m = process.memoryUsage();
    const cpu = process.cpuUsage();
    return c.json({
      ok: true,
      ...classroom.counts,
      rss: m.rss,
      heapUsed: m.heapUsed,
      cpuMs: (cpu.user + cpu.system) / 1000,
    });
  });
  if (site) {
    app.use('/*', serveStatic({ root: site }));
    app.get('/', (c) => c.redirect('/classroom.html'));
  }
  return app;
}

/** Starts the server: HTTP and WebSocket (`/ws`) on one port. */
export function startServer(options: ServerOptions): Promise<Running> {
  const classroom = new Classroom(options.store);
  const app = httpApp(classroom, options.site);
  const wss = new WebSocketServer({ noServer: true, maxPayload: MAX_FRAME });
  const sockets = new Set<WebSocket>();

  wss.on('connection', (ws: WebSocket) => {
    sockets.add(ws);
    const session: Session = {
      send: (m) => {
        if (ws.readyState === ws.OPEN) ws.send(JSON.stringify(m));
      },
      room: null,
      role: null,
      student: null,
    };
    let tokens = BURST;
    let last = Date.now();
    // Frames are handled one after another per socket, in the order sent.
    let queue = Promise.resolve();
    ws.on('message', (data, binary) => {
      const now = Date.now();
      tokens = Math.min(BURST, tokens + ((now - last) / 1000) * MESSAGES_PER_SECOND);
      last = now;
      if (tokens < 1) {
        session.send({
          type: 'error',
          code: 'too-fast',
          message: `more than ${MESSAGES_PER_SECOND} messages a second`,
        });
        return;
      }
      tokens--;
      const size = Array.isArray(data)
        ? data.reduce((s, b) => s + b.length, 0)
        : (data as Buffer | ArrayBuffer).byteLength;
      if (size > MAX_MESSAGE) {
        session.send({
          type: 'error',
          code: 'too-big',
          message: `the message is ${size} bytes; the most is ${MAX_MESSAGE}`,
        });
        return;
      }
      if (binary) {
        session.send({ type: 'error', code: 'bad-message', message: 'the message is not text' });
        return;
      }
      const r = readClientMessage(String(data));
      if (!r.ok) {
        session.send({ type: 'error', code: 'bad-message', message: r.error });
        return;
      }
      queue = queue
        .then(() => classroom.handle(session, r.message))
        .catch((e: unknown) => {
          console.error('classroom:', e);
          session.send({ type: 'error', code: 'bad-message', message: 'the server failed' });
        });
    });
    ws.on('close', () => {
      sockets.delete(ws);
      classroom.leave(session);
    });
    ws.on('error', () => ws.terminate());
  });

  const refuse = (socket: Duplex, status: string) => {
    socket.end(`HTTP/1.1 ${status}\r\nConnection: close\r\nContent-Length: 0\r\n\r\n`);
  };

  return new Promise((resolve, reject) => {
    const server = serve(
      { fetch: app.fetch, port: options.port, hostname: options.host },
      (info) => {
        const sweep = setInterval(() => void classroom.sweep(), 10 * 60 * 1000);
        sweep.unref();
        resolve({
          server: server as Server,
          classroom,
          port: info.port,
          close: () =>
            new Promise<void>((done) => {
              clearInterval(sweep);
              for (const ws of sockets) ws.terminate();
              wss.close();
              (server as Server).close(() => done());
              (server as Server).closeAllConnections?.();
            }),
        });
      },
    ) as Server;
    server.on('error', reject);
    server.on('upgrade', (req: IncomingMessage, socket: Duplex, head: Buffer) => {
      const path = (req.url ?? '').split('?')[0];
      if (path !== '/ws') return refuse(socket, '404 Not Found');
      if (!sameOrigin(req.headers.origin, req.headers.host)) return refuse(socket, '403 Forbidden');
      if (sockets.size >= MAX_SOCKETS) return refuse(socket, '503 Service Unavailable');
      wss.handleUpgrade(req, socket, head, (ws) => wss.emit('connection', ws, req));
    });
  });
}
