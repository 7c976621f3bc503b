import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { expect, test } from '@playwright/test';
import { run } from '../src/cli/main.ts';
import { shiftMultipliers } from '../src/spline/index.ts';

// The npm package as a consumer gets it (issue 28, items 4–7): `npm pack` of this checkout, the
// tarball installed into a fresh project with nothing else, then imported in Node, its command
// run, and a TypeScript host checked against its types. npm test builds dist/ first, so this packs
// with --ignore-scripts (prepack would build it again: about a minute); ~15 s here in all.
const ROOT = resolve('.');
const TSC = join(ROOT, 'node_modules/typescript/bin/tsc');
let dir: string;
let project: string;
let files: string[];

test.describe.configure({ mode: 'serial', timeout: 120_000 });

test.beforeAll(async () => {
  dir = mkdtempSync(join(tmpdir(), 'knotshift-pack-'));
  const packed = JSON.parse(
    execFileSync('npm', ['pack', '--ignore-scripts', '--json', '--pack-destination', dir], {
      cwd: ROOT,
      encoding: 'utf8',
    }),
  ) as { filename: string; size: number; entryCount: number; files: { path: string }[] }[];
  files = packed[0]!.files.map((f) => f.path);
  console.log(`tarball: ${packed[0]!.filename}, ${packed[0]!.size} bytes, ${files.length} files`);
  project = join(dir, 'host');
  mkdirSync(project);
  writeFileSync(join(project, 'package.json'), '{"name":"host","private":true,"type":"module"}\n');
  // No registry needed: the package has no dependencies (d3 is inlined in its bundles).
  execFileSync(
    'npm',
    [
      'install',
      '--no-audit',
      '--no-fund',
      '--prefer-offline',
      '--omit=dev',
      join(dir, packed[0]!.filename),
    ],
    { cwd: project, stdio: 'pipe' },
  );
});
test.afterAll(() => rmSync(dir, { recursive: true, force: true }));

/** The environment for the children, without the colours Playwright asks its workers for. */
const { FORCE_COLOR: _colour, ...env } = process.env;

/** Runs `node -e code` (as CommonJS or an ES module) in the host project; returns its stdout. */
const node = (code: string, type: 'commonjs' | 'module' = 'module') =>
  execFileSync('node', [`--input-type=${type}`, '-e', code], {
    cwd: project,
    env,
    encoding: 'utf8',
  });

test('the tarball holds the element, its chunks, the math, their types, the CLI and the licences, and no teaching site', () => {
  for (const f of [
    'LICENSE',
    'README.md',
    'package.json',
    'dist/THIRD-PARTY-LICENSES.txt',
    'dist/knotshift-embed.js',
    'dist/knotshift-node.js',
    'dist/spline/index.js',
    'dist/spline/index.cjs',
    'dist/cli/knotshift.js',
    'dist/testing/index.js',
    'dist/types/testing/index.d.ts',
    'dist/types/embed/index.d.ts',
    'dist/types/spline/math.d.ts',
  ])
    expect(files, f).toContain(f);
  expect(files.some((f) => f.startsWith('dist/chunks/'))).toBe(true);
  // The teaching page, the course page, the iframe page and their files stay out.
  const site = files.filter((f) =>
    /^dist\/(index\.html|course\.|embed\.|knotshift-frame\.js|assets\/|favicon)/.test(f),
  );
  expect(site).toEqual([]);
  expect(files.filter((f) => /^(src|tests|e2e|public|scripts)\//.test(f))).toEqual([]);
});

test('in Node: the root imports with no DOM and defines nothing; spline imports and requires', () => {
  expect(
    node(
      "const m = await import('knotshift'); console.log(typeof m.KnotShiftDemo, typeof customElements);",
    ).trim(),
  ).toBe('undefined undefined');
  const m6 = String(shiftMultipliers(12, 6, 'open')[6]);
  expect(
    node(
      "const s = await import('knotshift/spline'); console.log(s.shiftMultipliers(12, 6, 'open')[6]);",
    ).trim(),
  ).toBe(m6);
  expect(
    node(
      "console.log(require('knotshift/spline').shiftMultipliers(12, 6, 'open')[6]);",
      'commonjs',
    ).trim(),
  ).toBe(m6);
  // The Playwright helper needs nothing at run time (its Playwright imports are types).
  expect(
    node("const t = await import('knotshift/testing'); console.log(typeof t.knotshift);").trim(),
  ).toBe('function');
  // With a DOM (happy-dom, as a test runner gives one) the same import defines the element.
  const happy = join(ROOT, 'node_modules/happy-dom/lib/index.js');
  expect(
    node(`const { Window } = await import(${JSON.stringify(happy)});
const w = new Window({ url: 'http://localhost/' });
for (const k of ['document', 'HTMLElement', 'customElements', 'CustomEvent', 'CSSStyleSheet'])
  globalThis[k] = w[k];
const m = await import('knotshift');
console.log(customElements.get('knot-shift-demo') === m.KnotShiftDemo && typeof m.KnotShiftDemo);`).trim(),
  ).toBe('function');
  // The licences file carries d3's notices.
  const notices = node(
    "import { readFileSync } from 'node:fs'; console.log(readFileSync('node_modules/knotshift/dist/THIRD-PARTY-LICENSES.txt', 'utf8'));",
  );
  expect(notices).toMatch(/^d3-selection \d+\.\d+\.\d+ \(ISC\)$/m);
  expect(notices).toContain(
    readFileSync(join(ROOT, 'node_modules/d3-selection/LICENSE'), 'utf8').trim(),
  );
});

test('the knotshift command runs from the install alone (no dev dependencies)', () => {
  const bin = join(project, 'node_modules/.bin/knotshift');
  const json = JSON.parse(
    execFileSync(bin, ['table', '--curve', 'open', '--n', '12', '--k', '6', '--format', 'json'], {
      encoding: 'utf8',
      cwd: project,
      env,
    }),
  ) as { multipliers: { i: number; exact: number }[] };
  expect(json.multipliers.map((r) => r.exact)).toEqual(Array.from(shiftMultipliers(12, 6, 'open')));
  const svg = execFileSync(bin, ['figure', '--preset', 'fig2'], {
    encoding: 'utf8',
    cwd: project,
    env,
  });
  // The same file as the sources' command writes (src/cli, run in this process).
  let fromSource = '';
  expect(
    run(
      ['figure', '--preset', 'fig2'],
      (t) => (fromSource += t),
      () => {},
    ),
  ).toBe(0);
  expect(svg).toBe(fromSource);
  expect(svg).toMatch(/<svg[\s\S]*<path[\s\S]*<\/svg>\s*$/);
  let status = 0;
  let stderr = '';
  try {
    execFileSync(bin, ['figure', '--preset', 'nope'], { cwd: project, env, stdio: 'pipe' });
  } catch (e) {
    status = (e as { status: number }).status;
    stderr = String((e as { stderr: Buffer }).stderr);
  }
  expect(status).toBe(2);
  expect(stderr).toMatch(/^knotshift: Unknown preset "nope"/);
});

test('a TypeScript host type-checks against the installed package: the element, state, properties, events', () => {
  writeFileSync(
    join(project, 'host.ts'),
    `import 'knotshift';
import type { KnotShiftChangeDetail, KnotShiftDemo, PlainState } from 'knotshift';
import { shiftMultipliers } from 'knotshift/spline';

const el = document.createElement('knot-shift-demo');
const demo: KnotShiftDemo = el;
const s: PlainState = demo.state;
const curve: 'open' | 'closed' = s.curve;
el.panels = 'figure,table1';
const readonly: boolean = el.readonly;
el.addEventListener('knotshift-change', (e) => {
  const d: KnotShiftChangeDetail = e.detail;
  console.log(d.controlAfter[0]?.[0], d.state.k, curve, readonly);
});
el.addEventListener('knotshift-exercise', (e) => {
  const total: number = e.detail.score.total;
  console.log(total, e.detail.done, e.detail.set);
});
// @ts-expect-error knotshift-change's detail has no score
el.addEventListener('knotshift-change', (e) => e.detail.score);
// @ts-expect-error a flag's property is a boolean
el.readonly = 'yes';
console.log(shiftMultipliers(12, 6, 'open')[6]);
`,
  );
  writeFileSync(
    join(project, 'tsconfig.json'),
    JSON.stringify({
      compilerOptions: {
        strict: true,
        noEmit: true,
        target: 'es2022',
        module: 'nodenext',
        moduleResolution: 'nodenext',
        lib: ['es2022', 'dom', 'dom.iterable'],
        // The package's own declarations are checked too, with no @types of its own installed.
        skipLibCheck: false,
        types: [],
      },
      files: ['host.ts'],
    }),
  );
  let out = '';
  try {
    execFileSync('node', [TSC, '-p', '.'], { cwd: project, env, encoding: 'utf8', stdio: 'pipe' });
  } catch (e) {
    out = String((e as { stdout: string }).stdout);
  }
  expect(out).toBe('');
});
