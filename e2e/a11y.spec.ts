import AxeBuilder from '@axe-core/playwright';
import { expect, test } from '@playwright/test';
import { PREVIEW_PORT } from '../playwright.config.ts';

for (const preset of ['fig2', 'fig3']) {
  for (const [name, width, height] of [
    ['desktop', 1280, 800],
    ['phone', 390, 844],
  ] as const) {
    test(`the teaching page (${preset}, ${name}) has no serious or critical accessibility violation`, async ({
      page,
    }) => {
      await page.setViewportSize({ width, height });
      await page.goto(`/#preset=${preset}`);
      await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
      // The parts below the figure draw in the tasks after it (issue 23): the whole page.
      await expect(page.locator('.ks-app:not([data-parts-drawn])')).toHaveCount(0);
      const results = await new AxeBuilder({ page }).analyze();
      const bad = results.violations.filter(
        (v) => v.impact === 'serious' || v.impact === 'critical',
      );
      expect(
        bad.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`),
      ).toEqual([]);
    });
  }
}

for (const path of [
  '/course.html',
  '/embed.html?preset=fig2&lang=ja&panels=figure,table1,findings',
]) {
  test(`the built ${path.split('?')[0]} has no serious or critical accessibility violation`, async ({
    page,
  }) => {
    await page.goto(`http://127.0.0.1:${PREVIEW_PORT}${path}`);
    await expect(page.getByTestId('curve-after').first()).toHaveAttribute('d', /^M/);
    await expect(page.locator('.ks-app:not([data-parts-drawn])')).toHaveCount(0);
    const results = await new AxeBuilder({ page }).analyze();
    const bad = results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
    expect(bad.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`)).toEqual(
      [],
    );
  });
}
