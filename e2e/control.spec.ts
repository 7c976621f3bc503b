import { expect, type Page, test } from '@playwright/test';
import { finger, knotAt, type Pt, phonePage, points, screenOf, settle, tool } from './helpers.ts';

// Control mode (issue 11, part 1): drag a control point Q_k; the knots follow the forward
// transform P_i = (Q_{i−1} + 4Q_i + Q_{i+1})/6 and only the four segments that use Q_k change.

/** The centre of control point i's + mark on screen, in CSS px. */
async function markOf(page: Page, i: number): Promise<Pt> {
  const box = (await page.getByTestId(`ctrl-after-${i}`).boundingBox())!;
  return [box.x + box.width / 2, box.y + box.height / 2];
}

/** Fig. 2 in control mode (its knot move kept as the new "before"). */
async function controlMode(page: Page): Promise<void> {
  await page.goto('/#preset=fig2');
  await (await tool(page, 'mode-control')).check();
  await expect(page.getByTestId('ctrl-after-4')).toHaveAttribute('tabindex', '0');
  await expect(page.getByTestId('ctrl-after-4')).toBeVisible();
  await expect(page.getByTestId('knot-4')).not.toHaveAttribute('tabindex', /.*/);
}

/** Checks the (1, 4, 1)/6 rule on every knot and that exactly segments k−2…k+1 changed. */
async function expectLocal(page: Page, k: number, knots0: Map<number, Pt>): Promise<Pt> {
  const q0 = await points(page, 'ctrl-before-');
  const q1 = await points(page, 'ctrl-after-');
  const dq = (i: number): Pt => [q1.get(i)![0] - q0.get(i)![0], q1.get(i)![1] - q0.get(i)![1]];
  const d = dq(k);
  expect(Math.hypot(...d)).toBeGreaterThan(1);
  for (const [i] of q1) if (i !== k) expect(dq(i), `ΔQ_${i}`).toEqual([0, 0]);
  const knots1 = await points(page, 'knot-');
  for (const [i, p0] of knots0) {
    const p1 = knots1.get(i)!;
    const w = i === k ? 4 / 6 : Math.abs(i - k) === 1 ? 1 / 6 : 0;
    if (w === 0) expect(p1, `P_${i} stays`).toEqual(p0);
    else {
      expect(p1[0] - p0[0]).toBeCloseTo(w * d[0], 9);
      expect(p1[1] - p0[1]).toBeCloseTo(w * d[1], 9);
    }
  }
  const D = await page.evaluate(() =>
    [...document.querySelectorAll('tr[data-testid^="D-"]')].map((tr) => [
      Number(tr.getAttribute('data-testid')!.slice(2)),
      Number(tr.getAttribute('data-exact')),
    ]),
  );
  expect(D.length).toBe(10);
  expect(D.filter(([, v]) => v !== 0).map(([i]) => i)).toEqual([k - 2, k - 1, k, k + 1]);
  return d;
}

test('mouse: dragging ctrl-after-4 moves Q₄; knots follow (1, 4, 1)/6 every frame; 4 segments change', async ({
  page,
}) => {
  await controlMode(page);
  const knots0 = await points(page, 'knot-');
  const [x, y] = await markOf(page, 4);
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 15, y - 12, { steps: 6 });
  await settle(page);
  // Mid-gesture: the neighbours' hooks are already current.
  const mid = await knotAt(page, 3);
  expect(mid[1]).toBeGreaterThan(knots0.get(3)![1]);
  await page.mouse.move(x + 30, y - 24, { steps: 6 });
  await page.mouse.up();
  await settle(page);
  await expectLocal(page, 4, knots0);
  await expect(page.getByTestId('announce')).toContainText('Moving Q₄ changed 4 of 10 segments');
  await expect(page.getByTestId('announce')).toContainText('the third one away by');
  // Undo brings the knots back.
  await page.getByTestId('undo').click();
  expect(await points(page, 'knot-')).toEqual(knots0);
});

test('keyboard: arrows on a focused + mark move Q₄, Shift ten times as far', async ({ page }) => {
  await controlMode(page);
  const knots0 = await points(page, 'knot-');
  const mark = page.getByTestId('ctrl-after-4');
  await mark.focus();
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('Shift+ArrowRight');
  await expect(page.getByTestId('ctrl-after-4')).toBeFocused();
  const d = await expectLocal(page, 4, knots0);
  expect(d[0]).toBeCloseTo(10, 9);
  expect(d[1]).toBeCloseTo(1, 9);
  await page.keyboard.press('Escape');
  expect(await points(page, 'knot-')).toEqual(knots0);
});

test('touch 390×844: the first touch on ctrl-after-4 drags Q₄ with the finger and does not scroll', async ({
  browser,
}) => {
  const { context, page } = await phonePage(browser);
  const touch = await finger(page);
  await controlMode(page);
  // Only a scroll the touch makes counts: not the browser's scroll anchoring, which moves the page
  // when a part below arrives (its chunk) and the layout around the anchor changes (once in a
  // clean-clone run on a busy machine: 38 px).
  await page.addStyleTag({ content: 'html, body { overflow-anchor: none; }' });
  await page.locator('.ks-figure').scrollIntoViewIfNeeded();
  await settle(page);
  const knots0 = await points(page, 'knot-');
  // CSS px per model unit, from two knots on screen and their hooks.
  const [sa, sb] = [await screenOf(page, 1), await screenOf(page, 9)];
  const [ma, mb] = [knots0.get(1)!, knots0.get(9)!];
  const s = Math.hypot(sb[0] - sa[0], sb[1] - sa[1]) / Math.hypot(mb[0] - ma[0], mb[1] - ma[1]);
  const scroll0 = await page.evaluate(() => window.scrollY);
  const [x, y] = await markOf(page, 4);
  const [dx, dy] = [18, -24];
  await touch('touchStart', x, y);
  for (let i = 1; i <= 6; i++) await touch('touchMove', x + (dx * i) / 6, y + (dy * i) / 6);
  await touch('touchEnd', x + dx, y + dy);
  await settle(page);
  expect(await page.evaluate(() => window.scrollY)).toBe(scroll0);
  const d = await expectLocal(page, 4, knots0);
  expect(Math.hypot(d[0] * s - dx, -d[1] * s - dy)).toBeLessThan(1);
  await page.screenshot({ path: 'test-results/control-390x844.png', fullPage: false });
  await context.close();
});

test('screenshot 1280×800 after a control-point move', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await controlMode(page);
  await page.getByTestId('ctrl-after-4').focus();
  await page.keyboard.press('Shift+ArrowUp');
  await settle(page);
  await page.screenshot({ path: 'test-results/control-1280x800.png' });
  await page.screenshot({ path: 'test-results/control-1280x800-full.png', fullPage: true });
});
