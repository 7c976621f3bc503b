import { readFileSync } from 'node:fs';
import { expect, type Page, test } from '@playwright/test';
import { csvParse } from 'd3-dsv';
import { tool } from './helpers.ts';

// Issue 10: one column policy for Tables 1 and 2 — exact and measured for a student, the paper's
// columns (printed, from printed Table 1, formula) on "check the paper"; the CSV keeps them all.

/** The header cells a person sees in each table. */
const visibleHeads = (page: Page) =>
  page.evaluate(() =>
    [...document.querySelectorAll('.ks-table')].map((t) =>
      [...t.querySelectorAll('thead th')]
        .filter((th) => th.getBoundingClientRect().width > 0)
        .map((th) => th.textContent),
    ),
  );

/** How many of a row's cells are seen, per table. */
const visibleCells = (page: Page, testid: string) =>
  page
    .getByTestId(testid)
    .evaluate(
      (tr) => [...(tr as HTMLTableRowElement).cells].filter((c) => c.offsetWidth > 0).length,
    );

async function open(page: Page, url = '/#preset=fig2'): Promise<void> {
  await page.goto(url);
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
}

test.beforeEach(async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
});

test('a student sees exact and measured; “check the paper” adds printed and formula, and is remembered', async ({
  page,
}) => {
  await open(page);
  const toggle = page.getByTestId('check-paper');
  await expect(toggle).not.toBeChecked();
  expect(await visibleHeads(page)).toEqual([
    ['i', 'exact mᵢ', 'measured'],
    ['i', 'exact Dᵢ', 'measured'],
  ]);
  expect(await visibleCells(page, 'm-4')).toBe(3);
  await expect(page.getByTestId('table2-provenance')).toBeHidden();
  // The rows keep every hook whatever is shown.
  await expect(page.getByTestId('m-4')).toHaveAttribute('data-printed', '0.1244');

  await toggle.check();
  expect(await visibleHeads(page)).toEqual([
    ['i', 'exact mᵢ', 'printed', 'paper formula', 'measured'],
    ['i', 'exact Dᵢ', 'printed', 'from printed Table 1', 'paper formula', 'measured'],
  ]);
  expect(await visibleCells(page, 'D-4')).toBe(6);
  await expect(page.getByTestId('table2-provenance')).toBeVisible();

  // Remembered: a reload, and the other language, keep it on; off is remembered too.
  await page.reload();
  await expect(page.getByTestId('check-paper')).toBeChecked();
  expect((await visibleHeads(page))[0]).toHaveLength(5);
  await page.getByTestId('lang-ja').click();
  await expect(page.locator('html')).toHaveAttribute('lang', 'ja');
  await expect(page.getByTestId('check-paper')).toBeChecked();
  await page.getByTestId('check-paper').uncheck();
  await page.reload();
  await expect(page.getByTestId('check-paper')).not.toBeChecked();
  expect((await visibleHeads(page))[0]).toHaveLength(3);
});

test('Save tables keeps every column while the tables show two', async ({ page }) => {
  await open(page);
  await expect(page.getByTestId('check-paper')).not.toBeChecked();
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    (await tool(page, 'export-csv')).click(),
  ]);
  const rows = csvParse(readFileSync((await download.path())!, 'utf8'));
  expect(rows.columns).toEqual([
    'table',
    'i',
    'exact',
    'printed',
    'paper',
    'measured',
    'from_printed',
    'catmull_rom',
  ]);
  const m4 = rows.find((r) => r.table === 'm' && r.i === '4')!;
  expect(m4.printed).toBe('0.1244');
  expect(Number(m4.paper)).toBeCloseTo(0.124356, 6);
  const d4 = rows.find((r) => r.table === 'D' && r.i === '4')!;
  expect(Number(d4.from_printed)).toBeCloseTo(0.136792, 6);
  // Always written (the comparison need not be on): segment 4 is k − 2, Catmull–Rom's 2/27.
  expect(Number(d4.catmull_rom)).toBeCloseTo(2 / 27, 15);
});

for (const paper of [false, true]) {
  test(`at 390×844 in Japanese the table headers wrap inside their cells (check the paper ${paper ? 'on' : 'off'})`, async ({
    page,
  }) => {
    await page.setViewportSize({ width: 390, height: 844 });
    await open(page, '/?lang=ja#preset=fig2');
    // The tables are a part in a chunk of their own: they come after the figure.
    await expect(page.locator('.ks-table-box table')).toHaveCount(2);
    if (paper) await page.getByTestId('check-paper').check();
    const problems = await page.evaluate(() => {
      const out: string[] = [];
      for (const box of document.querySelectorAll<HTMLElement>('.ks-table-box')) {
        if (box.scrollWidth > box.clientWidth + 1)
          out.push(`table box ${box.scrollWidth} > ${box.clientWidth}`);
        const table = box.querySelector('table')!;
        if (table.getBoundingClientRect().right > document.documentElement.clientWidth + 1)
          out.push(`table right ${table.getBoundingClientRect().right}`);
        for (const th of table.querySelectorAll<HTMLElement>('thead th'))
          if (th.offsetWidth > 0 && th.scrollWidth > th.clientWidth + 1)
            out.push(`${th.textContent}: ${th.scrollWidth} > ${th.clientWidth}`);
      }
      return out;
    });
    expect(problems).toEqual([]);
    expect(
      await page.evaluate(
        () => document.documentElement.scrollWidth - document.documentElement.clientWidth,
      ),
    ).toBeLessThanOrEqual(0);
  });
}

test('at 820×1180 the switch takes a row of its own and the two tables stand side by side', async ({
  page,
}) => {
  await page.setViewportSize({ width: 820, height: 1180 });
  await open(page);
  const box = async (sel: string) => (await page.locator(sel).boundingBox())!;
  const section = await box('.ks-tables');
  const toggle = await box('.ks-check-paper-switch');
  const [t1, t2] = [await box('[part="table1"]'), await box('[part="table2"]')];
  expect(Math.abs(t1.x - section.x)).toBeLessThan(2);
  expect(t2.x).toBeGreaterThan(t1.x + t1.width - 1);
  expect(Math.abs(t1.y - t2.y)).toBeLessThan(2);
  expect(toggle.y + toggle.height).toBeLessThanOrEqual(t1.y);
});
