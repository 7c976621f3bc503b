import { expect, type Page, test } from '@playwright/test';
import { type Curve, shiftMultipliers } from '../src/spline/index.ts';
import { expectRel, knotAt, mouseDrag, points, screenOf, settle } from './helpers.ts';

/** After a move of knot k by ΔP, every drawn control point is Q_i + m_i ΔP (m from the core module). */
async function expectMove(
  page: Page,
  curve: Curve,
  n: number,
  k: number,
  d: [number, number],
): Promise<void> {
  const before = await points(page, 'ctrl-before-');
  const after = await points(page, 'ctrl-after-');
  expect(after.size).toBe(n + 1);
  const m = shiftMultipliers(n, k, curve);
  for (let i = 0; i <= n; i++) {
    const [bx, by] = before.get(i)!;
    const [ax, ay] = after.get(i)!;
    expectRel(ax, bx + m[i]! * d[0], 1e-9, `Q'_${i}.x`);
    expectRel(ay, by + m[i]! * d[1], 1e-9, `Q'_${i}.y`);
  }
}

/** The measured column of Table 1 equals the exact one (to 1e-9). */
async function expectMeasuredEqualsExact(page: Page): Promise<void> {
  const rows = await page.evaluate(() =>
    [...document.querySelectorAll('tr[data-testid^="m-"], tr[data-testid^="D-"]')].map((r) => [
      r.getAttribute('data-testid'),
      Number(r.getAttribute('data-exact')),
      Number(r.getAttribute('data-measured')),
    ]),
  );
  expect(rows.length).toBeGreaterThan(10);
  for (const [id, exact, measured] of rows)
    expectRel(measured as number, exact as number, 1e-9, String(id));
}

for (const [preset, curve, n] of [
  ['fig2', 'open', 12],
  ['fig3', 'closed', 11],
] as const) {
  test(`mouse drag of knot 6 in ${preset}: every control point moves by m_i ΔP`, async ({
    page,
  }) => {
    await page.goto(`/#preset=${preset}`);
    await page.getByTestId('reset').click(); // start from no move: before = after
    const p0 = await knotAt(page, 6);
    const curveBefore = await page.getByTestId('curve-before').getAttribute('d');
    const afterBefore = await page.getByTestId('curve-after').getAttribute('d');
    await mouseDrag(page, 6, 40, -30);
    await settle(page);
    const p1 = await knotAt(page, 6);
    const d: [number, number] = [p1[0] - p0[0], p1[1] - p0[1]];
    expect(Math.hypot(...d)).toBeGreaterThan(5);
    expect(d[1]).toBeGreaterThan(0); // screen up is model up
    await expectMove(page, curve, n, 6, d);
    expect(await page.getByTestId('curve-before').getAttribute('d')).toBe(curveBefore);
    expect(await page.getByTestId('curve-after').getAttribute('d')).not.toBe(afterBefore);
    await expectMeasuredEqualsExact(page);
    await expect(page.getByTestId('announce')).toContainText('Knot 6 moved');
    expect(page.url()).toContain('k=6');
  });
}

test('touch drag moves the knot and does not scroll the page', async ({ browser }) => {
  const context = await browser.newContext({
    hasTouch: true,
    isMobile: true,
    viewport: { width: 390, height: 844 },
  });
  const page = await context.newPage();
  await page.goto('/#preset=fig2');
  await page.getByTestId('reset').tap();
  await page.evaluate(() => window.scrollTo(0, 60));
  const scroll0 = await page.evaluate(() => window.scrollY);
  const p0 = await knotAt(page, 6);
  const [x, y] = await screenOf(page, 6);
  const cdp = await context.newCDPSession(page);
  const touch = (type: 'touchStart' | 'touchMove' | 'touchEnd', tx: number, ty: number) =>
    cdp.send('Input.dispatchTouchEvent', {
      type,
      touchPoints:
        type === 'touchEnd' ? [] : [{ x: tx, y: ty, id: 1, radiusX: 5, radiusY: 5, force: 1 }],
    });
  await touch('touchStart', x, y);
  for (let s = 1; s <= 10; s++) await touch('touchMove', x + 3 * s, y + 4 * s);
  const scrollMid = await page.evaluate(() => window.scrollY);
  await touch('touchEnd', x + 30, y + 40);
  await settle(page);
  const p1 = await knotAt(page, 6);
  expect(p1[1]).toBeLessThan(p0[1]); // finger down is model down
  expect(scrollMid).toBe(scroll0);
  expect(await page.evaluate(() => window.scrollY)).toBe(scroll0);
  await expectMove(page, 'open', 12, 6, [p1[0] - p0[0], p1[1] - p0[1]]);
  await context.close();
});

test('keyboard: Tab reaches the knots in order, arrows move, Shift moves 10, Enter commits, Escape resets', async ({
  page,
}) => {
  await page.goto('/#preset=fig2');
  await page.getByTestId('reset').click();
  await page.getByTestId('knot-1').focus();
  for (let k = 2; k <= 6; k++) {
    await page.keyboard.press('Tab');
    await expect(page.getByTestId(`knot-${k}`)).toBeFocused();
  }
  const p0 = await knotAt(page, 6);
  await page.keyboard.press('Shift+ArrowUp');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  const p1 = await knotAt(page, 6);
  expect(p1[0] - p0[0]).toBeCloseTo(2, 12);
  expect(p1[1] - p0[1]).toBeCloseTo(10, 12);
  await expectMove(page, 'open', 12, 6, [2, 10]);
  await expect(page.getByTestId('announce')).toContainText('Knot 6 moved 10.20 units');
  await expect(page.getByTestId('knot-6')).toBeFocused();
  // Escape: back to before.
  await page.keyboard.press('Escape');
  expect(await knotAt(page, 6)).toEqual(p0);
  // Move again and commit with Enter: the moved curve becomes "before".
  await page.keyboard.press('ArrowDown');
  await page.keyboard.press('Enter');
  const before = await points(page, 'ctrl-before-');
  const q = await page.evaluate(() => location.hash);
  expect(q).not.toContain('k=');
  expect((await knotAt(page, 6))[1]).toBeCloseTo(p0[1] - 1, 12);
  expect(before.size).toBe(13);
});
