import { expect, type Page, test } from '@playwright/test';
import { mouseDrag, settle } from './helpers.ts';

// Issue 22 §2: a first screen that teaches. At 1024×768 the whole figure and one line that says
// what to do are on the first screen, in both languages; what a student uses while looking
// (Reset, Undo, Redo, Fit view, the magnifier) sits in a bar on the figure; the teacher's
// controls (the curve and its edits, the files) are each one click away in a menu.

const box = (page: Page, sel: string) =>
  page
    .locator(sel)
    .first()
    .evaluate((e) => {
      const r = e.getBoundingClientRect();
      return { top: r.top, bottom: r.bottom, left: r.left, right: r.right };
    });

for (const [lang, words] of [
  ['en', 'Drag the orange knot P₆ (or any other): every control point moves.'],
  ['ja', 'オレンジの節点 P₆（ほかのどれでも）をドラッグすると、すべての制御点が動きます。'],
] as const)
  test(`1024×768 ${lang}: the whole figure and the one line that says what to do are on the first screen`, async ({
    page,
  }) => {
    await page.setViewportSize({ width: 1024, height: 768 });
    await page.goto(`/?lang=${lang}#preset=fig2`);
    await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
    // The full toolbar's menus arrive in a chunk: the first screen is judged once they have.
    await expect(page.getByTestId('menu-edit')).toBeVisible();
    const line = page.getByTestId('instruction');
    await expect(line).toHaveText(words);
    const figure = await box(page, '[data-testid="figure"]');
    const hint = await box(page, '[data-testid="instruction"]');
    expect(figure.top).toBeGreaterThanOrEqual(0);
    expect(figure.bottom, 'the figure’s bottom').toBeLessThanOrEqual(768);
    // One line, above the figure.
    const lineHeight = await line.evaluate(
      (e) => Number.parseFloat(getComputedStyle(e).lineHeight) || 20,
    );
    expect(hint.bottom - hint.top).toBeLessThan(lineHeight * 1.6);
    expect(hint.bottom).toBeLessThanOrEqual(figure.top);
    // The student's controls on the figure's bar, between the line and the figure.
    for (const id of ['reset', 'undo', 'redo', 'fit-view', 'magnify']) {
      const b = await box(page, `.ks-figure-bar [data-testid="${id}"]`);
      expect(b.top, id).toBeGreaterThanOrEqual(hint.bottom);
      expect(b.bottom, id).toBeLessThanOrEqual(figure.top + 1);
    }
    // The authoring tools are not on the first screen until asked for.
    for (const id of ['add-start', 'count-knots', 'export-png', 'export-caption'])
      await expect(page.getByTestId(id), id).toBeHidden();
  });

test('the line says which knot is orange, and what a drag moves', async ({ page }) => {
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  const line = page.getByTestId('instruction');
  await expect(line).toContainText('the orange knot P₆');
  await mouseDrag(page, 3, 0, -30);
  await settle(page);
  await expect(line).toContainText('the orange knot P₃');
  await page.getByTestId('menu-edit').click();
  await page.getByTestId('mode-control').check();
  await expect(line).toContainText('control point');
  await expect(line).toContainText('only the segments near it change');
});

test('each menu opens with one click, one at a time; Escape closes it and gives the focus back', async ({
  page,
}) => {
  await page.goto('/#preset=fig2');
  const edit = page.getByTestId('menu-edit');
  const files = page.getByTestId('menu-export');
  await expect(edit).toHaveAttribute('aria-expanded', 'false');
  await expect(page.getByTestId('add-knot')).toBeHidden();
  await edit.click();
  await expect(edit).toHaveAttribute('aria-expanded', 'true');
  for (const id of ['curve-closed', 'end', 'mode-control', 'count-knots', 'add-knot', 'commit'])
    await expect(page.getByTestId(id), id).toBeVisible();
  // The panel is in the flow under the row: nothing it shows covers the figure.
  const panel = await box(page, '.ks-menu-edit');
  const figure = await box(page, '[data-testid="figure"]');
  expect(panel.bottom).toBeLessThanOrEqual(figure.top);
  await files.click();
  await expect(files).toHaveAttribute('aria-expanded', 'true');
  await expect(edit).toHaveAttribute('aria-expanded', 'false');
  await expect(page.getByTestId('add-knot')).toBeHidden();
  for (const id of ['export-caption', 'export-svg', 'export-png', 'export-csv', 'import-json'])
    await expect(page.getByTestId(id), id).toBeVisible();
  await page.getByTestId('export-caption').focus();
  await page.keyboard.press('Escape');
  await expect(files).toHaveAttribute('aria-expanded', 'false');
  await expect(page.getByTestId('export-svg')).toBeHidden();
  await expect(files).toBeFocused();
  // The keyboard opens it too, and Tab goes on into it.
  await page.keyboard.press('Enter');
  await expect(files).toHaveAttribute('aria-expanded', 'true');
  // A second click closes it.
  await files.click();
  await expect(page.getByTestId('export-svg')).toBeHidden();
});

test('390×844: Reset, Undo and Fit view are on the figure, not under the page', async ({
  browser,
}) => {
  const page = await browser.newPage({ viewport: { width: 390, height: 844 }, hasTouch: true });
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  const figure = await box(page, '[data-testid="figure"]');
  for (const id of ['reset', 'undo', 'fit-view']) {
    const b = await box(page, `[data-testid="${id}"]`);
    expect(b.bottom, id).toBeLessThanOrEqual(figure.top + 1);
    expect(figure.top - b.bottom, id).toBeLessThan(80);
  }
  await expect(page.getByTestId('instruction')).toBeInViewport();
  // A tap on Reset (not a drag) takes the move back.
  await page.getByTestId('reset').tap();
  await expect(page.getByTestId('undo')).toBeEnabled();
  await page.close();
});

test('a figure-only element: the bar on the figure is its whole toolbar', async ({ page }) => {
  await page.goto('/embed.html?preset=fig2&panels=figure');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(page.getByTestId('instruction')).toContainText('P₆');
  const ids = await page
    .locator('.ks-figure-bar :is(button, input)')
    .evaluateAll((els) => els.map((e) => e.getAttribute('data-testid')));
  expect(ids).toEqual(['reset', 'undo', 'redo', 'fit-view', 'show-arrows']);
  await expect(page.getByTestId('menu-edit')).toHaveCount(0);
});

test('while an exercise’s question is open the line does not ask for a drag; it comes back after', async ({
  page,
}) => {
  await page.goto('/#preset=fig2&exercise=basics');
  await expect(page.getByTestId('toolbar-locked')).toBeVisible();
  await expect(page.getByTestId('instruction')).toBeHidden();
  await page.getByRole('button', { name: 'Leave exercises' }).click();
  await expect(page.getByTestId('toolbar-locked')).toBeHidden();
  await expect(page.getByTestId('instruction')).toBeVisible();
});
