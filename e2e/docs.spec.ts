import { expect, type Page, test } from '@playwright/test';
import { docPages } from '../scripts/vite-docs.ts';
import { shiftMultipliers } from '../src/spline/index.ts';
import { knotshift } from '../src/testing/index.ts';
import { type StaticSite, serveStatic } from './staticServer.ts';

// The reference pages (issue 28, item 10) as the build writes them, served from a folder of a
// site as a teacher copies dist/: each is a course page under default-src 'self' whose elements
// must draw, with no policy violation, no console error, no failed request and no link or anchor
// that leads nowhere. npm test builds dist/ first.
const FOLDER = '/site/knotshift/';
const pages = docPages();
let site: StaticSite;

test.beforeAll(async () => {
  site = await serveStatic('dist', FOLDER);
});
test.afterAll(() => site.close());

/** Every console error, page error, response ≥ 400 and policy violation of `page`. */
async function watch(page: Page): Promise<string[]> {
  const problems: string[] = [];
  page.on('console', (m) => m.type() === 'error' && problems.push(`console: ${m.text()}`));
  page.on('pageerror', (e) => problems.push(`error: ${e.message}`));
  page.on('response', (r) => r.status() >= 400 && problems.push(`${r.status()}: ${r.url()}`));
  page.on('requestfailed', (r) => problems.push(`failed: ${r.url()} ${r.failure()?.errorText}`));
  await page.exposeFunction('docsViolation', (what: string) => problems.push(`policy: ${what}`));
  await page.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (e) =>
      (window as unknown as { docsViolation(s: string): void }).docsViolation(
        `${e.violatedDirective} ${e.blockedURI}`,
      ),
    );
  });
  return problems;
}

/** The ids of the HTML at `url` (fetched once per test run). */
const idsOf = new Map<string, Promise<Set<string>>>();
function ids(page: Page, url: string): Promise<Set<string>> {
  let got = idsOf.get(url);
  if (!got) {
    got = page.request.get(url).then(async (r) => {
      expect(r.status(), url).toBe(200);
      return new Set([...(await r.text()).matchAll(/\sid="([^"]+)"/g)].map((m) => m[1]!));
    });
    idsOf.set(url, got);
  }
  return got;
}

for (const doc of pages) {
  test(`docs/${doc.html} (${doc.file}): its elements draw; no violation, error or broken link`, async ({
    page,
  }) => {
    const problems = await watch(page);
    const url = `${site.url}docs/${doc.html}`;
    await page.goto(url);
    await expect(page).toHaveTitle(`${doc.title} — knotshift`);
    const demos = page.locator('knot-shift-demo');
    const count = await demos.count();
    expect(count, 'a live element on every page').toBeGreaterThan(0);
    for (let i = 0; i < count; i++)
      await expect(demos.nth(i).getByTestId('curve-before')).toHaveAttribute('d', /^M/);
    for (const frame of await page.locator('iframe').all()) {
      const framed = page.frameLocator(`iframe[src="${await frame.getAttribute('src')}"]`);
      await expect(framed.getByTestId('curve-before')).toHaveAttribute('d', /^M/);
      // docs.js sizes it from the knotshift:resize messages: the whole widget, no inner scroll.
      await expect.poll(async () => (await frame.boundingBox())!.height).toBeGreaterThan(700);
    }
    // Every link of the page's own site answers, and its #anchor is an id of the page it opens.
    const hrefs = await page
      .locator('a[href]')
      .evaluateAll((as) => (as as HTMLAnchorElement[]).map((a) => a.href));
    for (const href of new Set(hrefs)) {
      const target = new URL(href);
      if (target.origin !== site.origin) continue;
      const anchor = decodeURIComponent(target.hash.slice(1));
      target.hash = '';
      const found = await ids(page, target.href);
      // An element's own links (its findings to its errata) point into its shadow root.
      const here = target.href === url && (await page.locator(`[id="${anchor}"]`).count()) > 0;
      if (anchor) expect(found.has(anchor) || here, `${href} (from ${doc.html})`).toBe(true);
    }
    expect(problems).toEqual([]);
    expect(site.missing).toEqual([]);
  });
}

test('the docs on a phone: nothing wider than the screen but the tables and code, which scroll', async ({
  browser,
}) => {
  const context = await browser.newContext({
    viewport: { width: 390, height: 844 },
    hasTouch: true,
    isMobile: true,
  });
  const page = await context.newPage();
  for (const doc of pages) {
    await page.goto(`${site.url}docs/${doc.html}`);
    await expect(
      page.locator('knot-shift-demo').first().getByTestId('curve-before'),
    ).toHaveAttribute('d', /^M/);
    const width = await page.evaluate(() => document.documentElement.scrollWidth);
    expect(width, doc.html).toBeLessThanOrEqual(390);
  }
  await context.close();
});

test('hooks: the hooks the page names are in the live element; a drag moves every Q by m·d', async ({
  page,
}) => {
  await page.goto(`${site.url}docs/hooks.html`);
  const w = knotshift(page, '#hooks-demo');
  await w.waitForPart('table1');
  const before = await w.controlPoints('before');
  await w.dragKnot(6, 3, -2);
  const s = await w.state();
  expect(s.k).toBe(6);
  const m = shiftMultipliers(12, 6, 'open');
  const after = await w.controlPoints('after');
  after.forEach(([x, y], i) => {
    expect(Math.abs(x - (before[i]![0] + m[i]! * s.d[0]))).toBeLessThan(1e-9);
    expect(Math.abs(y - (before[i]![1] + m[i]! * s.d[1]))).toBeLessThan(1e-9);
  });
});

test('library: Table 1’s row 6 in the live element is shiftMultipliers(12, 6, open)[6], in full', async ({
  page,
}) => {
  await page.goto(`${site.url}docs/library.html`);
  const w = knotshift(page, '#library-demo');
  await w.waitForPart('table1');
  expect((await w.row('m', 6)).exact).toBe(shiftMultipliers(12, 6, 'open')[6]);
  expect(await page.locator('#library-demo').getByTestId('m-6').textContent()).toContain('1.732');
});

test('theme: the variables the page sets on the container reach the element’s drawing', async ({
  page,
}) => {
  await page.goto(`${site.url}docs/theme.html`);
  const demo = page.locator('.docs-dark knot-shift-demo');
  await expect(demo.getByTestId('curve-before')).toHaveAttribute('d', /^M/);
  const plain = await page.evaluate(() => {
    const probe = document.createElement('knot-shift-demo');
    document.body.append(probe);
    const s = getComputedStyle(probe);
    const v = [s.getPropertyValue('--ks-ink'), s.getPropertyValue('--ks-paper')];
    probe.remove();
    return v;
  });
  const themed = await demo.evaluate((el) => {
    const s = getComputedStyle(el);
    return [s.getPropertyValue('--ks-ink'), s.getPropertyValue('--ks-paper')];
  });
  expect(themed.map((v) => v.trim())).toEqual(['#eceff4', '#16181d']);
  expect(plain).not.toEqual(themed);
  // The drawing takes them: the before-curve is stroked in the ink.
  const stroke = await demo
    .getByTestId('curve-before')
    .evaluate((path) => getComputedStyle(path).stroke);
  expect(stroke).toBe('rgb(236, 239, 244)');
});
