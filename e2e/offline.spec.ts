import { readFileSync } from 'node:fs';
import { expect, type Page, test } from '@playwright/test';
import { knotshift } from '../src/testing/index.ts';
import { type StaticSite, serveStatic } from './staticServer.ts';

// Offline after one visit, and installable (issue 28, item 3): dist/ served from a folder, the
// teaching page visited once, then the browser set offline: the teaching page reloads and the
// course page and the iframe page open, from the service worker's precache (scripts/sw.ts). A new
// sw.js served later is offered with a Reload. npm test builds dist/ first.
test.use({ serviceWorkers: 'allow' });
// A first visit downloads the whole site (about 1.4 MB) into the cache.
test.describe.configure({ timeout: 90_000 });
let site: StaticSite;

test.beforeAll(async () => {
  site = await serveStatic('dist', '/some/folder/');
});
test.afterAll(() => site.close());

/** The teaching page once, until its service worker is active and controls it. */
async function visitOnce(page: Page): Promise<void> {
  await page.goto(`${site.url}#preset=fig2`);
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await page.waitForFunction(() => navigator.serviceWorker.controller !== null, null, {
    timeout: 20_000,
  });
}

test('after one visit the teaching page, the course page and embed.html work offline; the page is installable', async ({
  page,
  context,
}) => {
  await visitOnce(page);
  // Chromium's own verdict on the manifest, its icons and the service worker (a test browser's
  // context is incognito, which it reports too: that one is the browser's, not the page's).
  const installErrors = async (p: Page) => {
    const cdp = await context.newCDPSession(p);
    const { installabilityErrors } = await cdp.send('Page.getInstallabilityErrors');
    return installabilityErrors.map((e) => e.errorId).filter((id) => id !== 'in-incognito');
  };
  expect(await installErrors(page)).toEqual([]);
  const { url: manifestUrl } = await (await context.newCDPSession(page)).send(
    'Page.getAppManifest',
  );
  expect(manifestUrl).toBe(`${site.url}manifest.webmanifest`);
  // The check does look: course.html, which links no manifest, is not installable.
  const course = await context.newPage();
  await course.goto(`${site.url}course.html`);
  expect(await installErrors(course)).not.toEqual([]);
  await course.close();

  const served = site.missing.length;
  await context.setOffline(true);
  await page.reload();
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await knotshift(page).waitForPart('errata');
  await knotshift(page).dragKnot(6, 2, 0);
  await expect(page.getByTestId('ghost')).toBeVisible();

  await page.goto(`${site.url}course.html`);
  const en = knotshift(page, '#demo-en');
  await en.waitForPart('table1'); // the element's lazy chunks, from the precache
  await knotshift(page, '#demo-ja').waitForPart('findings'); // and Japanese
  // (Its sandboxed iframe is not: Chromium lets no service worker answer a frame sandboxed without
  // allow-same-origin, so that frame needs the network; embed.html opened as a page works.)
  await page.goto(`${site.url}embed.html?preset=fig3&panels=figure,table1`);
  await knotshift(page).waitForPart('table1');
  expect(site.missing.length).toBe(served);
});

test('a new build: the page offers Reload in its language, and Reload takes the new service worker', async ({
  page,
}) => {
  await visitOnce(page);
  await expect(page.getByTestId('update')).toHaveCount(0);
  // The host now serves another build's sw.js (one more byte is a new worker to the browser).
  site.pages[`${new URL(site.url).pathname}sw.js`] =
    `${readFileSync('dist/sw.js', 'utf8')}\n// another build\n`;
  await page.getByTestId('lang-ja').click();
  await page.evaluate(async () => (await navigator.serviceWorker.getRegistration())!.update());
  const bar = page.getByTestId('update');
  await expect(bar).toContainText('このページの新しい版があります。');
  await page.getByTestId('lang-en').click();
  await expect(bar).toContainText('A new version of this page is ready.');
  await page.evaluate(() => {
    (window as unknown as { before: boolean }).before = true;
  });
  const reloaded = page.waitForEvent('load');
  await page.getByTestId('update-reload').click();
  await reloaded;
  expect(await page.evaluate(() => (window as unknown as { before?: boolean }).before)).toBe(
    undefined,
  );
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(page.getByTestId('update')).toHaveCount(0);
  const waiting = await page.evaluate(
    async () => (await navigator.serviceWorker.getRegistration())!.waiting,
  );
  expect(waiting).toBeNull();
  delete site.pages[`${new URL(site.url).pathname}sw.js`];
});
