import AxeBuilder from '@axe-core/playwright';
import { expect, type Page, test } from '@playwright/test';
import { influenceCellColour } from '../src/parts/influence/influenceScale.ts';
import { shiftMultipliers } from '../src/spline/index.ts';
import { phonePage } from './helpers.ts';

/** The influence map's cell (k, i): its data-value as a number. */
async function cell(page: Page, k: number, i: number): Promise<number> {
  return Number(await page.getByTestId(`influence-${k}-${i}`).getAttribute('data-value'));
}

/** The knot the figure has selected (its ks-selected class), by its hook knot-{k}. */
async function figureSelected(page: Page): Promise<number[]> {
  return page.evaluate(() =>
    [...document.querySelectorAll('g.ks-knot.ks-selected[data-testid^="knot-"]')].map((e) =>
      Number(e.getAttribute('data-testid')!.slice(5)),
    ),
  );
}

test.describe('the influence matrix', () => {
  test('Fig. 2 opens with every cell: the exact m_i, Table 1’s row 6, the moved row marked', async ({
    page,
  }) => {
    await page.goto('/#preset=fig2');
    const map = page.getByTestId('influence-map');
    await expect(map).toBeVisible();
    await expect(page.locator('[data-testid^="influence-"][data-value]')).toHaveCount(11 * 13);
    // Row 6 is Table 1's exact column, hook for hook.
    for (let i = 0; i <= 12; i++) {
      const exact = Number(await page.getByTestId(`m-${i}`).getAttribute('data-exact'));
      expect(await cell(page, 6, i), `m_${i}`).toBe(exact);
    }
    // Every other row against the library's exact multipliers (a computed oracle).
    for (const k of [1, 2, 11]) {
      const m = shiftMultipliers(12, k, 'open');
      for (let i = 0; i <= 12; i++) expect(await cell(page, k, i)).toBe(m[i]);
    }
    await expect(page.locator('g.ks-influence-row[data-k="6"]')).toHaveAttribute(
      'aria-selected',
      'true',
    );
    await expect(page.locator('.ks-influence-moved')).toBeVisible();
    await expect(page.getByTestId('influence-caption')).toContainText(
      'None of the 143 cells is zero',
    );
    await expect(page.getByTestId('influence-caption')).toContainText('P₁ moves its Q₁ by 1.268');
    await expect(page.getByTestId('influence-live')).toContainText('m₆ = 1.732');
  });

  test('a click on a row and the arrow keys on the focused map select that knot in the figure', async ({
    page,
  }) => {
    await page.goto('/#preset=fig2');
    await expect(page.getByTestId('influence-map')).toBeVisible();
    expect(await figureSelected(page)).toEqual([6]);
    await page.getByTestId('influence-3-8').click();
    await expect.poll(() => figureSelected(page)).toEqual([3]);
    await expect(page.locator('g.ks-influence-row[data-k="3"]')).toHaveAttribute(
      'aria-selected',
      'true',
    );
    await expect(page.getByTestId('influence-live')).toContainText('Row P₃');
    const map = page.getByTestId('influence-map');
    await map.focus();
    await page.keyboard.press('ArrowDown');
    await expect.poll(() => figureSelected(page)).toEqual([4]);
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('ArrowUp');
    await expect.poll(() => figureSelected(page)).toEqual([2]);
    await page.keyboard.press('End');
    await expect.poll(() => figureSelected(page)).toEqual([11]);
    await page.keyboard.press('Home');
    await expect.poll(() => figureSelected(page)).toEqual([1]);
    await expect(page.getByTestId('influence-live')).toContainText('Row P₁: m₀ = 1.268');
    // The keys stayed on the map (focus visible there) and moved no knot: the move is still k = 6.
    await expect(map).toBeFocused();
    await expect(page.locator('g.ks-knot.ks-moved')).toHaveAttribute('data-testid', 'knot-6');
    // The moved knot's row keeps its own mark.
    await expect(page.locator('g.ks-influence-row[data-k="6"]')).toHaveClass(/ks-moved/);
  });

  test('a tap on a row selects it on a phone; the map scrolls in its own box, the page does not', async ({
    browser,
  }) => {
    const { context, page } = await phonePage(browser);
    await page.goto('/#preset=fig2');
    const target = page.getByTestId('influence-9-9');
    await target.scrollIntoViewIfNeeded();
    await target.tap();
    await expect.poll(() => figureSelected(page)).toEqual([9]);
    const overflow = await page.evaluate(
      () => document.documentElement.scrollWidth - document.documentElement.clientWidth,
    );
    expect(overflow).toBeLessThanOrEqual(0);
    // Readable: cells a finger's 24 px on a phone, labels no smaller than at 60 knots on a desktop.
    const box = (await target.boundingBox())!;
    expect(box.width).toBeGreaterThanOrEqual(24);
    expect(box.height).toBeGreaterThanOrEqual(24);
    // The tap reads the cell under the map.
    await expect(page.getByTestId('cell-readout')).toHaveAttribute('data-k', '9');
    await expect(page.getByTestId('cell-readout')).toHaveAttribute('data-i', '9');
    // Wider than its box, the map scrolls inside a visible border, not the page.
    const frame = await page.locator('.ks-influence-box').evaluate((e) => {
      const s = getComputedStyle(e);
      return {
        border: s.borderTopWidth,
        overflow: s.overflowX,
        scroll: e.scrollWidth - e.clientWidth,
      };
    });
    expect(frame.border).toBe('1px');
    expect(frame.overflow).toBe('auto');
    expect(frame.scroll).toBeGreaterThanOrEqual(0);
    const label = await page
      .locator('.ks-influence-axis text')
      .first()
      .evaluate((e) => Number.parseFloat(getComputedStyle(e).fontSize));
    expect(label).toBeGreaterThanOrEqual(11);
    await context.close();
  });

  test('reads a cell’s value: pointed at with the mouse, and by ← → on the focused map', async ({
    page,
  }) => {
    await page.goto('/#preset=fig2');
    await expect(page.getByTestId('influence-map')).toBeVisible();
    const readout = page.getByTestId('cell-readout');
    await expect(readout).toHaveText('Cell P₆, Q₆: m₆ = 1.732, so ΔQ₆ = 1.732 ΔP₆.');
    await page.getByTestId('influence-4-7').hover();
    const m = shiftMultipliers(12, 4, 'open');
    await expect(readout).toHaveAttribute('data-value', String(m[7]));
    await expect(readout).toContainText('Cell P₄, Q₇: m₇ = ');
    // Pointing reads, it does not select: the figure still has knot 6.
    expect(await figureSelected(page)).toEqual([6]);
    await page.mouse.move(0, 0);
    await expect(readout).toHaveAttribute('data-k', '6');
    const map = page.getByTestId('influence-map');
    await map.focus();
    await page.keyboard.press('ArrowRight');
    await expect(readout).toHaveText('Cell P₆, Q₇: m₇ = −0.4641, so ΔQ₇ = −0.4641 ΔP₆.');
    await page.keyboard.press('ArrowDown');
    await expect.poll(() => figureSelected(page)).toEqual([7]);
    await expect(readout).toHaveAttribute('data-i', '7');
    // The row's plot follows: |m_i| of row P₇ on a log axis.
    await expect(page.getByTestId('influence-profile')).toHaveAttribute('data-k', '7');
    await expect(page.getByTestId('profile-7')).toHaveAttribute(
      'data-value',
      String(shiftMultipliers(12, 7, 'open')[7]),
    );
  });

  test('the 1000-knot preset shows the 60 × 60 window around k and says which', async ({
    page,
  }) => {
    await page.goto('/#preset=wave-1000');
    await expect(page.locator('[data-testid^="influence-"][data-value]')).toHaveCount(3600);
    await expect(page.getByTestId('influence-window')).toContainText('P₄₇₀ … P₅₂₉');
    const m = shiftMultipliers(1001, 500, 'open');
    for (const i of [470, 499, 500, 501, 529]) expect(await cell(page, 500, i)).toBe(m[i]);
    await expect(page.getByTestId('influence-469-470')).toHaveCount(0);
    // End on the focused map: the window follows the selected knot to the curve's end.
    await page.getByTestId('influence-map').focus();
    await page.keyboard.press('End');
    await expect(page.getByTestId('influence-window')).toContainText('P₉₄₁ … P₁₀₀₀');
    await expect(page.getByTestId('influence-1000-1001')).toHaveAttribute(
      'data-value',
      String(shiftMultipliers(1001, 1000, 'open')[1001]),
    );
  });

  test('switching the end condition redraws the matrix with its multipliers', async ({ page }) => {
    await page.goto('/#preset=fig2&end=natural');
    await expect(page.getByTestId('influence-map')).toBeVisible();
    const m = shiftMultipliers(12, 1, 'open', undefined, 'natural');
    for (let i = 0; i <= 12; i++) expect(await cell(page, 1, i)).toBe(m[i]);
    await expect(page.getByTestId('influence-caption')).toContainText('P₁ moves its Q₁ by 1,');
    // The colour scale reaches the largest |m| (natural: m₀ = 2.27 on row P₁), named in its legend.
    await expect(page.getByTestId('influence-legend')).toHaveAttribute(
      'aria-label',
      /… 2\.27, its largest here\)$/,
    );
    // Not-a-knot: m₀ = −5.43 on row P₂ is the darkest red (RdBu at 0), the legend says 5.43.
    await page.goto('/#preset=fig2&end=not-a-knot');
    expect(await cell(page, 2, 0)).toBeCloseTo(-5.4291, 4);
    // The deepest red: m₀ is the top of the scale (influenceCellColour(−top, top)).
    await expect(page.getByTestId('influence-2-0')).toHaveAttribute(
      'fill',
      influenceCellColour(-1, 1),
    );
    await expect(page.getByTestId('influence-legend')).toHaveAttribute(
      'aria-label',
      /… 5\.43, its largest here\)$/,
    );
  });

  for (const [name, width, height] of [
    ['desktop', 1280, 800],
    ['phone', 390, 844],
  ] as const)
    test(`has no serious or critical accessibility violation (${name})`, async ({ page }) => {
      await page.setViewportSize({ width, height });
      await page.goto('/#preset=fig2');
      await expect(page.getByTestId('influence-map')).toBeVisible();
      await page.getByTestId('influence-map').focus();
      const results = await new AxeBuilder({ page }).include('.ks-teach-influence').analyze();
      const bad = results.violations.filter(
        (v) => v.impact === 'serious' || v.impact === 'critical',
      );
      expect(
        bad.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`),
      ).toEqual([]);
    });
});
