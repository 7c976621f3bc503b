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

  // The list starts collapsed (issue 22); print opens it.
  await expect(page.getByTestId('errata-more')).not.toHaveAttribute('open', /.*/);
  await page.emulateMedia({ media: 'print' });
  await expect(page.getByTestId('errata-more')).toHaveAttribute('open', '');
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

test('the errata start collapsed: the summary opens them, and a finding’s link to an erratum too', async ({
  page,
}) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  const more = page.getByTestId('errata-more');
  await more.scrollIntoViewIfNeeded();
  await expect(more).not.toHaveAttribute('open', /.*/);
  await expect(page.getByTestId('erratum-eq19-factor')).toBeHidden();
  const panel = (await page.getByTestId('errata-panel').boundingBox())!;
  expect(panel.height).toBeLessThan(400); // was 4,300 px on a phone
  await more.locator('summary').click();
  await expect(page.getByTestId('erratum-eq19-factor')).toBeVisible();
  await more.locator('summary').click();
  await expect(page.getByTestId('erratum-eq19-factor')).toBeHidden();
  // A finding names its erratum: the link opens the list there.
  const link = page.locator('.ks-erratum-link').first();
  await link.scrollIntoViewIfNeeded();
  await link.click();
  await expect(more).toHaveAttribute('open', '');
  await expect(page.locator('[id^="erratum-"]:focus')).toBeInViewport();
});
