import { expect, type Locator, type Page, test } from '@playwright/test';
import type { PlainState } from '../src/formats/plainState.ts';
import { knotshift } from '../src/testing/index.ts';

// The notebook scripts/notebook.ts writes: 0 shows `w = KnotShift(preset="fig2")`, 1 prints the
// kernel's k and d as JSON, 2 assigns w.state with d = [-12, 20], 3 shows w again (a second view).
const URL = process.env.JUPYTER_URL;
const TOKEN = process.env.JUPYTER_TOKEN;
const SET_D: [number, number] = [-12, 20];

/** Runs cell i (as a person would: click into it, Shift+Enter) and returns its output area. */
async function runCell(page: Page, i: number): Promise<Locator> {
  const cell = page.locator('.jp-Notebook .jp-Cell').nth(i);
  await cell.locator('.cm-content').click();
  await page.keyboard.press('Shift+Enter');
  return cell.locator('.jp-OutputArea');
}

/** The k and d the kernel prints (cell 1), once its output is the new one. */
async function kernelMove(page: Page, before: string): Promise<{ k: number; d: [number, number] }> {
  const out = await runCell(page, 1);
  await expect(out).toContainText('kernel:');
  await expect(out).not.toHaveText(before);
  const text = (await out.innerText()).trim();
  return JSON.parse(text.slice(text.indexOf('{')));
}

/** The state of the i-th widget on the page, as its element tells it. */
const elementState = (page: Page, i = 0): Promise<PlainState> =>
  page
    .locator('knot-shift-demo')
    .nth(i)
    .evaluate((el) => (el as HTMLElement & { state: PlainState }).state);

test('a notebook cell shows the widget; a drag reaches the kernel; a kernel-side set redraws', async ({
  page,
}) => {
  test.skip(!URL || !TOKEN, 'run by scripts/notebook.ts (npm run test:notebook)');
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => {
    if (m.type() === 'error' && /knotshift|anywidget/i.test(m.text())) errors.push(m.text());
  });
  await page.goto(`${URL}/lab/tree/widget.ipynb?token=${TOKEN}`);
  await expect(page.locator('.jp-Notebook .jp-Cell')).toHaveCount(4);
  // A cell run before the kernel is up is not run at all.
  await expect(page.locator('#jp-main-statusbar')).toContainText('Idle');

  // The widget, drawn in the output of the cell that made it.
  await runCell(page, 0);
  const ks = knotshift(page);
  await expect(ks.knot(6)).toBeVisible();
  const box = (await page.locator('knot-shift-demo').boundingBox())!;
  expect(box.width).toBeGreaterThan(600);
  expect(box.height).toBeGreaterThan(300);
  await page.screenshot({ path: 'test-results/notebook/widget.png' });

  // The kernel learned the drawn state (Fig. 2: knot 6 moved by (0, 14)).
  const first = await kernelMove(page, '');
  expect(first).toEqual({ k: 6, d: [0, 14] });

  // A drag of knot 6 in the page changes w.state in the kernel, to what the element shows.
  await ks.dragKnot(6, 10, -8);
  const dragged = await elementState(page);
  expect(dragged.d).not.toEqual([0, 14]);
  const out1 = await page
    .locator('.jp-Notebook .jp-Cell')
    .nth(1)
    .locator('.jp-OutputArea')
    .innerText();
  const second = await kernelMove(page, out1);
  expect(second).toEqual({ k: dragged.k, d: dragged.d });

  // A kernel-side assignment moves the knot on the page: knot 6 at its place before the move + d.
  const out2 = await runCell(page, 2);
  await expect(out2).toContainText('set');
  const j = 6 - 1; // an open curve's knots start at P_1
  const want = [dragged.knots[j]![0] + SET_D[0], dragged.knots[j]![1] + SET_D[1]];
  await expect
    .poll(async () => (await ks.knotAt(6)).map((v) => Math.round(v * 1e6) / 1e6))
    .toEqual(want.map((v) => Math.round(v * 1e6) / 1e6));
  expect((await elementState(page)).d).toEqual(SET_D);
  await ks.knot(6).scrollIntoViewIfNeeded();
  await page.screenshot({ path: 'test-results/notebook/set.png' });
  // The errata's two-digit numbers inside the output area, which clips what overflows it.
  await page.getByText('App. 2, back substitution').scrollIntoViewIfNeeded();
  await page.screenshot({ path: 'test-results/notebook/errata.png' });

  // A second view of the same widget starts from the kernel's state, and both follow a drag.
  await runCell(page, 3);
  const views = page.locator('knot-shift-demo');
  await expect(views).toHaveCount(2);
  const second2 = knotshift(page, 'knot-shift-demo >> nth=1');
  await expect.poll(() => second2.knotAt(6)).toEqual(await ks.knotAt(6));
  await second2.dragKnot(6, -5, 5);
  const now = await views
    .nth(1)
    .evaluate((el) => (el as HTMLElement & { state: PlainState }).state);
  await expect.poll(() => elementState(page).then((s) => s.d)).toEqual(now.d);

  // The cell run again: a new widget (its module evaluated again) defines no element twice.
  await runCell(page, 0);
  await expect(views).toHaveCount(2);
  await expect.poll(() => elementState(page).then((s) => s.d)).toEqual([0, 14]);
  expect(errors).toEqual([]);
});
