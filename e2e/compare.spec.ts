import { expect, test } from '@playwright/test';
import { mouseDrag, settle } from './helpers.ts';

// Issue 11, part 3: the Catmull–Rom comparison on the page, from a link with compare=catmull-rom.

/** The numbers of a path's d. */
const numbers = (d: string) => (d.match(/-?\d*\.?\d+(?:e[-+]?\d+)?/gi) ?? []).map(Number);

test('fig2 with compare=catmull-rom: both curves, the legend, Table 2’s column and the paragraph; a drag moves only Catmull–Rom’s after-curve', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.goto('/#preset=fig2&compare=catmull-rom');
  const before = page.getByTestId('cr-before');
  const after = page.getByTestId('cr-after');
  await expect(before).toBeVisible();
  await expect(after).toBeVisible();
  // Drawn in its own colour, not the B-spline's.
  const stroke = (id: string) => page.getByTestId(id).evaluate((el) => getComputedStyle(el).stroke);
  expect(await stroke('cr-after')).not.toBe(await stroke('curve-after'));
  await expect(page.getByTestId('legend-cr-before')).toBeVisible();
  await expect(page.getByTestId('legend-cr-after')).toBeVisible();
  // Table 2: exactly 1, 1, 2/27, 2/27 around k = 6, and 0 elsewhere.
  const cr = async (i: number) =>
    Number(await page.getByTestId(`D-${i}`).getAttribute('data-catmull-rom'));
  expect([await cr(5), await cr(6)]).toEqual([1, 1]);
  expect(await cr(4)).toBeCloseTo(2 / 27, 15);
  expect(await cr(7)).toBeCloseTo(2 / 27, 15);
  for (const i of [1, 2, 3, 8, 9, 10]) expect(await cr(i)).toBe(0);
  await expect(page.getByTestId('compare-note')).toContainText(
    'Catmull–Rom changes 4 segments (1, 1, 7.4 %, 7.4 %); the B-spline changes all 10, the third away by 3.7 %',
  );
  // A drag: the before-curve stays, the after-curve follows and ends at the knot's new place.
  const b0 = await before.getAttribute('d');
  const a0 = await after.getAttribute('d');
  await mouseDrag(page, 6, 30, -20);
  await settle(page);
  expect(await before.getAttribute('d')).toBe(b0);
  const a1 = (await after.getAttribute('d'))!;
  expect(a1).not.toBe(a0);
  // Segment 5 (P_5 → P_6) ends at knot 6's dot, in the figure's px.
  const dot = page.getByTestId('knot-6').locator('.ks-knot-dot');
  const [cx, cy] = [Number(await dot.getAttribute('cx')), Number(await dot.getAttribute('cy'))];
  const nums = numbers(a1);
  const end = 2 + 6 * 4 + 4; // M, then segments 1…4; segment 5's end point
  expect(nums[end]).toBeCloseTo(cx, 2);
  expect(nums[end + 1]).toBeCloseTo(cy, 2);
});
