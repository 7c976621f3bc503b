import { expect, type Page, test } from '@playwright/test';

// A formula too wide for its column scrolls sideways, and a scrollable region must be reachable
// by keyboard: those formulas (and only those) have a tab stop. The widths are read by a
// ResizeObserver after the page's layout, not by a layout forced in a frame of their own.

/**
 * Shown formulas whose tab stop is not what their width says, and how many are shown and
 * overflow. Off-screen parts are not laid out at all (content-visibility: auto), nor are the
 * collapsed errata: their formulas are looked at once they are shown.
 */
const wrong = async (page: Page) => {
  // The part scrolled to is laid out in a frame or two.
  await expect
    .poll(async () => (await shown(page)).formulas, { timeout: 10_000 })
    .toBeGreaterThan(0);
  return shown(page);
};
const shown = (page: Page) =>
  page.evaluate(() => {
    const all = [...document.querySelectorAll<HTMLElement>('.ks-math')].filter((el) =>
      el.checkVisibility({ contentVisibilityAuto: true }),
    );
    const wide = all.filter((el) => el.scrollWidth > el.clientWidth + 1);
    const bad = all.filter(
      (el) => wide.includes(el) !== (el.getAttribute('tabindex') === '0'),
    ).length;
    return { formulas: all.length, wide: wide.length, bad };
  });

/** Every step of the derivation, then the opened errata: each shown formula's tab stop is true. */
async function walk(page: Page): Promise<number> {
  const why = page.getByTestId('why');
  await why.scrollIntoViewIfNeeded();
  let wide = 0;
  for (let step = 1; ; step++) {
    await expect.poll(async () => (await wrong(page)).bad, { timeout: 10_000 }).toBe(0);
    wide += (await wrong(page)).wide;
    const next = page.getByTestId('why-next');
    if (!(await next.isEnabled())) break;
    await next.click();
    expect(step).toBeLessThan(20);
  }
  const more = page.getByTestId('errata-more');
  if ((await more.getAttribute('open')) === null) await more.locator('summary').click();
  await page.getByTestId('errata-panel').scrollIntoViewIfNeeded();
  await expect.poll(async () => (await wrong(page)).bad, { timeout: 10_000 }).toBe(0);
  return wide + (await wrong(page)).wide;
}

test('the formulas that overflow have a tab stop, on a phone and a desktop, and follow a resize', async ({
  page,
}) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('why')).toBeVisible();
  const phone = await walk(page);
  console.log(`390 px: ${phone} shown formulas overflow, over the steps and the errata`);
  // A phone's column is narrow enough that some formulas scroll.
  expect(phone).toBeGreaterThan(0);
  await page.setViewportSize({ width: 1280, height: 800 });
  // The column changed under every formula: the tab stops follow (walk checks each one shown).
  const desktop = await walk(page);
  console.log(`1280 px: ${desktop} shown formulas overflow, on the last step and the errata`);
});
