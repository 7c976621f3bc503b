// A long link is handed over to a short navigation (src/app/longLink.ts): Chromium copies the URL
// a document was navigated to in every raster task, so a 1.7 MB link cost 1.3 ms a task, three a
// drag frame. The document's own URL is short; the address bar shows the whole link again.
import { expect, test } from '@playwright/test';
import { HANDOVER_OVER, HANDOVER_PARAM } from '../src/app/longLink.ts';

/** A link of `count` knots on a wave at four decimals (about 16 characters a knot). */
function waveLink(count: number): string {
  const pts: string[] = [];
  for (let j = 0; j < count; j++) {
    const x = (100 * j) / (count - 1);
    pts.push(`${x.toFixed(4)},${(50 + 18 * Math.sin(x / 8)).toFixed(4)}`);
  }
  return `curve=open&knots=${pts.join(';')}&k=${count >> 1}`;
}

/** The URL the document was navigated to (what the compositor copies), and what is stored. */
const documentUrl = (page: import('@playwright/test').Page) =>
  page.evaluate(() => ({
    navigated: (performance.getEntriesByType('navigation')[0] as PerformanceNavigationTiming).name,
    stored: Object.keys(sessionStorage).filter((k) => k.startsWith('knotshift:link:')),
  }));

test('a link over 64 KiB opens through a short navigation; the address bar shows the whole link, a reload keeps it', async ({
  page,
}) => {
  test.setTimeout(60_000);
  const link = waveLink(5_000);
  expect(link.length).toBeGreaterThan(HANDOVER_OVER);
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(`/?lang=en#${link}`);
  await expect(page.getByTestId('count-knots')).toHaveValue('5000', { timeout: 30_000 });
  await expect(page.getByTestId('knot-2500')).toBeAttached();
  const doc = await documentUrl(page);
  expect(doc.navigated.length).toBeLessThan(200);
  expect(doc.navigated).toContain(`${HANDOVER_PARAM}=`);
  expect(doc.navigated).toContain('lang=en'); // the query's other keys go along
  expect(doc.stored).toEqual([]); // taken out of session storage once read
  // The address bar: the link as it was opened, without the handover's key.
  expect(page.url()).toBe(new URL(`/?lang=en#${link}`, page.url()).href);

  await page.reload();
  await expect(page.getByTestId('count-knots')).toHaveValue('5000', { timeout: 30_000 });
  expect(page.url()).toBe(new URL(`/?lang=en#${link}`, page.url()).href);
  expect((await documentUrl(page)).navigated.length).toBeLessThan(200);
  expect(errors).toEqual([]);
});

test('a short link is not handed over; a handover key with nothing stored opens the page as without a link', async ({
  page,
}) => {
  const link = waveLink(100);
  expect(link.length).toBeLessThan(HANDOVER_OVER);
  await page.goto(`/#${link}`);
  await expect(page.getByTestId('count-knots')).toHaveValue('100');
  expect((await documentUrl(page)).navigated).toContain('#curve=open');

  // The short address copied into another tab (its session storage does not have the link).
  await page.goto(`/?${HANDOVER_PARAM}=nothing`);
  await expect(page.getByTestId('knot-6')).toBeVisible(); // Fig. 2 (or what was saved: Fig. 2 here)
  expect(new URL(page.url()).searchParams.has(HANDOVER_PARAM)).toBe(false);
});
