import { expect, test } from '@playwright/test';
import { controlFromKnots } from '../src/spline/index.ts';
import { expectRel, knotAt, mouseDrag, points, screenOf, settle, tool } from './helpers.ts';

/** The drawn knots (current positions) as a flat array in paper order. */
async function drawnKnots(page: import('@playwright/test').Page): Promise<number[]> {
  const map = await points(page, 'knot-');
  return [...map.keys()].sort((a, b) => a - b).flatMap((k) => map.get(k)!);
}

test('continuing a move keeps "before"; dragging another knot commits the first move', async ({
  page,
}) => {
  await page.goto('/#preset=fig2');
  const before0 = await points(page, 'ctrl-before-');
  await mouseDrag(page, 6, 0, -20);
  await settle(page);
  expect(await points(page, 'ctrl-before-')).toEqual(before0); // same move continued
  const afterFirst = await points(page, 'ctrl-after-');
  await mouseDrag(page, 3, 10, 10);
  await settle(page);
  // The first move was committed: "before" is now what "after" was.
  const before1 = await points(page, 'ctrl-before-');
  for (const [i, p] of afterFirst) {
    expectRel(before1.get(i)![0], p[0], 1e-9, `Q_${i}.x`);
    expectRel(before1.get(i)![1], p[1], 1e-9, `Q_${i}.y`);
  }
  expect(page.url()).toContain('k=3');
  await expect(page.getByTestId('m-3')).toHaveClass(/ks-moved/);
});

test('commit, reset, undo and redo by buttons and keys', async ({ page }) => {
  await page.goto('/#preset=fig2');
  const moved = await knotAt(page, 6);
  await page.getByTestId('reset').click();
  const base = await knotAt(page, 6);
  expect(base[1]).toBeCloseTo(moved[1] - 14, 9);
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /M/);
  await page.getByTestId('undo').click();
  expect(await knotAt(page, 6)).toEqual(moved);
  await page.getByTestId('figure').click({ position: { x: 5, y: 5 } }); // focus inside the widget
  await page.keyboard.press('Control+Shift+Z');
  expect(await knotAt(page, 6)).toEqual(base);
  await page.keyboard.press('Control+z');
  expect(await knotAt(page, 6)).toEqual(moved);
  await (await tool(page, 'commit')).click();
  await expect(page.getByTestId('commit')).toBeDisabled();
  const committed = await points(page, 'ctrl-before-');
  const after = await points(page, 'ctrl-after-');
  expect(committed).toEqual(after);
  expect(page.url()).not.toContain('k=');
});

test('add and remove a knot; the minimum is enforced and explained', async ({ page }) => {
  await page.goto('/#curve=open&knots=0,0;10,10;20,0');
  await page.getByTestId('knot-2').focus();
  await (await tool(page, 'add-knot')).click();
  await expect(page.locator('g.ks-knot')).toHaveCount(4);
  await expect(page.getByTestId('status')).toContainText('Added knot 3');
  const knots = await drawnKnots(page);
  // The new knot lies on the old curve (the segment after knot 2, at t = 1/2).
  const q = controlFromKnots([0, 0, 10, 10, 20, 0], 'open');
  const mid = [
    (q[2]! + 23 * q[4]! + 23 * q[6]! + q[8]!) / 48,
    (q[3]! + 23 * q[5]! + 23 * q[7]! + q[9]!) / 48,
  ];
  expectRel(knots[4]!, mid[0]!, 1e-9, 'x');
  expectRel(knots[5]!, mid[1]!, 1e-9, 'y');
  for (const k of [3, 2]) {
    await page.getByTestId(`knot-${k}`).focus();
    await (await tool(page, 'remove-knot')).click();
  }
  await expect(page.locator('g.ks-knot')).toHaveCount(2);
  await page.getByTestId('knot-1').focus();
  await (await tool(page, 'remove-knot')).click();
  await expect(page.getByTestId('alert')).toContainText('at least 2 knots');
  await expect(page.locator('g.ks-knot')).toHaveCount(2);
});

test('switching open / closed keeps the knots and renumbers them from P_0', async ({ page }) => {
  await page.goto('/#preset=fig2');
  await (await tool(page, 'commit')).click();
  const open = await drawnKnots(page);
  await (await tool(page, 'curve-closed')).check();
  await expect(page.getByTestId('knot-0')).toBeVisible();
  expect(await drawnKnots(page)).toEqual(open);
  await expect(page.locator('[data-testid^="ctrl-before-"]')).toHaveCount(11);
  expect(page.url()).toContain('curve=closed');
});

test('copy link, then reload: the same figure, exactly', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.goto('/#preset=fig3');
  await mouseDrag(page, 6, 13, 7);
  await settle(page);
  const knots = await drawnKnots(page);
  const after = await points(page, 'ctrl-after-');
  await (await tool(page, 'copy-link')).click();
  await expect(page.getByTestId('status')).toContainText('Link copied');
  const link = await page.evaluate(() => navigator.clipboard.readText());
  expect(link).toContain('#curve=closed&knots=');
  const fresh = await context.newPage();
  await fresh.goto(link);
  expect(await drawnKnots(fresh)).toEqual(knots);
  expect(await points(fresh, 'ctrl-after-')).toEqual(after);
  await page.reload();
  expect(await drawnKnots(page)).toEqual(knots);
});

test('an invalid link shows a clear alert and falls back to Fig. 2', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/#curve=open&knots=1,2;3,nope&k=1');
  await expect(page.getByTestId('alert')).toContainText('Knot 2 must be two finite numbers');
  await expect(page.getByTestId('alert')).toContainText('Showing Fig. 2');
  await expect(page.locator('g.ks-knot')).toHaveCount(11);
  expect(page.url()).not.toContain('nope'); // the URL now says what is shown
  // Readable but unsolvable (the solve would overflow): also an alert, not a blank page.
  await page.goto('/#preset=fig2&d=1e308,0');
  await page.reload();
  await expect(page.getByTestId('alert')).toContainText('cannot be drawn');
  await expect(page.locator('g.ks-knot')).toHaveCount(11);
  // A bad hash typed later keeps the current figure.
  const knots = await drawnKnots(page);
  await page.evaluate(() => {
    location.hash = 'curve=closed&knots=0,0';
  });
  await expect(page.getByTestId('alert')).toContainText('closed curve needs at least 3 knots');
  expect(await drawnKnots(page)).toEqual(knots);
  expect(errors).toEqual([]);
});

test('open curves extend at either end; closed curves hide those buttons', async ({ page }) => {
  await page.goto('/#curve=open&knots=0,0;10,10;20,0');
  await (await tool(page, 'add-start')).click();
  await (await tool(page, 'add-end')).click();
  expect(await drawnKnots(page)).toEqual([-5, -5, 0, 0, 10, 10, 20, 0, 25, -5]);
  await (await tool(page, 'curve-closed')).check();
  await expect(page.getByTestId('add-start')).toBeHidden();
  await expect(page.getByTestId('add-end')).toBeHidden();
});

test('a drag ends cleanly when the mouse is released outside the window', async ({ page }) => {
  await page.goto('/#preset=fig2');
  await page.getByTestId('reset').click();
  const [x, y] = await screenOf(page, 6);
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 20, y - 20, { steps: 4 });
  await page.mouse.move(-30, -30, { steps: 4 }); // out of the window
  await page.mouse.up();
  await settle(page);
  const p1 = await knotAt(page, 6);
  await page.mouse.move(x + 100, y + 100, { steps: 3 }); // no button: must not drag
  await settle(page);
  expect(await knotAt(page, 6)).toEqual(p1);
});

const interruptions: [string, (page: import('@playwright/test').Page) => Promise<unknown>][] = [
  [
    'the window loses focus',
    (page) => page.evaluate(() => window.dispatchEvent(new Event('blur'))),
  ],
  [
    'the browser sends pointercancel',
    (page) => page.getByTestId('knot-6').dispatchEvent('pointercancel', { bubbles: true }),
  ],
];
for (const [what, interrupt] of interruptions) {
  test(`a drag ends when ${what}, keeping the move so far (undo-able)`, async ({ page }) => {
    await page.goto('/#preset=fig2');
    await page.getByTestId('reset').click();
    const [x, y] = await screenOf(page, 6);
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x + 12, y - 12, { steps: 3 });
    await settle(page);
    await interrupt(page);
    const p = await knotAt(page, 6);
    await page.mouse.move(x + 80, y - 80, { steps: 3 });
    await page.mouse.up();
    await settle(page);
    expect(await knotAt(page, 6)).toEqual(p);
    await expect(page.getByTestId('undo')).toBeEnabled();
    await expect(page.getByTestId('announce')).toContainText('Knot 6 moved');
  });
}

test('a visit without a link continues the last figure, saved in local storage', async ({
  page,
}) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page.goto('/#preset=fig3');
  await mouseDrag(page, 6, 13, 7);
  await settle(page);
  const knots = await drawnKnots(page);
  const after = await points(page, 'ctrl-after-');
  // No link: the saved figure, said so, and written into the URL.
  await page.goto('/');
  await expect(page.getByTestId('status')).toContainText('Your last figure, kept in this browser');
  expect(await drawnKnots(page)).toEqual(knots);
  expect(await points(page, 'ctrl-after-')).toEqual(after);
  expect(page.url()).toContain('#curve=closed&knots=');
  // A bad link (opened afresh, not a hash change) falls back to it too, and says so.
  await page.goto('/?fresh#curve=open&knots=1,2;3,nope');
  await expect(page.getByTestId('alert')).toContainText('Showing your last figure instead');
  expect(await drawnKnots(page)).toEqual(knots);
  // What is stored is untrusted: garbage there gives Fig. 2, quietly.
  await page.evaluate(() => localStorage.setItem('knotshift:state', '{"__proto__":1}'));
  await page.goto('/?again');
  await expect(page.locator('g.ks-knot')).toHaveCount(11);
  await expect(page.getByTestId('status')).toHaveText('');
  expect(errors).toEqual([]);
});
