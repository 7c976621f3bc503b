import { expect, type Page, test } from '@playwright/test';
import { idle, mouseDrag, settle, tool } from './helpers.ts';

// What the teaching page keeps in this browser (issue 25, items 19 and 20; issue 23, item 4): a
// student's own figure is never replaced by an exercise's, a full storage keeps the last figure it
// held and says so once, and the write waits for an idle moment but is never lost.

const stored = (page: Page) =>
  page.evaluate(() => {
    const text = localStorage.getItem('knotshift:state');
    return text === null ? null : (JSON.parse(text) as { knots: number[][]; k: number | null });
  });

test('an #exercise= link never replaces the student’s own saved figure', async ({ page }) => {
  await page.goto('/#preset=fig3');
  await mouseDrag(page, 6, 13, 7);
  await settle(page);
  // The drag is in the link at once; storage is written when the page is next idle.
  await expect.poll(() => page.url(), { timeout: 15_000 }).toContain('k=6');
  await idle(page);
  await expect.poll(async () => (await stored(page))?.knots.length, { timeout: 15_000 }).toBe(12);
  const own = await stored(page);
  await page.goto('/?visit#exercise=basics');
  await expect(page.getByTestId('exercise-reveal')).toBeVisible();
  await settle(page);
  // The question's figure is on screen; storage still holds the student's, after any idle write.
  await page.evaluate(() => new Promise((r) => requestIdleCallback(r, { timeout: 2000 })));
  expect(await stored(page)).toEqual(own);
  // The next visit without a link brings back the student's figure, not question 1's.
  await page.goto('/?again');
  await expect(page.getByTestId('status')).toContainText('Your last figure, kept in this browser');
  expect(await page.locator('g.ks-knot').count()).toBe(12);
});

test('storage full: the last figure kept stays, and the page says once that this one is not kept', async ({
  page,
}) => {
  await page.goto('/#preset=fig3');
  await mouseDrag(page, 6, 13, 7);
  await settle(page);
  await expect.poll(async () => (await stored(page))?.k).toBe(6);
  const kept = await stored(page);
  // Fill the origin's storage to the last character.
  await page.evaluate(() => {
    let size = 1 << 20;
    let i = 0;
    while (size >= 1) {
      try {
        localStorage.setItem(`filler-${i++}`, 'x'.repeat(size));
      } catch {
        size >>= 1;
      }
    }
  });
  const idle = () =>
    page.evaluate(() => new Promise((r) => requestIdleCallback(r, { timeout: 2000 })));
  // A figure bigger than the one kept does not fit.
  await page.getByTestId('preset').selectOption('wave-1000');
  await expect(page.getByTestId('status')).toContainText('storage is full');
  // Said once: the next edit, which does not fit either, says only its own sentence.
  await (await tool(page, 'end')).selectOption('not-a-knot');
  await settle(page);
  await idle();
  await expect(page.getByTestId('status')).not.toContainText('storage is full');
  expect(await stored(page)).toEqual(kept);
  // The next visit opens the figure that was kept.
  await page.goto('/?again');
  await expect(page.getByTestId('status')).toContainText('Your last figure, kept in this browser');
  await expect(page.locator('g.ks-knot')).toHaveCount(12);
});

test('a change is written when the page is idle, and a reload right after a drag keeps it', async ({
  page,
}) => {
  await page.goto('/#preset=fig2');
  await mouseDrag(page, 3, 20, -15);
  await settle(page);
  // No wait: the reload's pagehide writes what is still waiting.
  const link = new URL(page.url()).hash;
  expect(link).toContain('k=3');
  await page.goto('/?reloaded');
  await expect(page.getByTestId('status')).toContainText('Your last figure, kept in this browser');
  expect(new URL(page.url()).hash).toBe(link);
});
