// What the cross-engine suite needs from the machine: the engines (installed with apt as root when
// missing, as scripts/ensure-browser.mjs does for Chromium), a free port, the preview server and,
// for WebKitGTK, an X server (Xvfb) and WebKitWebDriver. Every process started here is stopped by
// stopAll(), by its own process group.
import { type ChildProcess, execSync, spawn } from 'node:child_process';
import { existsSync } from 'node:fs';
import { createServer } from 'node:net';
import { MINIBROWSER } from './drivers.ts';

export type Engine = 'chromium' | 'firefox' | 'webkit';

function chromiumBinary(): string {
  return process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
}

/** The files each engine needs and the Debian packages that provide them. */
export const NEEDS: Record<Engine, { files: () => string[]; packages: string[] }> = {
  chromium: { files: () => [chromiumBinary()], packages: ['chromium'] },
  firefox: { files: () => ['/usr/bin/firefox-esr'], packages: ['firefox-esr'] },
  webkit: {
    files: () => ['/usr/bin/WebKitWebDriver', MINIBROWSER, '/usr/bin/Xvfb'],
    packages: ['webkit2gtk-driver', 'xvfb'],
  },
};

export type Ready = { ok: true } | { ok: false; skip: boolean; message: string };

const missing = (e: Engine) => NEEDS[e].files().filter((f) => !existsSync(f));

/** Makes sure `engine` is installed: apt-get as root when it is missing; otherwise says how. */
export function ensureEngine(engine: Engine): Ready {
  if (missing(engine).length === 0) return { ok: true };
  const pkgs = NEEDS[engine].packages.join(' ');
  const how = `install it: sudo apt-get install ${pkgs}   (Debian/Ubuntu), or leave it out with ENGINES=…`;
  if (process.platform !== 'linux' || process.arch !== 'x64')
    return {
      ok: false,
      skip: true,
      message: `${engine}: the suite drives Debian's ${pkgs} on x86-64 Linux; this is ${process.platform}/${process.arch}`,
    };
  if (!existsSync('/usr/bin/apt-get'))
    return {
      ok: false,
      skip: false,
      message: `${engine}: missing ${missing(engine).join(', ')}; ${how}`,
    };
  const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
  if (!isRoot)
    return {
      ok: false,
      skip: false,
      message: `${engine}: missing ${missing(engine).join(', ')}; ${how}`,
    };
  console.log(`engines: ${engine} is missing; installing ${pkgs} with apt-get …`);
  try {
    execSync(
      `apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq -o DPkg::Lock::Timeout=300 ${pkgs}`,
      { stdio: 'inherit' },
    );
  } catch {
    // Decide below from what is there.
  }
  if (missing(engine).length === 0) return { ok: true };
  // No such package in this system's apt sources: the engine truly cannot be had here.
  const noCandidate = NEEDS[engine].packages.some((p) => {
    try {
      const policy = execSync(`apt-cache policy ${p}`, { encoding: 'utf8' });
      return !/Candidate: (?!\(none\))/.test(policy);
    } catch {
      return true;
    }
  });
  return {
    ok: false,
    skip: noCandidate,
    message: noCandidate
      ? `${engine}: apt has no candidate for ${pkgs} on this system`
      : `${engine}: apt-get install ${pkgs} failed; still missing ${missing(engine).join(', ')}; ${how}`,
  };
}

export function chromiumPath(): string {
  return chromiumBinary();
}

export function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const { port } = s.address() as { port: number };
      s.close(() => resolve(port));
    });
  });
}

const started: ChildProcess[] = [];

function start(command: string, args: string[], env?: NodeJS.ProcessEnv): ChildProcess {
  const child = spawn(command, args, {
    detached: true, // its own process group, so stopAll() ends it and its children
    stdio: ['ignore', 'pipe', 'pipe'],
    env: env ?? process.env,
  });
  started.push(child);
  return child;
}

export function stopAll(): void {
  for (const child of started.splice(0)) {
    if (child.pid === undefined || child.exitCode !== null) continue;
    try {
      process.kill(-child.pid, 'SIGTERM');
    } catch {
      // already gone
    }
  }
}

async function waitForHttp(url: string, child: ChildProcess, what: string, ms = 30_000) {
  let output = '';
  child.stdout?.on('data', (b) => (output += b));
  child.stderr?.on('data', (b) => (output += b));
  const end = Date.now() + ms;
  while (Date.now() < end) {
    if (child.exitCode !== null) throw new Error(`${what} exited (${child.exitCode}): ${output}`);
    try {
      const r = await fetch(url);
      if (r.status < 500) return;
    } catch {
      // not up yet
    }
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error(`${what} did not answer at ${url} within ${ms / 1000} s: ${output}`);
}

/** Serves dist/ as a teacher would host it; resolves with its base URL. */
export async function startPreview(): Promise<string> {
  if (!existsSync('dist/course.html') || !existsSync('dist/index.html'))
    throw new Error('dist/ has no built site: run `npm run build` first');
  const port = await freePort();
  const child = start('npx', [
    'vite',
    'preview',
    '--host',
    '127.0.0.1',
    '--port',
    String(port),
    '--strictPort',
    '--bypass-lock',
  ]);
  const base = `http://127.0.0.1:${port}`;
  await waitForHttp(`${base}/course.html`, child, 'vite preview');
  return base;
}

/** Xvfb on a free display, then WebKitWebDriver on a free port; resolves with the driver's URL. */
export async function startWebKitDriver(): Promise<string> {
  const xvfb = spawn(
    'Xvfb',
    ['-displayfd', '3', '-screen', '0', '1920x1200x24', '-nolisten', 'tcp'],
    { detached: true, stdio: ['ignore', 'ignore', 'pipe', 'pipe'] },
  );
  started.push(xvfb);
  const display = await new Promise<string>((resolve, reject) => {
    let text = '';
    const timer = setTimeout(
      () => reject(new Error('Xvfb did not report a display in 10 s')),
      10_000,
    );
    xvfb.stdio[3]!.on('data', (b: Buffer) => {
      text += b;
      if (text.includes('\n')) {
        clearTimeout(timer);
        resolve(`:${text.trim()}`);
      }
    });
    xvfb.once('exit', (code) => reject(new Error(`Xvfb exited (${code})`)));
  });
  const port = await freePort();
  const driver = start('WebKitWebDriver', [`--port=${port}`], { ...process.env, DISPLAY: display });
  const url = `http://127.0.0.1:${port}`;
  await waitForHttp(`${url}/status`, driver, 'WebKitWebDriver');
  return url;
}
