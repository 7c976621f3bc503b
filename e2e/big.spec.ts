import { expect, test } from '@playwright/test';
import { shiftMultipliers, WINDOW } from '../src/spline/index.ts';
import { DENSE } from '../src/view/figure/dense.ts';
import { expectRel, idle, mouseDrag, points, settle } from './helpers.ts';

for (const [preset, curve, count, k] of [
  ['wave-1000', 'open', 1000, 500],
  ['loop-10000', 'closed', 10000, 2500],
] as const) {
  test(`the ${count}-knot preset stays usable: windowed tables, plots, an exact drag`, async ({
    page,
  }) => {
    test.setTimeout(60_000);
    await page.goto(`/#preset=${preset}`);
    if (count <= DENSE) await expect(page.locator('g.ks-knot')).toHaveCount(count);
    else {
      // A dense figure: handles for the moved knot and its neighbours only, the rest one path.
      await expect(page.getByTestId(`knot-${k}`)).toBeVisible();
      expect(await page.locator('g.ks-knot').count()).toBeLessThanOrEqual(10);
      await expect(page.locator('.ks-knot-dots')).toHaveAttribute('d', /^M/);
    }
    // Tables: a window of 25 rows around k and one summary row.
    await expect(page.locator('tr[data-testid^="m-"]')).toHaveCount(25);
    await expect(page.getByTestId(`m-${k}`)).toHaveClass(/ks-moved/);
    await expect(page.locator('.ks-more').first()).toContainText('more rows');
    await expect(page.getByTestId('decay-plot')).toBeVisible();
    await page.getByTestId('reset').click();
    await mouseDrag(page, k, 25, -15, 6);
    await settle(page);
    await idle(page); // a big figure's address is written when the page is idle
    // At 10,000 knots they sit a fraction of a pixel apart: the drag takes the nearest one,
    // which the link names.
    const moved = Number(/[#&]k=(\d+)/.exec(page.url())![1]);
    expect(Math.abs(moved - k)).toBeLessThanOrEqual(count > 2000 ? 10 : 0);
    const n = curve === 'open' ? count + 1 : count - 1;
    const m = shiftMultipliers(n, moved, curve);
    const before = await points(page, 'ctrl-before-');
    const after = await points(page, 'ctrl-after-');
    const ghost = page.getByTestId('ghost');
    await expect(ghost).toBeVisible();
    // ΔP from the moved control point; every control point within 40 of it (a dense figure: its
    // hooks, moveKnot's window of 32) moved by m_i ΔP.
    const [bx, by] = before.get(moved)!;
    const [ax, ay] = after.get(moved)!;
    const dx = (ax - bx) / m[moved]!;
    const dy = (ay - by) / m[moved]!;
    expect(Math.hypot(dx, dy)).toBeGreaterThan(0.1);
    const reach = count <= DENSE ? 40 : WINDOW;
    if (count > DENSE) {
      expect(after.size).toBeLessThan(2 * WINDOW + 10);
      expect(after.has((moved + WINDOW + 1) % (n + 1))).toBe(false);
    }
    for (let o = -reach; o <= reach; o++) {
      const i = (moved + o + n + 1) % (n + 1);
      expectRel(after.get(i)![0], before.get(i)![0] + m[i]! * dx, 1e-9, `x${i}`);
      expectRel(after.get(i)![1], before.get(i)![1] + m[i]! * dy, 1e-9, `y${i}`);
    }
  });
}
