import { expect, test } from '@playwright/test';

// `npm start` serves the course page too (README): both elements and the sandboxed iframe must
// draw from the sources, with no error in the page or in the frame (issue 10, defect 9).
test('the dev server serves a working course page: both elements and the sandboxed iframe draw', async ({
  page,
}) => {
  const problems: string[] = [];
  page.on('console', (m) => m.type() === 'error' && problems.push(`console: ${m.text()}`));
  page.on('pageerror', (e) => problems.push(`error: ${e.message}`));
  await page.goto('/course.html');
  await expect(page.locator('#demo-en').getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(page.locator('#demo-ja').getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  const frame = page.frameLocator('#demo-frame');
  await expect(frame.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(frame.getByTestId('knot-6')).toHaveAttribute('data-x', /\d/);
  // The frame reports its height and the course page sizes the iframe from it.
  await expect
    .poll(async () => (await page.locator('#demo-frame').boundingBox())?.height ?? 0)
    .toBeGreaterThan(300);
  expect(problems).toEqual([]);
});

test('the dev server serves docs/ as the build writes it: the pages render from the Markdown, their elements draw', async ({
  page,
}) => {
  const problems: string[] = [];
  page.on('console', (m) => m.type() === 'error' && problems.push(`console: ${m.text()}`));
  page.on('pageerror', (e) => problems.push(`error: ${e.message}`));
  page.on('response', (r) => r.status() >= 400 && problems.push(`${r.status()}: ${r.url()}`));
  await page.goto('/docs/');
  await expect(page.locator('h1')).toHaveText('knotshift documentation');
  await expect(page.locator('knot-shift-demo').getByTestId('curve-before')).toHaveAttribute(
    'd',
    /^M/,
    { timeout: 15_000 },
  );
  await page
    .getByRole('navigation')
    .getByRole('link', { name: 'Embedding in a course page' })
    .click();
  await expect(page).toHaveURL(/\/docs\/embedding\.html$/);
  await expect(page.locator('knot-shift-demo').getByTestId('curve-before')).toHaveAttribute(
    'd',
    /^M/,
    { timeout: 15_000 },
  );
  // A cold dev server compiles the frame's sources on first request: more than the 5 s default.
  await expect(page.frameLocator('iframe').getByTestId('curve-before')).toHaveAttribute('d', /^M/, {
    timeout: 15_000,
  });
  expect(problems).toEqual([]);
});
