// npm run test:notebook: the notebook widget (python/) for real. Makes or reuses python/.venv
// (pinned by python/requirements-notebook.txt and python/constraints.txt), installs the package
// into it as `pip install ./python[test]` would, runs pytest, then starts JupyterLab headless on a
// free port with a token, in a temporary folder with a notebook, and runs e2e-notebook/ with
// Playwright against it. KNOTSHIFT_FRESH_VENV=1 makes the environment anew (a cold run).
import { spawn, spawnSync } from 'node:child_process';
import { createHash, randomBytes } from 'node:crypto';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';

const ROOT = resolve(import.meta.dirname, '..');
const PY = join(ROOT, 'python');
const VENV = join(PY, '.venv');
const BIN = join(VENV, 'bin');
const STAMP = join(VENV, 'knotshift-stamp');
const BUNDLE = join(PY, 'src/knotshift/static/knotshift-widget.js');
const started = Date.now();
const secs = (t: number) => `${((Date.now() - t) / 1000).toFixed(1)} s`;

/** Runs a command with its output shown; exits with its code when it fails. */
function run(cmd: string, args: string[], cwd = ROOT): void {
  const r = spawnSync('nice', ['-n', '19', cmd, ...args], { cwd, stdio: 'inherit' });
  if (r.status !== 0) {
    console.error(`notebook: ${cmd} ${args.join(' ')} failed (${r.status ?? r.signal})`);
    process.exit(r.status || 1);
  }
}

if (!existsSync(BUNDLE)) {
  console.error(`notebook: ${BUNDLE} is missing — run npm run build first`);
  process.exit(2);
}

// The environment: what it was made from, so a change of pins or of Python makes it anew.
const python = process.env.PYTHON ?? 'python3';
const version = spawnSync(python, ['--version'], { encoding: 'utf8' }).stdout.trim();
const want = createHash('sha256')
  .update(version)
  .update(readFileSync(join(PY, 'requirements-notebook.txt')))
  .update(readFileSync(join(PY, 'constraints.txt')))
  .digest('hex');
const fresh = process.env.KNOTSHIFT_FRESH_VENV === '1';
let t = Date.now();
if (fresh || !existsSync(STAMP) || readFileSync(STAMP, 'utf8') !== want) {
  console.log(`notebook: making ${VENV} (${version}) …`);
  rmSync(VENV, { recursive: true, force: true });
  run(python, ['-m', 'venv', VENV]);
  run(join(BIN, 'pip'), [
    'install',
    '-q',
    '--disable-pip-version-check',
    '-r',
    join(PY, 'requirements-notebook.txt'),
    '-c',
    join(PY, 'constraints.txt'),
  ]);
  writeFileSync(STAMP, want);
  console.log(`notebook: environment made in ${secs(t)}`);
} else console.log(`notebook: reusing ${VENV}`);

// The package itself, anew each run (the bundle changes with every build); hatchling is in the
// environment, so this needs no download.
t = Date.now();
run(join(BIN, 'pip'), [
  'install',
  '-q',
  '--disable-pip-version-check',
  '--no-build-isolation',
  '--no-deps',
  '--force-reinstall',
  `${PY}[test]`,
]);
run(join(BIN, 'pip'), ['check', '-q', '--disable-pip-version-check']);
console.log(`notebook: package installed in ${secs(t)}`);

t = Date.now();
run(join(BIN, 'python'), ['-m', 'pytest', '-q', '-p', 'no:cacheprovider', 'tests'], PY);
console.log(`notebook: pytest in ${secs(t)}`);

/** A port nobody listens on now. */
function freePort(): Promise<number> {
  return new Promise((done, fail) => {
    const s = createServer();
    s.once('error', fail);
    s.listen(0, '127.0.0.1', () => {
      const port = (s.address() as { port: number }).port;
      s.close(() => done(port));
    });
  });
}

// JupyterLab with every folder of its own in a temporary one: no setting, kernel or workspace
// of this machine's user reaches the test, and none of the test's stays behind.
const home = mkdtempSync(join(tmpdir(), 'knotshift-notebook-'));
const dir = (name: string) => {
  const p = join(home, name);
  mkdirSync(p, { recursive: true });
  return p;
};
const work = dir('work');
const settings = dir('settings/@jupyterlab/notebook-extension');
// Every cell in the page (no windowing): a cell scrolled away keeps its output in the DOM.
writeFileSync(
  join(settings, 'tracker.jupyterlab-settings'),
  JSON.stringify({ windowingMode: 'none' }),
);
const config = dir('config');
// No "news" question over the notebook.
mkdirSync(join(config, 'labconfig'), { recursive: true });
writeFileSync(
  join(config, 'labconfig/page_config.json'),
  JSON.stringify({ disabledExtensions: { '@jupyterlab/apputils-extension:announcements': true } }),
);
const cell = (source: string) => ({
  cell_type: 'code',
  execution_count: null,
  metadata: {},
  outputs: [],
  source,
});
writeFileSync(
  join(work, 'widget.ipynb'),
  JSON.stringify({
    cells: [
      cell('from knotshift import KnotShift\nw = KnotShift(preset="fig2")\nw'),
      cell('import json\nprint("kernel:", json.dumps({"k": w.state["k"], "d": w.state["d"]}))'),
      cell('w.state = {**w.state, "d": [-12.0, 20.0]}\nprint("set")'),
      cell('w'),
    ],
    metadata: {
      kernelspec: { name: 'python3', display_name: 'Python 3 (ipykernel)', language: 'python' },
    },
    nbformat: 4,
    nbformat_minor: 5,
  }),
);

const port = Number(process.env.NOTEBOOK_PORT ?? (await freePort()));
const token = randomBytes(16).toString('hex');
const env = {
  ...process.env,
  JUPYTER_CONFIG_DIR: config,
  JUPYTER_DATA_DIR: dir('data'),
  JUPYTER_RUNTIME_DIR: dir('runtime'),
  IPYTHONDIR: dir('ipython'),
  JUPYTERLAB_SETTINGS_DIR: join(home, 'settings'),
  JUPYTERLAB_WORKSPACES_DIR: dir('workspaces'),
  JUPYTER_PLATFORM_DIRS: '1',
};
t = Date.now();
const log = join(home, 'jupyterlab.log');
const lab = spawn(
  'nice',
  [
    '-n',
    '19',
    join(BIN, 'jupyter'),
    'lab',
    '--no-browser',
    '--ServerApp.ip=127.0.0.1',
    `--ServerApp.port=${port}`,
    '--ServerApp.port_retries=0',
    `--IdentityProvider.token=${token}`,
    `--ServerApp.root_dir=${work}`,
    '--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate',
    // CI and this machine's sessions run as root, which JupyterLab refuses unless told.
    ...(process.getuid?.() === 0 ? ['--allow-root'] : []),
  ],
  { cwd: work, env, detached: true, stdio: ['ignore', 'pipe', 'pipe'] },
);
let output = '';
lab.stdout?.on('data', (b) => {
  output += b;
});
lab.stderr?.on('data', (b) => {
  output += b;
});
let stopped = false;
const stop = () => {
  if (stopped) return;
  stopped = true;
  writeFileSync(log, output);
  try {
    if (lab.pid) process.kill(-lab.pid, 'SIGTERM');
  } catch {
    // already gone
  }
};
process.on('exit', stop);

const base = `http://127.0.0.1:${port}`;
let up = false;
for (let i = 0; i < 120 && !up && lab.exitCode === null; i++) {
  try {
    up = (await fetch(`${base}/api/status?token=${token}`)).ok;
  } catch {
    // not yet listening
  }
  if (!up) await new Promise((r) => setTimeout(r, 500));
}
if (!up) {
  console.error(`notebook: JupyterLab did not start on ${base}:\n${output.slice(-4000)}`);
  process.exit(1);
}
console.log(`notebook: JupyterLab up on ${base} in ${secs(t)}`);

t = Date.now();
const pw = spawnSync(
  'npx',
  ['playwright', 'test', '-c', 'playwright.notebook.config.ts', ...process.argv.slice(2)],
  {
    cwd: ROOT,
    stdio: 'inherit',
    env: { ...process.env, JUPYTER_URL: base, JUPYTER_TOKEN: token },
  },
);
console.log(`notebook: Playwright in ${secs(t)}; the whole run ${secs(started)}`);
stop();
if (pw.status === 0) rmSync(home, { recursive: true, force: true });
else console.error(`notebook: JupyterLab's log is in ${log}`);
process.exit(pw.status ?? 1);
