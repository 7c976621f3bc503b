import { expect, type Page, test } from '@playwright/test';
import { presetState } from '../src/model/presets.ts';
import { finger, phonePage, screenOf, settle } from './helpers.ts';

// Issue 25, items 5 and 6: looking is not moving (a click or a tap on a knot changes nothing, and
// with ΔP = 0 nothing claims a move), and a moved control point that leaves the view is pointed
// to from the figure's edge, with Fit view one tap away.

/** Everything a click must not change: the link, the tables' values, the drawn move and its bands. */
async function snapshot(page: Page) {
  // The page writes its address when idle: let it settle first.
  await settle(page);
  await page.waitForTimeout(300);
  return page.evaluate(() => ({
    hash: location.hash,
    rows: [...document.querySelectorAll('tr[data-testid^="m-"], tr[data-testid^="D-"]')].map(
      (r) => [
        r.getAttribute('data-testid'),
        r.getAttribute('data-exact'),
        r.getAttribute('data-measured'),
      ],
    ),
    controls: [...document.querySelectorAll('[data-testid^="ctrl-after-"]')].map((el) => [
      el.getAttribute('data-x'),
      el.getAttribute('data-y'),
    ]),
    bands: document.querySelectorAll('.ks-figure path.ks-band').length,
    moved: document.querySelector('.ks-knot.ks-moved')?.getAttribute('data-testid') ?? null,
  }));
}

/** Fig. 2 loaded, its tables drawn (a chunk of their own). */
async function openFig2(page: Page): Promise<void> {
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  // The tables and the segment labels come with chunks of their own (slow on a busy machine).
  await expect(page.locator('tr[data-testid="m-6"]')).toBeAttached({ timeout: 30_000 });
  await expect(page.getByTestId('segment-label-5')).toBeAttached({ timeout: 30_000 });
}

/** No band in the figure and no segment % label shown (once the page shows k = 6, ΔP = 0). */
async function expectNoMoveDrawn(page: Page): Promise<void> {
  await expect.poll(() => page.url()).toContain('k=6&d=0,0');
  await expect(page.locator('.ks-figure path.ks-band')).toHaveCount(0);
  const labels = page.locator('.ks-seg-label');
  await expect(labels).toHaveCount(10); // placed, ready for a drag's first frame
  for (const label of await labels.all()) await expect(label).toBeHidden();
}

test('mouse: a click on P₃ of Fig. 2 commits nothing; with ΔP = 0 no band and no % label', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await openFig2(page);
  const before = await snapshot(page);
  expect(before.bands).toBeGreaterThan(4);
  expect(before.moved).toBe('knot-6');
  const [x, y] = await screenOf(page, 3);
  await page.mouse.click(x, y);
  expect(await snapshot(page)).toEqual(before);
  await expect(page.getByTestId('announce')).toContainText('Knot 6 moved');
  // A press that wobbles a pixel is a click too.
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 1, y - 1);
  await page.mouse.up();
  expect(await snapshot(page)).toEqual(before);
  // Reset: k = 6, ΔP = 0. Nothing moved, so nothing says it did: no band, no % label, also
  // while a knot is pressed and held.
  await page.getByTestId('reset').click();
  await expectNoMoveDrawn(page);
  const [x3, y3] = await screenOf(page, 3);
  await page.mouse.move(x3, y3);
  await page.mouse.down();
  await settle(page);
  await expectNoMoveDrawn(page);
  await page.mouse.up();
  await expectNoMoveDrawn(page);
  expect(page.url()).toContain('k=6&d=0,0');
});

test('touch: a tap on P₃ of Fig. 2 on a phone commits nothing', async ({ browser }) => {
  const { context, page } = await phonePage(browser);
  await openFig2(page);
  await page.locator('.ks-figure').scrollIntoViewIfNeeded();
  const before = await snapshot(page);
  const [x, y] = await screenOf(page, 3);
  await page.touchscreen.tap(x, y);
  expect(await snapshot(page)).toEqual(before);
  // A finger's tap wanders a few px: still a tap.
  const touch = await finger(page);
  await touch('touchStart', x, y);
  await touch('touchMove', x + 2, y + 3);
  await touch('touchEnd', x + 2, y + 3);
  expect(await snapshot(page)).toEqual(before);
  // Fig. 2's knots with k = 6 and ΔP = 0, from a link (what Reset leaves).
  const knots = presetState('fig2')!.knots;
  const pairs = Array.from(
    { length: knots.length / 2 },
    (_, j) => `${knots[2 * j]},${knots[2 * j + 1]}`,
  );
  await page.goto(`/#curve=open&knots=${pairs.join(';')}&k=6&d=0,0`);
  await expect(page.getByTestId('segment-label-5')).toBeAttached({ timeout: 30_000 });
  await page.locator('.ks-figure').scrollIntoViewIfNeeded();
  await expectNoMoveDrawn(page);
  const [x3, y3] = await screenOf(page, 3);
  await page.touchscreen.tap(x3, y3);
  await settle(page);
  await expectNoMoveDrawn(page);
  await expect(page.getByTestId('announce')).toContainText('has not moved');
  await context.close();
});

/** Q_6 after the move: its centre on screen, and whether it is inside the figure's box. */
async function q6(page: Page): Promise<{ at: [number, number]; inView: boolean }> {
  const q = (await page.getByTestId('ctrl-after-6').boundingBox())!;
  const f = (await page.getByTestId('figure').boundingBox())!;
  const at: [number, number] = [q.x + q.width / 2, q.y + q.height / 2];
  const inView = at[0] >= f.x && at[0] <= f.x + f.width && at[1] >= f.y && at[1] <= f.y + f.height;
  return { at, inView };
}

/** The edge marker of Q_6 is shown and its arrow points at Q_6 on screen. */
async function expectMarkerAtQ6(page: Page): Promise<void> {
  const marker = page.getByTestId('edge-marker-6');
  await expect(marker).toBeVisible();
  await expect(page.getByTestId('fit-figure')).toBeVisible();
  const box = (await marker.locator('path').boundingBox())!;
  const tip: [number, number] = [box.x + box.width / 2, box.y + box.height / 2];
  const u = [
    Number(await marker.getAttribute('data-dx')),
    Number(await marker.getAttribute('data-dy')),
  ];
  const { at } = await q6(page);
  const to = [at[0] - tip[0], at[1] - tip[1]];
  expect((u[0]! * to[0]! + u[1]! * to[1]!) / Math.hypot(to[0]!, to[1]!)).toBeGreaterThan(0.95);
}

test('phone 390×844: P₆ dragged up 60 px; a moved Q₆ out of view gets an edge marker, Fit view brings it back', async ({
  browser,
}) => {
  const { context, page } = await phonePage(browser);
  const touch = await finger(page);
  await openFig2(page);
  await page.locator('.ks-figure').scrollIntoViewIfNeeded();
  await settle(page);
  const scale0 = await page.evaluate(() =>
    document.querySelector('[data-testid="figure"]')!.getAttribute('viewBox'),
  );
  const drag = async (x: number, y: number, dy: number) => {
    await touch('touchStart', x, y);
    for (let i = 1; i <= 10; i++) await touch('touchMove', x, y + (dy * i) / 10);
    await touch('touchEnd', x, y + dy);
    await settle(page);
  };
  const [x, y] = await screenOf(page, 6);
  await drag(x, y, -60);
  // The view did not jump: the knot is under the finger, the figure's frame as it was.
  const [x1, y1] = await screenOf(page, 6);
  expect(Math.hypot(x1 - x, y1 - (y - 60))).toBeLessThan(1.5);
  expect(
    await page.evaluate(() =>
      document.querySelector('[data-testid="figure"]')!.getAttribute('viewBox'),
    ),
  ).toBe(scale0);
  if ((await q6(page)).inView)
    await expect(page.locator('[data-testid^="edge-marker-"]')).toHaveCount(0);
  else await expectMarkerAtQ6(page);
  // Further down, far: Q_6 (√3 times as far) leaves the figure at its bottom.
  await drag(x1, y1, 300);
  expect((await q6(page)).inView).toBe(false);
  await expectMarkerAtQ6(page);
  expect(await page.locator('[data-testid^="edge-marker-"]').count()).toBeLessThanOrEqual(5);
  await page.getByTestId('fit-figure').tap();
  await settle(page);
  expect((await q6(page)).inView).toBe(true);
  await expect(page.getByTestId('fit-figure')).toBeHidden();
  await expect(page.locator('[data-testid^="edge-marker-"]')).toHaveCount(0);
  await context.close();
});
