import { expect, type Page, test } from '@playwright/test';
import { knotshift } from '../src/testing/index.ts';
import { tool } from './helpers.ts';
import { type StaticSite, serveStatic } from './staticServer.ts';

// dist/ copied into a folder of a site (README's https://school.example/knotshift/, a GitHub Pages
// project site): every page loads its files from beside itself, and the links it gives out point
// at that folder (issue 28, item 1). npm test builds dist/ before the end-to-end tests.
const FOLDER = '/some/folder/';
let site: StaticSite;

test.beforeAll(async () => {
  site = await serveStatic('dist', FOLDER);
});
test.afterAll(() => site.close());

/** Records every failed request, every response ≥ 400, every request off the folder, and errors. */
function watch(page: Page): string[] {
  const problems: string[] = [];
  page.on('requestfailed', (r) => problems.push(`failed: ${r.url()} ${r.failure()?.errorText}`));
  page.on('response', (r) => r.status() >= 400 && problems.push(`${r.status()}: ${r.url()}`));
  page.on('request', (r) => {
    const url = r.url();
    if (!/^(data|blob):/.test(url) && !url.startsWith(site.url) && !url.includes('/course/'))
      problems.push(`off the folder: ${url}`);
  });
  page.on('pageerror', (e) => problems.push(`error: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && problems.push(`console: ${m.text()}`));
  return problems;
}

test('index.html from a folder draws Fig. 2 with no 404, and Share and Copy link point at that folder', async ({
  page,
  context,
}) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  const problems = watch(page);
  await page.addInitScript(() =>
    document.addEventListener('securitypolicyviolation', (e) => {
      const w = window as unknown as { csp?: string[] };
      w.csp = [...(w.csp ?? []), `${e.violatedDirective} ${e.blockedURI}`];
    }),
  );
  await page.goto(`${site.url}#preset=fig2`);
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(page.locator('[data-testid^="ctrl-after-"]')).toHaveCount(13);
  // The favicon is a request of its own that the page never waits for.
  const icon = await page.evaluate(
    () => (document.querySelector('link[rel="icon"]') as HTMLLinkElement).href,
  );
  expect(icon).toBe(`${site.url}favicon.svg`);
  expect((await page.request.get(icon)).status()).toBe(200);

  await page.getByTestId('share').click();
  const link = await page.getByTestId('share-link').inputValue();
  const element = await page.getByTestId('share-element').inputValue();
  const iframe = await page.getByTestId('share-iframe').inputValue();
  expect(link.startsWith(`${site.url}?lang=en#curve=open&knots=`), link).toBe(true);
  expect(element).toContain(`src="${site.url}knotshift-embed.js"`);
  expect(iframe).toContain(`src="${site.url}embed.html?curve=open&amp;knots=`);
  await page.getByTestId('share-close').click();

  await (await tool(page, 'copy-link')).click();
  const copied = await page.evaluate(() => navigator.clipboard.readText());
  expect(copied.startsWith(`${site.url}#curve=open&knots=`), copied).toBe(true);

  // The element snippet, pasted into a page elsewhere on the site, loads its chunks from the folder.
  const pasted = await context.newPage();
  const pastedProblems = watch(pasted);
  await pasted.route(`${site.origin}/course/pasted.html`, (r) =>
    r.fulfill({
      contentType: 'text/html',
      body: `<!doctype html><html><head><meta charset="utf-8"><title>course</title></head><body>${element}</body></html>`,
    }),
  );
  await pasted.goto(`${site.origin}/course/pasted.html`);
  await expect(pasted.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await knotshift(pasted).waitForPart('table1'); // a lazy chunk, from the folder
  expect(pastedProblems).toEqual([]);
  // The built page has a Content-Security-Policy of its own (default-src 'self'), which nothing above broke.
  expect(await page.evaluate(() => (window as unknown as { csp?: string[] }).csp ?? [])).toEqual(
    [],
  );
  expect(
    await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content'),
  ).toMatch(/^default-src 'self'; /);
  expect(problems).toEqual([]);
  expect(site.missing).toEqual([]);
});

test('course.html and embed.html from a folder draw, with no 404', async ({ page }) => {
  const problems = watch(page);
  await page.goto(`${site.url}course.html`);
  await expect(page.locator('#demo-en').getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(page.locator('#demo-ja').getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(page.frameLocator('#demo-frame').getByTestId('curve-after')).toHaveAttribute(
    'd',
    /^M/,
  );
  await page.goto(`${site.url}embed.html?preset=fig2&panels=figure,table1`);
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await knotshift(page).waitForPart('table1');
  expect(problems).toEqual([]);
  expect(site.missing).toEqual([]);
});
