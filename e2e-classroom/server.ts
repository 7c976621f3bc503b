import { type ChildProcess, spawn } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';

// The classroom server as `npm run classroom` runs it, in a child process of its own so that a
// test can kill -9 it and start it again on the same --db and port.

/** A running server: its base URL, and how to stop or kill it. */
export interface ClassroomServer {
  base: string;
  port: number;
  db: string;
  child: ChildProcess;
  /** SIGKILL, as a crash: nothing is flushed or closed. */
  kill9(): Promise<void>;
  stop(): Promise<void>;
}

/** A fresh folder for a test's store. */
export function freshDb(): { db: string; done(): void } {
  const dir = mkdtempSync(path.join(tmpdir(), 'knotshift-classroom-'));
  return {
    db: path.join(dir, 'classroom.db'),
    done: () => rmSync(dir, { recursive: true, force: true }),
  };
}

/** Starts the server on `port` (0: a free one) with the store `db`; resolves once it listens. */
export function startClassroom(db: string, port = 0): Promise<ClassroomServer> {
  const child = spawn(
    process.execPath,
    ['--import', 'tsx', 'src/server/main.ts', '--port', String(port), '--db', db],
    { stdio: ['ignore', 'pipe', 'pipe'] },
  );
  return new Promise((resolve, reject) => {
    let out = '';
    const timer = setTimeout(
      () => reject(new Error(`classroom server did not start:\n${out}`)),
      60_000,
    );
    const read = (chunk: Buffer) => {
      out += chunk.toString();
      const m = out.match(/teacher page http:\/\/127\.0\.0\.1:(\d+)\//);
      if (!m) return;
      clearTimeout(timer);
      child.stdout!.off('data', read);
      const p = Number(m[1]);
      const exited = new Promise<void>((done) => child.once('exit', () => done()));
      resolve({
        base: `http://127.0.0.1:${p}`,
        port: p,
        db,
        child,
        kill9: async () => {
          child.kill('SIGKILL');
          await exited;
        },
        stop: async () => {
          if (child.exitCode === null && child.signalCode === null) child.kill('SIGTERM');
          await exited;
        },
      });
    };
    child.stdout!.on('data', read);
    child.stderr!.on('data', (c: Buffer) => {
      out += c.toString();
    });
    child.once('exit', (code) => {
      clearTimeout(timer);
      reject(new Error(`classroom server exited (${code}):\n${out}`));
    });
  });
}
