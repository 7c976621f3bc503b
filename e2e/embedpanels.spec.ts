import { expect, type Page, test } from '@playwright/test';

// issue 10, defect 9: embed.html (served by the dev server from the sources) with few panels.
const open = async (page: Page, query: string) => {
  await page.setViewportSize({ width: 1280, height: 900 });
  await page.goto(`/embed.html?${query}`);
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
};

/** The toolbar controls a person can see (buttons, fields, menus), by test id. */
const visibleControls = (page: Page) =>
  page
    .locator('knot-shift-demo')
    .locator(':is(.ks-toolbar-box, .ks-figure-tools) :is(button, input, select)')
    .filter({ visible: true })
    .evaluateAll((els) => els.map((e) => e.getAttribute('data-testid') ?? e.textContent));

test('panels=figure,decay: the plot takes the tables’ column beside the figure, none left empty', async ({
  page,
}) => {
  await open(page, 'preset=fig2&panels=figure,decay');
  const host = (await page.locator('knot-shift-demo').boundingBox())!;
  const figure = (await page.getByTestId('figure').boundingBox())!;
  const decay = (await page.getByTestId('decay-plot').boundingBox())!;
  expect(decay.x).toBeGreaterThan(figure.x + figure.width - 1); // to the right of the figure
  expect(decay.y).toBeLessThan(figure.y + figure.height / 2); // beside it, not below
  expect(decay.x + decay.width).toBeGreaterThan(host.x + 0.9 * host.width); // to the right edge
});

test('panels=figure,decay,differences: both plots stacked beside the figure', async ({ page }) => {
  await open(page, 'preset=fig2&panels=figure,decay,differences');
  const figure = (await page.getByTestId('figure').boundingBox())!;
  const decay = (await page.getByTestId('decay-plot').boundingBox())!;
  const diff = (await page.getByTestId('differences-plot').boundingBox())!;
  expect(decay.x).toBeGreaterThan(figure.x + figure.width - 1);
  expect(diff.x).toBeCloseTo(decay.x, 0);
  expect(diff.y).toBeGreaterThan(decay.y + decay.height - 1);
});

test('panels=figure: the figure alone takes the whole width', async ({ page }) => {
  await open(page, 'preset=fig2&panels=figure');
  const host = (await page.locator('knot-shift-demo').boundingBox())!;
  expect((await page.getByTestId('figure').boundingBox())!.width).toBeGreaterThan(0.9 * host.width);
});

test('panels=figure,findings: the findings beside the figure, to the right edge, none left empty', async ({
  page,
}) => {
  await open(page, 'preset=fig2&panels=figure,findings');
  const host = (await page.locator('knot-shift-demo').boundingBox())!;
  const figure = (await page.getByTestId('figure').boundingBox())!;
  const slot = (await page.locator('knot-shift-demo').locator('.ks-findings-slot').boundingBox())!;
  // Beside the figure, which stays in view as they are read (issue 22), not under it.
  expect(slot.x).toBeGreaterThan(figure.x + figure.width - 1);
  expect(slot.y).toBeLessThan(figure.y + figure.height / 2);
  expect(slot.x + slot.width).toBeGreaterThan(host.x + 0.95 * host.width);
});

/** A minimal toolbar's controls, in order. */
const MINIMAL = ['reset', 'undo', 'redo', 'fit-view', 'show-arrows'];

for (const preset of ['fig2', 'fig3'])
  test(`panels=figure (${preset}): a minimal toolbar, toolbar=full every control, toolbar=none nothing`, async ({
    page,
  }) => {
    await open(page, `preset=${preset}&panels=figure`);
    expect(await visibleControls(page)).toEqual(MINIMAL);
    await open(page, `preset=${preset}&panels=figure&toolbar=full`);
    // The full toolbar's menus come in a chunk of their own, with the full toolbar only; the
    // figure's bar is the minimal toolbar's, and each menu opens with one click (issue 22).
    const demo = page.locator('knot-shift-demo');
    await expect(demo.getByTestId('export-csv')).toBeAttached();
    const row = ['preset', 'menu-edit', 'menu-export', 'show-arrows', 'compare'];
    const bar = MINIMAL.slice(0, 4);
    expect(await visibleControls(page)).toEqual([...row, ...bar]);
    await demo.getByTestId('menu-edit').click();
    const edits = (await visibleControls(page)).filter((id) => ![...row, ...bar].includes(id!));
    // Issue 27 added the Degree and Spacing menus (fig2's open curve also has its Ends menu).
    expect(edits).toContain('degree');
    expect(edits).toContain('spacing');
    expect(edits.length).toBe(preset === 'fig2' ? 13 : 10);
    await demo.getByTestId('menu-export').click();
    const files = (await visibleControls(page)).filter((id) => ![...row, ...bar].includes(id!));
    expect(files).toEqual(['export-svg', 'export-png', 'export-csv', 'export-json', 'import-json']);
    await open(page, `preset=${preset}&panels=figure&toolbar=none`);
    expect(await visibleControls(page)).toEqual([]);
    await open(page, `preset=${preset}&toolbar=minimal`);
    expect(await visibleControls(page)).toEqual(MINIMAL);
    await open(page, `preset=${preset}&toolbar=full&readonly`);
    expect(await visibleControls(page)).toEqual([]);
  });

test('the minimal toolbar works: Reset, then Undo brings the move back', async ({ page }) => {
  await open(page, 'preset=fig2&panels=figure');
  const knot = page.getByTestId('knot-6');
  const y0 = Number(await knot.getAttribute('data-y'));
  await page.getByTestId('reset').click();
  await expect(knot).toHaveAttribute('data-y', String(y0 - 14));
  await page.getByTestId('undo').click();
  await expect(knot).toHaveAttribute('data-y', String(y0));
});

test('a bad toolbar value says so and keeps the default', async ({ page }) => {
  await open(page, 'preset=fig2&panels=figure&toolbar=some');
  await expect(page.getByTestId('alert')).toHaveText(
    'toolbar must be one of none, minimal, full (got "some").',
  );
  expect(await visibleControls(page)).toEqual(MINIMAL);
});
