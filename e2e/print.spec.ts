import { expect, test } from '@playwright/test';

// issue 10, defect 8: a print that starts before the errata panel was ever scrolled into view (a
// headless PDF, print emulation) shows every check's result, and no on-screen control.
test('print before the errata were scrolled into view: every check done, no language switch', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.goto('/');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  const checks = page.locator('.ks-erratum-check');
  // Far below the fold: not run yet on screen.
  await expect(checks.first()).toHaveText('Checking against the exact solve…');
  await expect(page.getByTestId('lang-en')).toBeVisible();

  await page.emulateMedia({ media: 'print' });
  const count = await checks.count();
  expect(count).toBeGreaterThan(5);
  for (let i = 0; i < count; i++) await expect(checks.nth(i)).not.toHaveText(/Checking/);
  for (const li of await page.locator('[data-testid^="erratum-"]').all())
    await expect(li).toHaveAttribute('data-printed-error', /\d/);
  await expect(page.locator('.lang-switch')).toBeHidden();
  await expect(page.getByTestId('lang-ja')).toBeHidden();
  const pdf = await page.pdf({ format: 'A4' });
  expect(pdf.subarray(0, 5).toString()).toBe('%PDF-');
});
