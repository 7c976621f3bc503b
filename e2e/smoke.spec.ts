import { expect, test } from '@playwright/test';

test('the start page draws the Fig. 2 example as an SVG', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/');
  const svg = page.getByTestId('figure');
  await expect(svg).toBeVisible();
  await expect(page.getByTestId('curve-before')).toHaveAttribute('d', /^M/);
  await expect(page.locator('[data-testid^="knot-"]')).toHaveCount(11);
  expect(errors).toEqual([]);
});
