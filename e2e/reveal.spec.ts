// The element on a reveal.js slide (issue 15, real hosts): reveal.js scales the slide with a CSS
// transform and listens for keys on the document, so a drag must land under the pointer at any
// scale, and the keys a focused knot handles must not also drive the deck.
import { expect, type Locator, type Page, test } from '@playwright/test';
import { shiftMultipliers } from '../src/spline/index.ts';
import { expectRel, type Pt, readyHost } from './helpers.ts';

type Deck = {
  getIndices(): { h: number; v: number };
  getScale(): number;
  isOverview(): boolean;
};

/** data-x / data-y of the element's marks whose test id starts with `prefix` (through its shadow root). */
async function marks(demo: Locator, prefix: string): Promise<Map<number, Pt>> {
  const rows = await demo
    .locator(`[data-testid^="${prefix}"]`)
    .evaluateAll(
      (els, p) =>
        els.map((el) => [
          Number(el.getAttribute('data-testid')!.slice(p.length)),
          Number(el.getAttribute('data-x')),
          Number(el.getAttribute('data-y')),
        ]),
      prefix,
    );
  return new Map(rows.map(([i, x, y]) => [i!, [x!, y!]]));
}

async function knot(demo: Locator, k: number): Promise<Pt> {
  const el = demo.getByTestId(`knot-${k}`);
  return [Number(await el.getAttribute('data-x')), Number(await el.getAttribute('data-y'))];
}

async function dotCentre(demo: Locator, k: number): Promise<Pt> {
  const box = (await demo.getByTestId(`knot-${k}`).locator('.ks-knot-dot').boundingBox())!;
  return [box.x + box.width / 2, box.y + box.height / 2];
}

const deck = <T>(page: Page, fn: (d: Deck) => T) =>
  page.evaluate(
    (src) => new Function('d', `return (${src})(d)`)((window as unknown as { deck: Deck }).deck),
    fn.toString(),
  ) as Promise<T>;

async function open(page: Page, width: number, height: number): Promise<Locator> {
  await page.setViewportSize({ width, height });
  await page.goto('/e2e/hosts/reveal.html');
  await readyHost(page);
  const demo = page.locator('#demo');
  await expect(demo.getByTestId('knot-6')).toBeVisible();
  return demo;
}

// The slide is 1200 × 900: scaled down (0.6) and up (1.5) by reveal.js's transform.
for (const [width, height] of [
  [720, 540],
  [1800, 1350],
] as const) {
  test(`reveal.js slide at ${width}×${height}: a mouse drag of knot 6 lands under the pointer and moves every control point by m_i ΔP`, async ({
    page,
  }) => {
    const demo = await open(page, width, height);
    const scale = await deck(page, (d) => d.getScale());
    // reveal.js keeps a 4 % margin: about 0.58 and 1.44 here.
    expect(Math.abs(scale - (0.96 * width) / 1200)).toBeLessThan(0.02);
    await demo.getByTestId('reset').click();
    const before = await marks(demo, 'ctrl-before-');
    const p0 = await knot(demo, 6);
    const [x, y] = await dotCentre(demo, 6);
    const [dx, dy] = [40, -30];
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x + dx, y + dy, { steps: 12 });
    await page.mouse.up();
    await page.evaluate(
      () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))),
    );
    const [x1, y1] = await dotCentre(demo, 6);
    expect(Math.abs(x1 - (x + dx)), `knot 6 x on screen: ${x1} vs ${x + dx}`).toBeLessThanOrEqual(
      2,
    );
    expect(Math.abs(y1 - (y + dy)), `knot 6 y on screen: ${y1} vs ${y + dy}`).toBeLessThanOrEqual(
      2,
    );
    const p1 = await knot(demo, 6);
    const d: Pt = [p1[0] - p0[0], p1[1] - p0[1]];
    expect(d[1]).toBeGreaterThan(0); // screen up is model up
    const after = await marks(demo, 'ctrl-after-');
    const m = shiftMultipliers(12, 6, 'open');
    expect(after.size).toBe(13);
    for (let i = 0; i <= 12; i++) {
      expectRel(after.get(i)![0], before.get(i)![0] + m[i]! * d[0], 1e-9, `Q'_${i}.x`);
      expectRel(after.get(i)![1], before.get(i)![1] + m[i]! * d[1], 1e-9, `Q'_${i}.y`);
    }
    expect((await deck(page, (d) => d.getIndices())).h).toBe(1);
  });
}

test('reveal.js slide: arrow keys on a focused knot move the knot, not the slide; Escape resets it without opening the overview', async ({
  page,
}) => {
  const demo = await open(page, 1280, 960);
  await demo.getByTestId('reset').click();
  const p0 = await knot(demo, 6);
  await demo.getByTestId('knot-6').focus();
  for (const key of [
    'ArrowRight',
    'ArrowRight',
    'ArrowUp',
    'ArrowLeft',
    'ArrowDown',
    'ArrowDown',
  ]) {
    await page.keyboard.press(key);
  }
  const p1 = await knot(demo, 6);
  expectRel(p1[0], p0[0] + 1, 1e-12, 'knot 6 x after → → ←');
  expectRel(p1[1], p0[1] - 1, 1e-12, 'knot 6 y after ↑ ↓ ↓');
  expect(await deck(page, (d) => d.getIndices())).toEqual({ h: 1, v: 0 });
  await expect(demo.getByTestId('knot-6')).toBeFocused();
  await page.keyboard.press('Escape');
  const p2 = await knot(demo, 6);
  expectRel(p2[0], p0[0], 1e-12, 'knot 6 x after Escape');
  expectRel(p2[1], p0[1], 1e-12, 'knot 6 y after Escape');
  await page.waitForTimeout(300); // reveal.js would open its overview on this key
  expect(await deck(page, (d) => d.isOverview())).toBe(false);
  expect(await deck(page, (d) => d.getIndices())).toEqual({ h: 1, v: 0 });
  // The deck still has its keys where no knot is focused.
  await page.locator('h3').click();
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => deck(page, (d) => d.getIndices().h)).toBe(2);
});
