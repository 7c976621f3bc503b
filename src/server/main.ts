import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { networkInterfaces } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer } from './app.ts';
import { openSqliteStore } from './sqlite.ts';

// `npm run classroom`: the live classroom in one process (docs/classroom.md). The built site and
// the room API on one port; the store in one SQLite file.

const USAGE = `usage: npm run classroom -- [--port P] [--host H] [--db FILE]
  --port P     the port (default 8787; 0: a free one)
  --host H     the address to listen on (default 127.0.0.1; 0.0.0.0 serves the classroom network)
  --db FILE    the store (default classroom.db in the working directory)`;

/** The options read from the command line, or the sentence that says what is wrong. */
export function readArgs(
  argv: readonly string[],
): { port: number; host: string; db: string } | { error: string } {
  const out = { port: 8787, host: '127.0.0.1', db: 'classroom.db' };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i]!;
    const [key, inline] = a.includes('=')
      ? [a.slice(0, a.indexOf('=')), a.slice(a.indexOf('=') + 1)]
      : [a, undefined];
    const value = inline ?? argv[++i];
    if (key === '--help' || key === '-h') return { error: USAGE };
    if (value === undefined || value === '') return { error: `${key} needs a value\n${USAGE}` };
    if (key === '--port') {
      const p = /^\d{1,5}$/.test(value) ? Number(value) : -1;
      if (!(p >= 0 && p <= 65535)) return { error: `--port ${value}: not a port (0–65535)` };
      out.port = p;
    } else if (key === '--host') out.host = value;
    else if (key === '--db') out.db = value;
    else return { error: `unknown option ${key}\n${USAGE}` };
  }
  return out;
}

async function main(): Promise<void> {
  const args = readArgs(process.argv.slice(2));
  if ('error' in args) {
    console.error(args.error);
    process.exit(2);
  }
  const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
  const site = path.join(root, 'dist');
  if (!existsSync(path.join(site, 'classroom.html'))) {
    console.log('classroom: dist/ has no classroom.html: building the site first (npm run build)…');
    const r = spawnSync('npm', ['run', 'build'], { cwd: root, stdio: 'inherit' });
    if (r.status !== 0) {
      console.error('classroom: the build failed');
      process.exit(1);
    }
  }
  let store: ReturnType<typeof openSqliteStore>;
  try {
    store = openSqliteStore(args.db);
  } catch (e) {
    console.error(`classroom: cannot open the store ${args.db}: ${(e as Error).message}`);
    process.exit(1);
  }
  let running: Awaited<ReturnType<typeof startServer>>;
  try {
    running = await startServer({
      store,
      site: path.relative(process.cwd(), site) || '.',
      port: args.port,
      host: args.host,
    });
  } catch (e) {
    const err = e as NodeJS.ErrnoException;
    console.error(
      err.code === 'EADDRINUSE'
        ? `classroom: port ${args.port} on ${args.host} is in use: pick another with --port`
        : `classroom: cannot listen on ${args.host}:${args.port}: ${err.message}`,
    );
    process.exit(1);
  }
  const shown = args.host === '0.0.0.0' || args.host === '::' ? lanAddress() : args.host;
  // The first line is read by the tests and the bench: keep its shape.
  console.log(`classroom: teacher page http://${shown}:${running.port}/classroom.html`);
  console.log(`classroom: store ${path.resolve(args.db)} (SQLite, WAL)`);
  const stop = () => {
    void running.close().then(() => store.close().then(() => process.exit(0)));
  };
  process.on('SIGINT', stop);
  process.on('SIGTERM', stop);
}

/** This machine's first IPv4 address on a network (what phones in the room can reach), else 127.0.0.1. */
function lanAddress(): string {
  for (const list of Object.values(networkInterfaces()))
    for (const a of list ?? []) if (a.family === 'IPv4' && !a.internal) return a.address;
  return '127.0.0.1';
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url))
  void main();
