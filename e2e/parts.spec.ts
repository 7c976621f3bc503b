import { readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { expect, type Frame, type Locator, type Page, test } from '@playwright/test';
import { PREVIEW_PORT } from '../playwright.config.ts';

// Issue 21, "Done means": the teaching parts on a course page. The element and the sandboxed
// embed.html on the built site (dist/, served by vite preview) show the why section, the influence
// map and the exercises with the same hooks and values as the teaching page; a figure-only element
// fetches only what the figure needs.

const BASE = `http://127.0.0.1:${PREVIEW_PORT}`;
/** As strict as course hosts get for scripts and styles: files of this origin only. */
const STRICT = "script-src 'self'; style-src 'self'";

/**
 * The ceiling `npm run size` holds "a figure-only element" to (scripts/size.mjs, kB gzip level 9,
 * 1 kB = 1000 bytes), read from its source so the two cannot drift apart. Issue 21's target is
 * 64 kB; the ceiling comes down to it as the entry shrinks.
 */
const FIGURE_ONLY_KB = (() => {
  const src = readFileSync(new URL('../scripts/size.mjs', import.meta.url), 'utf8');
  const m = /what: 'a figure-only element[^']*',\s*files: \w+,\s*kB: ([\d.]+)/.exec(src);
  if (!m) throw new Error('scripts/size.mjs: no kB ceiling for "a figure-only element"');
  return Number(m[1]);
})();

/** Parts with a chunk of their own that a figure-only element does not show (dist/chunks/<part>-<hash>.js). */
const NOT_SHOWN = [
  'why',
  'influence',
  'exercise',
  'tables',
  'findings',
  'errata',
  'toolbar',
  'ja',
  'magnify',
  'decay',
  'degrees',
];

/**
 * Serves `body` as a page of the preview origin at `path`, with `policy` as its CSP header, so
 * 'self' is the built site and the page loads /knotshift-embed.js from it as a course site would.
 */
async function host(page: Page, path: string, body: string, policy = STRICT): Promise<void> {
  await page.route(`${BASE}${path}`, (route) =>
    route.fulfill({
      status: 200,
      contentType: 'text/html; charset=utf-8',
      headers: { 'Content-Security-Policy': policy },
      body: `<!doctype html>
<html lang="en">
  <head>
    <meta charset="utf-8" />
    <title>knotshift parts on a course page</title>
    <script type="module" src="/knotshift-embed.js"></script>
  </head>
  <body>
    <main>${body}</main>
  </body>
</html>`,
    }),
  );
}

/**
 * Records console errors and uncaught errors (of the page and its frames: returned) and CSP
 * violations (in each document: read them with `violations`).
 */
async function recordProblems(page: Page): Promise<string[]> {
  const problems: string[] = [];
  page.on('console', (m) => m.type() === 'error' && problems.push(`console: ${m.text()}`));
  page.on('pageerror', (e) => problems.push(`error: ${e.message}`));
  await page.addInitScript(() => {
    (window as unknown as { cspViolations: string[] }).cspViolations = [];
    document.addEventListener('securitypolicyviolation', (e) => {
      (window as unknown as { cspViolations: string[] }).cspViolations.push(
        `${e.violatedDirective} ${e.blockedURI}`,
      );
    });
  });
  return problems;
}

const violations = (where: Page | Frame) =>
  where.evaluate(
    () =>
      (window as unknown as { cspViolations?: string[] }).cspViolations ?? [
        'no recorder in this document',
      ],
  );

/** A hook's model position (data-x, data-y). */
async function xy(where: Page | Locator, testid: string): Promise<number[]> {
  const el = where.getByTestId(testid);
  return [Number(await el.getAttribute('data-x')), Number(await el.getAttribute('data-y'))];
}

/**
 * Every hook whose test id starts with one of `prefixes` and that carries a data-value, looking
 * into open shadow roots: test id → data-value.
 */
function hookValues(where: Page | Frame, prefixes: string[]): Promise<Record<string, string>> {
  return where.evaluate((prefixes) => {
    const out: Record<string, string> = {};
    const walk = (root: Document | ShadowRoot) => {
      for (const el of root.querySelectorAll('*')) {
        const id = el.getAttribute('data-testid');
        const v = el.getAttribute('data-value');
        if (id && v !== null && prefixes.some((p) => id.startsWith(p))) out[id] = v;
        if (el.shadowRoot) walk(el.shadowRoot);
      }
    };
    walk(document);
    return out;
  }, prefixes);
}

/** The hooks compared between the teaching page and a course page: why's numbers and the map. */
const COMPARED = ['b-', 'footnote-', 'why-', 'influence-'];

/** The teaching page of the same build at Fig. 2, why step 2: its hooks' values. */
async function teachingValues(page: Page): Promise<Record<string, string>> {
  const teaching = await page.context().newPage();
  await teaching.goto(`${BASE}/index.html#preset=fig2&step=2`);
  await expect(teaching.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(teaching.getByTestId('why-step-2')).toBeVisible();
  await expect(teaching.getByTestId('influence-6-12')).toBeAttached();
  const values = await hookValues(teaching, COMPARED);
  await teaching.close();
  return values;
}

/** Checks a course page's values against the teaching page's: the same hooks, the same values. */
function expectSameValues(course: Record<string, string>, teaching: Record<string, string>): void {
  // The few the issue names, by name (so an empty match cannot pass) …
  for (const id of [
    'b-1',
    'b-4',
    'b-10',
    'footnote-2',
    'footnote-6',
    'influence-6-0',
    'influence-6-6',
    'influence-6-12',
    'influence-1-0',
    'influence-11-12',
  ]) {
    expect(teaching[id], `${id} on the teaching page`).toBeDefined();
    expect(course[id], id).toBe(teaching[id]);
  }
  // … and then every one of them: 11 × 13 cells and the why section's numbers.
  expect(Object.keys(course).filter((id) => /^influence-\d+-\d+$/.test(id))).toHaveLength(11 * 13);
  expect(course).toEqual(teaching);
}

test('a strict-CSP course page: panels="figure,why,influence" step="2" shows why step 2 and the map with the teaching page’s values; no console error, no CSP violation', async ({
  page,
}) => {
  const problems = await recordProblems(page);
  await host(
    page,
    '/parts-why.html',
    '<knot-shift-demo id="demo" preset="fig2" panels="figure,why,influence" step="2"></knot-shift-demo>',
  );
  await page.goto(`${BASE}/parts-why.html`);
  const demo = page.locator('#demo');
  await expect(demo.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  // The lazy parts have come: step 2 is the one shown, the map has its cells.
  await expect(demo.getByTestId('why-step-2')).toBeVisible();
  await expect(demo.locator('.ks-why-step:not([hidden])')).toHaveAttribute(
    'data-testid',
    'why-step-2',
  );
  await expect(demo.getByTestId('why-tab-2')).toHaveAttribute('aria-current', 'step');
  await expect(demo.getByTestId('influence-map')).toBeVisible();
  await expect(demo.getByTestId('influence-6-12')).toBeAttached();
  // Only the parts asked for.
  await expect(demo.locator('.ks-tables')).toHaveCount(0);
  await expect(demo.getByTestId('exercise')).toHaveCount(0);

  expectSameValues(await hookValues(page, COMPARED), await teachingValues(page));

  // Work it a little so lazily run code runs too: Next in the why section, a key on knot 6.
  await demo.getByTestId('why-next').click();
  await expect(demo.getByTestId('why-step-3')).toBeVisible();
  await demo.getByTestId('knot-6').focus();
  await page.keyboard.press('ArrowUp');
  await page.waitForTimeout(300);
  expect(await violations(page)).toEqual([]);
  expect(problems).toEqual([]);
  // The policy was in force (else "no violation" would say nothing): an inline script is refused.
  await page.evaluate(() => {
    const s = document.createElement('script');
    s.textContent = 'window.__inlineRan = true;';
    document.body.append(s);
  });
  await expect.poll(() => violations(page)).toEqual([expect.stringMatching(/^script-src/)]);
  expect(await page.evaluate(() => (window as { __inlineRan?: boolean }).__inlineRan)).toBe(
    undefined,
  );
});

test('a strict-CSP course page: panels="figure,exercise" exercise="basics" opens question 1 with its answer hidden; Reveal shows the teaching page’s Q₇′', async ({
  page,
}) => {
  const problems = await recordProblems(page);
  await host(
    page,
    '/parts-exercise.html',
    '<knot-shift-demo id="demo" preset="fig2" panels="figure,exercise" exercise="basics"></knot-shift-demo>',
  );
  await page.goto(`${BASE}/parts-exercise.html`);
  const demo = page.locator('#demo');
  const ex = demo.getByTestId('exercise');
  await expect(demo.getByTestId('exercise-reveal')).toBeVisible();
  await expect(ex).toContainText('question 1 of 6');
  await expect(ex).toContainText('Q₇');
  // The answer is hidden; the guess starts on Q₇.
  await expect(demo.getByTestId('curve-after')).toBeHidden();
  await expect(demo.getByTestId('ctrl-after-7')).toBeHidden();
  await expect(demo.getByTestId('exercise-true')).toBeHidden();
  expect(await xy(demo, 'exercise-answer')).toEqual(await xy(demo, 'ctrl-before-7'));

  // A reveal grades a guess the student moved (issue 25 §3): a quarter unit right, by a key.
  await demo.getByTestId('exercise-answer').focus();
  await page.keyboard.press('ArrowRight');
  await demo.getByTestId('exercise-reveal').click();
  await expect(demo.getByTestId('exercise-true')).toBeVisible();
  await expect(demo.getByTestId('curve-after')).toBeVisible();
  // The guess a quarter unit from Q₇ is wrong: Q₇ moves (m₇ = −0.464).
  await expect(demo.getByTestId('exercise-verdict')).toHaveAttribute('data-correct', 'false');
  await expect(demo.getByTestId('exercise-score')).toHaveAttribute('data-total', '1');
  const truth = await xy(demo, 'exercise-true');
  expect(truth).toEqual(await xy(demo, 'ctrl-after-7'));

  // The teaching page's same question, revealed: the same true point and the same error.
  const teaching = await page.context().newPage();
  await teaching.goto(`${BASE}/index.html#exercise=basics`);
  await expect(teaching.getByTestId('exercise-reveal')).toBeVisible();
  await expect(teaching.getByTestId('exercise')).toContainText('question 1 of 6');
  await teaching.getByTestId('exercise-answer').focus();
  await teaching.keyboard.press('ArrowRight');
  expect(await xy(teaching, 'exercise-answer')).toEqual(await xy(demo, 'exercise-answer'));
  await teaching.getByTestId('exercise-reveal').click();
  await expect(teaching.getByTestId('exercise-true')).toBeVisible();
  expect(await xy(teaching, 'exercise-true')).toEqual(truth);
  const error = (where: Page | Locator) =>
    where.getByTestId('exercise-error').getAttribute('data-error');
  expect(await error(demo)).toBe(await error(teaching));
  await expect(teaching.getByTestId('exercise-verdict')).toHaveAttribute('data-correct', 'false');
  await teaching.close();

  await page.waitForTimeout(200);
  expect(await violations(page)).toEqual([]);
  expect(problems).toEqual([]);
});

test('a figure-only element (panels="figure", English) fetches at most the size.mjs ceiling of JavaScript, gzip, and no chunk of a part it does not show', async ({
  page,
}) => {
  const problems = await recordProblems(page);
  // Every script of the preview origin the browser fetched, and its gzip size (as size.mjs counts).
  const scripts: Promise<[string, number]>[] = [];
  page.on('response', (r) => {
    const url = new URL(r.url());
    if (url.origin !== BASE || !url.pathname.endsWith('.js')) return;
    scripts.push(r.body().then((b) => [url.pathname, gzipSync(b, { level: 9 }).length]));
  });
  await host(
    page,
    '/parts-figure.html',
    '<knot-shift-demo id="demo" preset="fig2" lang="en" panels="figure"></knot-shift-demo>',
  );
  await page.goto(`${BASE}/parts-figure.html`);
  const demo = page.locator('#demo');
  await expect(demo.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await page.waitForLoadState('networkidle');
  // Use it as a reader would, then give idle-time work its chance to fetch anything it would.
  await demo.getByTestId('knot-6').focus();
  await page.keyboard.press('ArrowUp');
  await page.evaluate(
    () => new Promise((r) => requestIdleCallback(() => setTimeout(r, 500), { timeout: 2000 })),
  );
  await page.waitForLoadState('networkidle');

  const fetched = await Promise.all(scripts);
  const bytes = fetched.reduce((s, [, n]) => s + n, 0);
  const lines = fetched
    .sort((a, b) => b[1] - a[1])
    .map(([p, n]) => `  ${(n / 1000).toFixed(2).padStart(6)}  ${p}`);
  console.log(
    `a figure-only element fetched ${fetched.length} scripts, ${(bytes / 1000).toFixed(2)} kB gzip (ceiling ${FIGURE_ONLY_KB} kB, scripts/size.mjs; target 64 kB)\n${lines.join('\n')}`,
  );
  expect(fetched.map(([p]) => p)).toContain('/knotshift-embed.js');
  expect(bytes / 1000).toBeLessThanOrEqual(FIGURE_ONLY_KB);
  const unshown = new RegExp(`^/chunks/(${NOT_SHOWN.join('|')})-[\\w-]+\\.js$`);
  expect(fetched.map(([p]) => p).filter((p) => unshown.test(p))).toEqual([]);
  expect(await violations(page)).toEqual([]);
  expect(problems).toEqual([]);
});

test('the sandboxed embed.html?panels=figure,why,influence&step=2 shows why step 2 and the map with the teaching page’s values', async ({
  page,
}) => {
  const problems = await recordProblems(page);
  await host(
    page,
    '/parts-frame.html',
    `<iframe id="demo-frame" title="knotshift" sandbox="allow-scripts" width="1200" height="1600"
      src="/embed.html?preset=fig2&amp;panels=figure,why,influence&amp;step=2"></iframe>`,
  );
  await page.goto(`${BASE}/parts-frame.html`);
  const frame = page.frameLocator('#demo-frame');
  await expect(frame.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(frame.getByTestId('why-step-2')).toBeVisible();
  await expect(frame.locator('.ks-why-step:not([hidden])')).toHaveAttribute(
    'data-testid',
    'why-step-2',
  );
  await expect(frame.getByTestId('influence-map')).toBeVisible();
  await expect(frame.getByTestId('influence-6-12')).toBeAttached();
  await expect(frame.locator('.ks-tables')).toHaveCount(0);
  const inner = page.frames().find((f) => f.url().includes('/embed.html'))!;
  expectSameValues(await hookValues(inner, COMPARED), await teachingValues(page));
  expect(await violations(page)).toEqual([]);
  expect(await violations(inner)).toEqual([]);
  expect(problems).toEqual([]);
});
