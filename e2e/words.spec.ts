import { expect, test } from '@playwright/test';
import { knotAt, screenOf, settle, tool } from './helpers.ts';

// issue 10, defects 4 and 7: what the page says follows what it shows, in a real browser.
test.beforeEach(async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.goto('/');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
});

test('mid-drag the caption says which knot is moving; on release, what the move did', async ({
  page,
}) => {
  const [x, y] = await screenOf(page, 3);
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x, y - 30, { steps: 6 });
  await settle(page);
  await expect(page.getByTestId('announce')).toHaveText(
    'Moving knot 3… let go to see what the move did.',
  );
  await page.mouse.up();
  await expect(page.getByTestId('announce')).toHaveText(/^Knot 3 moved \d+\.\d\d units/);
});

test('grabbing another knot says it kept the move, and Undo brings that move back', async ({
  page,
}) => {
  const before = await knotAt(page, 6);
  const [x, y] = await screenOf(page, 3);
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 10, y - 20, { steps: 4 });
  await page.mouse.up();
  await expect(page.getByTestId('status')).toHaveText(
    'Kept the move of knot 6 by (0, 14) as the new “before”; Undo brings it back.',
  );
  await page.getByTestId('undo').click();
  await expect(page.getByTestId('ghost')).toBeVisible();
  expect(await knotAt(page, 6)).toEqual([before[0], before[1]]);
  await expect(page.getByTestId('announce')).toHaveText(/^Knot 6 moved 14\.00 units/);
});

test('open → closed keeps the same knot selected and says what it kept', async ({ page }) => {
  const p4 = await knotAt(page, 4);
  await page.getByTestId('knot-4').focus(); // selects P_4 of the open curve
  await (await tool(page, 'curve-closed')).check();
  await expect(page.getByTestId('status')).toHaveText(
    'Kept the move of knot 6 by (0, 14) as the new “before”; Undo brings it back. Switched to a closed curve through the same knots.',
  );
  // The same physical knot is P_3 on the closed curve, and it is the selected one.
  expect(await knotAt(page, 3)).toEqual(p4);
  await expect(page.getByTestId('remove-knot')).toHaveAttribute('title', 'Removes knot P3.');
});

test('the knot count replaces “Removed knot 7.”; resampled knots make a short, exact link', async ({
  page,
}) => {
  await (await tool(page, 'commit')).click();
  await page.getByTestId('knot-7').focus();
  await (await tool(page, 'remove-knot')).click();
  await expect(page.getByTestId('status')).toHaveText('Removed knot 7.');
  for (const count of [5, 3, 2]) {
    await (await tool(page, 'count-knots')).fill(String(count));
    await (await tool(page, 'count-knots')).press('Enter');
    await expect(page.getByTestId('status')).toHaveText(`Resampled the curve with ${count} knots.`);
    const hash = decodeURIComponent(new URL(page.url()).hash);
    expect(hash).toMatch(/knots=/);
    expect(hash).not.toMatch(/\d\.\d*(0000|9999)\d/);
    // Exact: the link's numbers are the knots' own.
    const knots = hash
      .match(/knots=([^&]*)/)![1]!
      .split(';')
      .map((p) => p.split(',').map(Number));
    for (let j = 0; j < count; j++) expect(await knotAt(page, j + 1)).toEqual(knots[j]);
  }
});

test('Reset keeps “Fig. 2”; a #preset=fig2 link after another preset shows Fig. 2', async ({
  page,
}) => {
  const menu = page.getByTestId('preset');
  await page.getByTestId('reset').click();
  await expect(menu).toHaveValue('fig2');
  await menu.selectOption('circle');
  await expect(menu).toHaveValue('circle');
  await page.evaluate(() => {
    location.hash = 'preset=fig2';
  });
  await expect(page.getByTestId('knot-11')).toBeAttached();
  await expect(menu).toHaveValue('fig2');
});

test('a preset or a #preset= link refits the figure: Fig. 2 after a taller preset is as tall as a fresh Fig. 2', async ({
  page,
}) => {
  const height = () => page.getByTestId('figure').getAttribute('height');
  const fresh = await height();
  await page.getByTestId('preset').selectOption('circle');
  await page.evaluate(() => {
    location.hash = 'preset=fig2';
  });
  await expect(page.getByTestId('knot-11')).toBeAttached();
  expect(await height()).toBe(fresh);
  await page.getByTestId('preset').selectOption('circle');
  await page.getByTestId('preset').selectOption('fig2');
  expect(await height()).toBe(fresh);
});

// issue 10, words: what "knot" means, and why n is not the knot count, where a student reads them.
test('the page says once, under its title, what a knot is here — in English and in Japanese', async ({
  page,
}) => {
  const line = page.locator('#page-knot');
  await expect(line).toBeVisible();
  await expect(line).toHaveText(
    'A knot here is a point the curve passes through (the paper’s “knot point”), not a knot value of a knot vector.',
  );
  await expect(page.getByTestId('legend')).toContainText('knot: a point on the curve (drag me)');
  await page.getByTestId('lang-ja').click();
  await expect(page.locator('html')).toHaveAttribute('lang', 'ja');
  await expect(line).toHaveText(
    'ここでいう節点は、曲線が通る点（論文の「節点」）のことで、ノットベクトルのノット値ではありません。',
  );
  await expect(page.getByTestId('legend')).toContainText('節点：曲線が通る点');
});

test('beside “Knots 11” the toolbar says P₁ … P₁₁, n = 12, and Table 1 says why n differs', async ({
  page,
}) => {
  const note = page.getByTestId('count-note');
  await expect(page.getByTestId('count-knots')).toHaveValue('11');
  await expect(note).toHaveText('P₁ … P₁₁, n = 12');
  await expect(page.getByTestId('n-note')).toHaveText(
    'n = 12 is the paper’s: control points Q₀ … Q₁₂ (Q₀ = Q₁, Q₁₂ = Q₁₁ by the end conditions), n − 1 knots P₁ … P₁₁.',
  );
  // Table 1's rows are i = 0 … n.
  await expect(page.locator('tr[data-testid^="m-"]')).toHaveCount(13);
  // Computed from the figure shown, not written once: a closed curve, another count.
  await page.getByTestId('preset').selectOption('fig3');
  await expect(page.getByTestId('count-knots')).toHaveValue('12');
  await expect(note).toHaveText('P₀ … P₁₁, n = 11');
  await expect(page.getByTestId('n-note')).toHaveText(
    'n = 11 is the paper’s: control points Q₀ … Q₁₁, n + 1 knots P₀ … P₁₁.',
  );
  await (await tool(page, 'count-knots')).fill('5');
  await (await tool(page, 'count-knots')).press('Enter');
  await expect(note).toHaveText('P₀ … P₄, n = 4');
});

test('the Japanese page uses one comma style: 、 and 。, never ，． or a Latin comma after Japanese', async ({
  page,
}) => {
  await page.goto('/?lang=ja#preset=fig2');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await page.getByTestId('check-paper').check();
  // Every text a person can read, and every tooltip.
  const text = await page.evaluate(() =>
    [
      // biome-ignore lint/performance/useDomNodeTextContent: the text as rendered, what a person reads
      document.body.innerText,
      ...[...document.querySelectorAll('[title]')].map((e) => e.getAttribute('title')),
      ...[...document.querySelectorAll('[data-reason]')].map((e) => e.getAttribute('data-reason')),
      ...[...document.querySelectorAll('[aria-label]')].map((e) => e.getAttribute('aria-label')),
    ].join('\n'),
  );
  expect(text).toMatch(/[、。]/);
  const jp = '[\\u3040-\\u30ff\\u3400-\\u9fff\\uff01-\\uff5e]';
  const other = new RegExp(`.{0,12}(?:[，．]|${jp} ?,|, ?${jp}|, ?[nk]\\s*=).{0,12}`, 'g');
  expect(text.match(other) ?? []).toEqual([]);
  expect(text).not.toMatch(/ユニフォーム|3次式Bスプライン|三次/);
});
