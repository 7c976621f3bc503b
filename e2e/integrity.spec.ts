import { readFileSync } from 'node:fs';
import { expect, type Page, test } from '@playwright/test';
import { sri } from '../scripts/integrity.ts';
import { type StaticSite, serveStatic } from './staticServer.ts';

// The element snippet pasted into a course page on another origin (issue 28, item 2): the module
// script is fetched with CORS, so the teacher's host must send Access-Control-Allow-Origin, and its
// integrity is the sha384 of the exact file the build wrote. npm test builds dist/ first.
let open: StaticSite;
let closed: StaticSite;
/** The course site (an LMS), another origin: its own port (a route-fulfilled page of a made-up
 * name would meet Chromium's Private Network Access block on loopback first). */
let lms: StaticSite;

test.beforeAll(async () => {
  open = await serveStatic('dist', '/knotshift/', { 'Access-Control-Allow-Origin': '*' });
  closed = await serveStatic('dist', '/knotshift/');
  lms = await serveStatic('dist', '/unused/');
});
test.afterAll(async () => {
  await open.close();
  await closed.close();
  await lms.close();
});

/** The element snippet of the built teaching page served by `site`. */
async function elementSnippet(page: Page, site: StaticSite): Promise<string> {
  await page.goto(`${site.url}#preset=fig2`);
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await page.getByTestId('share').click();
  return page.getByTestId('share-element').inputValue();
}

/** A course page on another origin holding `body`, with the errors and failed requests it saw. */
async function coursePage(page: Page, body: string): Promise<string[]> {
  const problems: string[] = [];
  page.on('console', (m) => m.type() === 'error' && problems.push(m.text()));
  page.on('requestfailed', (r) => problems.push(`failed: ${r.url()}`));
  const path = `/course/week6-${Object.keys(lms.pages).length}.html`;
  lms.pages[path] =
    `<!doctype html><html><head><meta charset="utf-8"><title>week 6</title><link rel="icon" href="data:,"></head><body>${body}</body></html>`;
  await page.goto(`${lms.origin}${path}`);
  return problems;
}

test('the element snippet carries crossorigin and the sha384 of the file served, which is the file built', async ({
  page,
}) => {
  const snippet = await elementSnippet(page, open);
  const m = snippet.match(
    /^<script type="module" src="([^"]+)" crossorigin integrity="(sha384-[^"]+)"><\/script>\n/,
  );
  expect(m, snippet).not.toBeNull();
  const [, src, integrity] = m!;
  expect(src).toBe(`${open.url}knotshift-embed.js`);
  const served = await (await page.request.get(src!)).body();
  expect(integrity).toBe(sri(served));
  expect(integrity).toBe(sri(readFileSync('dist/knotshift-embed.js')));
});

test('from another origin the snippet draws when the host sends Access-Control-Allow-Origin, and not without it or with another file', async ({
  browser,
}) => {
  const ctx = await browser.newContext();
  const snippet = await elementSnippet(await ctx.newPage(), open);

  const ok = await ctx.newPage();
  const okProblems = await coursePage(ok, snippet);
  await expect(ok.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(ok.getByTestId('m-6')).toBeVisible(); // a lazy chunk, fetched with CORS too
  expect(okProblems).toEqual([]);

  // The same snippet pointed at a host that sends no CORS header: the browser refuses the module.
  const noCors = await ctx.newPage();
  const noCorsProblems = await coursePage(noCors, snippet.replaceAll(open.origin, closed.origin));
  await expect.poll(() => noCorsProblems.join('\n')).toMatch(/CORS|Access-Control-Allow-Origin/);
  expect(await noCors.evaluate(() => customElements.get('knot-shift-demo'))).toBeUndefined();

  // A file that is not the one built (a changed byte on the host): integrity refuses it.
  const tampered = await ctx.newPage();
  await tampered.route(`${open.url}knotshift-embed.js`, async (r) => {
    const res = await r.fetch();
    r.fulfill({ response: res, body: `${await res.text()}\n// changed` });
  });
  const tamperedProblems = await coursePage(tampered, snippet);
  await expect.poll(() => tamperedProblems.join('\n')).toMatch(/integrity/i);
  expect(await tampered.evaluate(() => customElements.get('knot-shift-demo'))).toBeUndefined();
  await ctx.close();
});
