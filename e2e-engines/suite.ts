// The cross-engine tests, on the built site (dist/ served by vite preview): the teaching page
// (Fig. 2 draws, a pointer drag moves every control point by m_i ΔP, a key moves a knot by one
// unit), the course page (both elements and the sandboxed iframe render with no console error and
// no CSP violation; an element added there with the why and influence parts shows step 2 and
// the exact m_i), embed.html's own policy in the sandboxed frame (no inline script, eval or other
// origin; issue 15, defect 3) and the iframe's height settling (issue 15, defect 4).
import { readFileSync } from 'node:fs';
import { shiftMultipliers } from '../src/spline/index.ts';
import type { EngineDriver } from './drivers.ts';

export interface EngineTest {
  name: string;
  /** Engines where the test fails today for a filed defect, with the reason. The runner reports
   * such a failure loudly as known, not as failed, and a pass there as a failure (drop the mark). */
  knownFailure?: Partial<Record<string, string>>;
  run(d: EngineDriver, base: string): Promise<void>;
}

/** In-page helpers: a query that looks into open shadow roots, and a poll. */
const LIB = `
const deep = (sel, root = document) => {
  const hit = root.querySelector(sel);
  if (hit) return hit;
  for (const el of root.querySelectorAll('*')) {
    if (el.shadowRoot) { const f = deep(sel, el.shadowRoot); if (f) return f; }
  }
  return null;
};
const within = (host, sel) => { const h = deep(host); return h && deep(sel, h.shadowRoot ?? h); };
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const until = async (what, fn, ms = 10000) => {
  const end = Date.now() + ms;
  for (;;) { const v = fn(); if (v) return v; if (Date.now() > end) throw new Error('timed out waiting for ' + what); await sleep(50); }
};
const frames = () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
const pts = (prefix, root = document) => {
  const out = {};
  const walk = (r) => { for (const el of r.querySelectorAll('[data-testid^="' + prefix + '"]')) out[el.getAttribute('data-testid').slice(prefix.length)] = [Number(el.getAttribute('data-x')), Number(el.getAttribute('data-y'))];
    for (const el of r.querySelectorAll('*')) if (el.shadowRoot) walk(el.shadowRoot); };
  walk(root);
  return out;
};
`;
const page = (body: string) => `${LIB}\n${body}`;

function check(ok: boolean, message: string): void {
  if (!ok) throw new Error(message);
}
function near(actual: number, expected: number, what: string): void {
  const scale = Math.max(1, Math.abs(actual), Math.abs(expected));
  check(Math.abs(actual - expected) <= 1e-9 * scale, `${what}: ${actual}, expected ${expected}`);
}
type Pts = Record<string, [number, number]>;

/** scorm-again's SCORM 1.2 runtime (a classic script defining Scorm12API), the LMS stand-in. */
const SCORM12 = readFileSync('node_modules/scorm-again/dist/scorm12.min.js', 'utf8');

/** Every control point moved by m_i·ΔP from `before` to `after` (fig2: open, n = 12, k = 6). */
function expectMove(before: Pts, after: Pts, d: [number, number]): void {
  const m = shiftMultipliers(12, 6, 'open');
  check(
    Object.keys(after).length === 13,
    `13 control points drawn, got ${Object.keys(after).length}`,
  );
  for (let i = 0; i <= 12; i++) {
    const b = before[i];
    const a = after[i];
    check(b !== undefined && a !== undefined, `control point ${i} drawn`);
    near(a![0], b![0] + m[i]! * d[0], `Q'_${i}.x`);
    near(a![1], b![1] + m[i]! * d[1], `Q'_${i}.y`);
  }
}

async function openTeaching(d: EngineDriver, base: string): Promise<void> {
  await d.goto(`${base}/index.html#preset=fig2`, 1280, 900);
  await d.run(
    page(
      `await until('Fig. 2 drawn', () => /^M/.test(deep('[data-testid="curve-after"]')?.getAttribute('d') ?? '') && Object.keys(pts('ctrl-after-')).length === 13);`,
    ),
  );
}

/** Console errors, uncaught errors and CSP violations the page and the frame recorded. */
async function recorded(d: EngineDriver): Promise<string[]> {
  const read =
    'return window.__ks ? [...window.__ks.csp.map((c) => "csp: " + c), ...window.__ks.errors] : ["recorder missing"];';
  const top = await d.run<string[]>(read);
  const inFrame = await d.run<string[]>(read, '#demo-frame');
  return tally([...d.problems(), ...top, ...inFrame.map((p) => `frame: ${p}`)]);
}

/** Repeats counted once: "message (×55)". */
function tally(problems: string[]): string[] {
  const counts = new Map<string, number>();
  for (const p of problems) counts.set(p, (counts.get(p) ?? 0) + 1);
  return [...counts].map(([p, n]) => (n > 1 ? `${p} (×${n})` : p));
}

async function openCourse(d: EngineDriver, base: string, width: number): Promise<void> {
  await d.goto(`${base}/course.html`, width, 900);
  await d.run(
    page(`
    for (const host of ['#demo-en', '#demo-ja'])
      await until(host + ' drawn', () => /^M/.test(within(host, '[data-testid="curve-after"]')?.getAttribute('d') ?? ''));`),
  );
  await d.run(
    page(
      `try {
        await until('the frame drawn', () => /^M/.test(deep('[data-testid="curve-after"]')?.getAttribute('d') ?? ''), 5000);
      } catch (e) {
        const got = performance.getEntriesByType('resource').map((r) => new URL(r.name).pathname.slice(1));
        throw new Error(e.message + ' (the frame loaded: ' + (got.join(', ') || 'no resources') + ')');
      }`,
    ),
    '#demo-frame',
  );
}

/**
 * In-page probe of what a document's policy lets through: an injected inline script, eval and
 * new Function (called from a later task, outside the driver's own evaluation, which engines
 * exempt from CSP), and a script from another origin (`other`). Returns what ran and the
 * violations reported.
 */
const probePolicy = (other: string) =>
  page(`
  const violations = [];
  document.addEventListener('securitypolicyviolation', (e) => violations.push(e.violatedDirective + ' ' + e.blockedURI));
  const later = (fn) => new Promise((r) => setTimeout(() => { try { r(fn()); } catch { r(false); } }, 0));
  window.__probeInline = false;
  const s = document.createElement('script');
  s.textContent = 'window.__probeInline = true;';
  document.body.append(s);
  const evalRan = await later(() => (0, eval)('1 + 1') === 2);
  const functionRan = await later(() => new Function('return 2')() === 2);
  const otherOrigin = await new Promise((r) => {
    const x = document.createElement('script');
    x.src = ${JSON.stringify(other)} + '/course.js?probe';
    x.onload = () => r(true);
    x.onerror = () => r(false);
    document.body.append(x);
    setTimeout(() => r(false), 3000);
  });
  await sleep(100);
  return { inline: window.__probeInline === true, eval: evalRan, function: functionRan, otherOrigin, violations };`);

interface Probe {
  inline: boolean;
  eval: boolean;
  function: boolean;
  otherOrigin: boolean;
  violations: string[];
}

export const TESTS: EngineTest[] = [
  {
    name: 'teaching page: Fig. 2 draws',
    async run(d, base) {
      await openTeaching(d, base);
      const knots = await d.run<number>(page(`return Object.keys(pts('knot-')).length;`));
      check(knots === 11, `11 knots drawn, got ${knots}`);
      const problems = [
        ...d.problems(),
        ...(await d.run<string[]>('return window.__ks ? window.__ks.errors : [];')),
      ];
      check(problems.length === 0, `no errors, got ${problems.join('; ')}`);
    },
  },
  {
    name: 'teaching page: a pointer drag of knot 6 moves every control point by m_i ΔP',
    async run(d, base) {
      await openTeaching(d, base);
      const start = await d.run<{ before: Pts; p0: [number, number]; xy: [number, number] }>(
        page(`
        deep('[data-testid="reset"]').click();
        await frames();
        const dot = deep('[data-testid="knot-6"] .ks-knot-dot');
        dot.scrollIntoView({ block: 'center' });
        await frames();
        const r = dot.getBoundingClientRect();
        return { before: pts('ctrl-before-'), p0: pts('knot-')[6], xy: [r.x + r.width / 2, r.y + r.height / 2] };`),
      );
      await d.drag(start.xy[0], start.xy[1], 40, -30, 12);
      const end = await d.run<{ after: Pts; p1: [number, number] }>(
        page(
          `await frames(); await sleep(50); await frames(); return { after: pts('ctrl-after-'), p1: pts('knot-')[6] };`,
        ),
      );
      const delta: [number, number] = [end.p1[0] - start.p0[0], end.p1[1] - start.p0[1]];
      check(Math.hypot(...delta) > 5, `knot 6 moved by ${delta} (more than 5 units expected)`);
      check(delta[1] > 0, `screen up is model up: ΔP = ${delta}`);
      expectMove(start.before, end.after, delta);
    },
  },
  {
    name: 'teaching page: ArrowUp on focused knot 6 moves it by 1 unit',
    async run(d, base) {
      await openTeaching(d, base);
      const start = await d.run<{ before: Pts; p0: [number, number] }>(
        page(`
        deep('[data-testid="reset"]').click();
        await frames();
        deep('[data-testid="knot-6"]').focus();
        return { before: pts('ctrl-before-'), p0: pts('knot-')[6] };`),
      );
      await d.press('ArrowUp');
      const end = await d.run<{ after: Pts; p1: [number, number] }>(
        page(
          `await frames(); await sleep(50); return { after: pts('ctrl-after-'), p1: pts('knot-')[6] };`,
        ),
      );
      near(end.p1[0], start.p0[0], 'knot 6 x');
      near(end.p1[1], start.p0[1] + 1, 'knot 6 y');
      expectMove(start.before, end.after, [0, 1]);
    },
  },
  {
    name: 'teaching page: the influence matrix, the why panel and the segment labels are drawn from the solve',
    async run(d, base) {
      await openTeaching(d, base);
      const got = await d.run<{ cells: number[]; b4: number; labels: number[]; step2: boolean }>(
        page(`
        await until('teaching parts drawn', () => deep('[data-testid="influence-6-12"]') && deep('[data-testid="b-4"]'));
        const cells = [];
        for (let i = 0; i <= 12; i++) cells.push(Number(deep('[data-testid="influence-6-' + i + '"]').getAttribute('data-value')));
        const labels = [...document.querySelectorAll('[data-testid^="segment-label-"]')].map((e) => Number(e.getAttribute('data-ratio')));
        deep('[data-testid="why-next"]').click();
        await frames();
        const s2 = deep('[data-testid="why-step-2"]');
        return { cells, b4: Number(deep('[data-testid="b-4"]').getAttribute('data-value')), labels, step2: !!s2 && !s2.hidden && s2.getClientRects().length > 0 };`),
      );
      const m = shiftMultipliers(12, 6, 'open');
      for (const [i, v] of got.cells.entries()) near(v, m[i]!, `influence-6-${i}`);
      check(got.b4 === 71, `b-4 is 71, got ${got.b4}`);
      check(
        got.labels.length >= 8 && Math.max(...got.labels) === 1,
        `segment labels ${got.labels}`,
      );
      check(got.step2, 'Next shows step 2');
    },
  },
  {
    name: 'teaching page: a pointer drag moves the exercise guess marker (screen up is model up)',
    async run(d, base) {
      await d.goto(`${base}/index.html#exercise=basics`, 1280, 900);
      const start = await d.run<{ xy: [number, number]; y: number }>(
        page(`
        await until('the first question', () => deep('[data-testid="exercise-answer"]')?.getAttribute('data-y'));
        const ring = deep('[data-testid="exercise-answer"] .ks-guess-ring');
        ring.scrollIntoView({ block: 'center' });
        await frames();
        const r = ring.getBoundingClientRect();
        return { xy: [r.x + r.width / 2, r.y + r.height / 2], y: Number(deep('[data-testid="exercise-answer"]').getAttribute('data-y')) };`),
      );
      await d.drag(start.xy[0], start.xy[1], 0, -40, 10);
      const y = await d.run<number>(
        page(
          `await frames(); await sleep(50); return Number(deep('[data-testid="exercise-answer"]').getAttribute('data-y'));`,
        ),
      );
      check(y > start.y + 1, `the guess moved up in the model: ${start.y} → ${y}`);
    },
  },
  {
    name: 'course page: both elements and the sandboxed iframe render; no console error, no CSP violation',
    async run(d, base) {
      await openCourse(d, base, 1280);
      // Where the recorder came late (WebKit), a resource CSP blocked at load shows as missing.
      const loaded = (files: string[]) =>
        `const got = performance.getEntriesByType('resource').map((e) => new URL(e.name).pathname.slice(1));
         return ${JSON.stringify(files)}.filter((f) => !got.includes(f));`;
      const missing = await d.run<string[]>(
        loaded(['course.css', 'knotshift-embed.js', 'course.js']),
      );
      check(missing.length === 0, `resources not loaded: ${missing.join(', ')}`);
      // embed.html carries its script and style inline (allowed by hash), so a frame whose 'self'
      // matches nothing (WebKit, opaque origin) has no file of its own to block (defect 3).
      const fetched = await d.run<string[]>(
        `return performance.getEntriesByType('resource').map((e) => e.name);`,
        '#demo-frame',
      );
      check(fetched.length === 0, `the frame fetched ${fetched.join(', ')}`);
      // Work a widget a little so lazily run code runs too.
      const y0 = await d.run<number>(
        page(
          `const k = within('#demo-en', '[data-testid="knot-6"]'); k.focus(); return Number(k.getAttribute('data-y'));`,
        ),
      );
      await d.press('ArrowUp');
      const y1 = await d.run<number>(
        page(
          `await frames(); await sleep(200); return Number(within('#demo-en', '[data-testid="knot-6"]').getAttribute('data-y'));`,
        ),
      );
      near(y1, y0 + 1, 'course page knot 6 y after ArrowUp');
      const problems = await recorded(d);
      check(problems.length === 0, problems.join('; '));
    },
  },
  {
    name: 'course page: elements with panels="figure,why,influence" step="2" (why step 2, the exact m_i) and panels="figure,exercise" exercise="basics" (question 1); no console error, no CSP violation',
    async run(d, base) {
      await d.goto(`${base}/course.html`, 1280, 900);
      // Added by script to the course page (default-src 'self'): the teaching parts come as chunks.
      const got = await d.run<{
        shown: string | null;
        visible: boolean;
        rows: number[][];
        question: string;
      }>(
        page(`
        const el = document.createElement('knot-shift-demo');
        el.id = 'demo-parts';
        el.setAttribute('preset', 'fig2');
        el.setAttribute('panels', 'figure,why,influence');
        el.setAttribute('step', '2');
        document.querySelector('main').append(el);
        const ex = document.createElement('knot-shift-demo');
        ex.id = 'demo-exercise';
        ex.setAttribute('preset', 'fig2');
        ex.setAttribute('panels', 'figure,exercise');
        ex.setAttribute('exercise', 'basics');
        document.querySelector('main').append(ex);
        await until('the first question', () => within('#demo-exercise', '[data-testid="exercise-reveal"]'));
        const question = within('#demo-exercise', '[data-testid="exercise"]').textContent;
        await until('why and influence drawn', () => within('#demo-parts', '[data-testid="influence-11-12"]') && within('#demo-parts', '[data-testid="why-step-2"]'));
        await frames();
        const s2 = within('#demo-parts', '[data-testid="why-step-2"]');
        const rows = [1, 6].map((k) => Array.from({ length: 13 }, (_, i) => Number(within('#demo-parts', '[data-testid="influence-' + k + '-' + i + '"]').getAttribute('data-value'))));
        return { shown: within('#demo-parts', '.ks-why-step:not([hidden])')?.getAttribute('data-testid') ?? null, visible: !s2.hidden && s2.getClientRects().length > 0, rows, question };`),
      );
      check(
        got.shown === 'why-step-2' && got.visible,
        `why shows ${got.shown} (visible: ${got.visible})`,
      );
      check(
        got.question.includes('question 1 of 6'),
        `the exercise part says: ${got.question.slice(0, 80)}`,
      );
      for (const [r, k] of [1, 6].entries()) {
        const m = shiftMultipliers(12, k, 'open');
        for (const [i, v] of got.rows[r]!.entries()) near(v, m[i]!, `influence-${k}-${i}`);
      }
      const problems = await recorded(d);
      check(problems.length === 0, problems.join('; '));
    },
  },
  {
    // The score values themselves are checked in Chromium (e2e/scorm.spec.ts, which answers a
    // whole set); here each engine runs the SCO's API search and its session under a real runtime.
    name: "SCORM package (dist/scorm/, the zip's SCO): alone it says the score is not recorded; under scorm-again's Scorm12API it finds the API through window.parent, initializes, is incomplete, commits, and finishes when left",
    async run(d, base) {
      await d.goto(`${base}/scorm/index.html`, 1280, 900);
      const got = await d.run<{ alone: string; calls: string[]; status: string; said: string }>(
        page(`
        const alone = await until('the status line', () => document.querySelector('[data-testid="scorm-status"]')?.textContent);
        (0, eval)(${JSON.stringify(SCORM12)});
        window.API = new Scorm12API({ logLevel: 5, autocommit: false });
        const calls = [];
        for (const n of ['LMSInitialize', 'LMSSetValue', 'LMSCommit', 'LMSFinish'])
          window.API.on(n, (k) => calls.push(n + (typeof k === 'string' ? ' ' + k : '')));
        const f = document.createElement('iframe');
        f.style.width = '1200px';
        f.style.height = '800px';
        f.src = 'index.html';
        document.body.append(f);
        const said = await until('the SCO’s status', () => f.contentDocument?.querySelector('[data-testid="scorm-status"]')?.textContent);
        await until('its first commit', () => calls.includes('LMSCommit'));
        const status = window.API.LMSGetValue('cmi.core.lesson_status');
        f.src = 'about:blank';
        await until('LMSFinish', () => calls.includes('LMSFinish'));
        return { alone, calls, status, said };`),
      );
      check(got.alone.includes('not being recorded'), `alone, the SCO says: ${got.alone}`);
      check(
        got.said.includes('recorded in your course'),
        `under the LMS, the SCO says: ${got.said}`,
      );
      check(got.calls[0] === 'LMSInitialize', `calls: ${got.calls.join(', ')}`);
      check(got.status === 'incomplete', `lesson_status: ${got.status}`);
      check(got.calls.at(-1) === 'LMSFinish', `calls: ${got.calls.join(', ')}`);
      check(
        got.calls.includes('LMSSetValue cmi.core.session_time'),
        `calls: ${got.calls.join(', ')}`,
      );
    },
  },
  {
    name: "embed.html's own policy refuses inline script, eval and other origins in the sandboxed frame, and so does the teaching page's",
    async run(d, base) {
      const other = base.replace('127.0.0.1', 'localhost');
      // The probe can see each of them: the SCORM launch page has no policy (an LMS serves it in
      // a frame of its own), so all four run there.
      await d.goto(`${base}/scorm/index.html`, 1280, 900);
      const open = await d.run<Probe>(probePolicy(other));
      check(
        open.inline && open.eval && open.function && open.otherOrigin,
        `the probe on a page without a policy: ${JSON.stringify(open)}`,
      );
      // The teaching page's own policy (issue 28: default-src 'self') refuses all four.
      await openTeaching(d, base);
      const teaching = await d.run<Probe>(probePolicy(other));
      check(
        !teaching.inline && !teaching.eval && !teaching.function && !teaching.otherOrigin,
        `the teaching page let through: ${JSON.stringify(teaching)}`,
      );
      await openCourse(d, base, 1280);
      const framed = await d.run<Probe>(probePolicy(other), '#demo-frame');
      check(
        !framed.inline && !framed.eval && !framed.function && !framed.otherOrigin,
        `the frame let through: ${JSON.stringify(framed)}`,
      );
      // Every engine reports the two blocked scripts; WebKit reports a refused eval only to its console.
      check(
        framed.violations.length >= 2,
        `violations reported: ${framed.violations.join('; ') || 'none'}`,
      );
    },
  },
  ...[1000, 1280].map(
    (width): EngineTest => ({
      name: `course page at ${width} px: the iframe's height settles (no knotshift:resize for 2 s)`,
      async run(d, base) {
        await openCourse(d, base, width);
        const result = await d.run<{ settled: boolean; late: number[]; height: number }>(
          page(`
          const frame = document.getElementById('demo-frame');
          let last = Date.now();
          const seen = [];
          window.addEventListener('message', (e) => {
            if (e.source === frame.contentWindow && e.data && e.data.type === 'knotshift:resize') { last = Date.now(); seen.push(e.data.height); }
          });
          const end = Date.now() + 8000;
          while (Date.now() - last < 500 && Date.now() < end) await sleep(50);
          const settled = Date.now() - last >= 500;
          const from = seen.length;
          await sleep(2000);
          return { settled, late: seen.slice(from), height: frame.getBoundingClientRect().height };`),
        );
        check(
          result.settled && result.late.length === 0,
          `still resizing: ${result.late.length} messages in 2 s after ${result.settled ? 'settling' : '8 s without a quiet 0.5 s'} (heights ${[...new Set(result.late)].join('/')})`,
        );
        check(
          result.height > 500,
          `the iframe is ${result.height} px tall (more than 500 expected)`,
        );
      },
    }),
  ),
];
