import { expect, test } from '@playwright/test';

// The URL hash holds the figure's state: a findings link to an erratum must not replace it.
test('a finding’s erratum link scrolls to the erratum and keeps the link and the figure', async ({
  page,
}) => {
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  const hash = await page.evaluate(() => location.hash);
  const link = page.getByTestId('finding-symmetry').locator('.ks-erratum-link');
  await link.click();
  const erratum = page.getByTestId('erratum-abstract-symmetry');
  await expect(erratum).toBeFocused();
  await expect(erratum).toBeInViewport();
  expect(await page.evaluate(() => location.hash)).toBe(hash);
  await expect(page.getByTestId('alert')).toHaveText('');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
});
