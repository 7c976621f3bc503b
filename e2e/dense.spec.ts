import { expect, type Page, test } from '@playwright/test';
import { PREVIEW_PORT } from '../playwright.config.ts';
import { shiftMultipliers, WINDOW } from '../src/spline/index.ts';
import { expectRel, idle, knotAt, mouseDrag, points, settle } from './helpers.ts';

// Big curves (issue 14): README promises links of up to 100,000 knots. Above DENSE (2,000) knots
// the figure draws the knots and marks as a few paths; handles and hooks exist only for the knots
// that matter and moveKnot's window around the moved one.

/** An open curve of `count` knots on a wave, coordinates with 3 decimals (100,000: about 1.4 MB). */
function waveLink(count: number, k: number): string {
  const pts: string[] = [];
  for (let j = 0; j < count; j++) {
    const x = (100 * j) / (count - 1);
    pts.push(`${x.toFixed(3)},${(50 + 18 * Math.sin(x / 8)).toFixed(3)}`);
  }
  return `#curve=open&knots=${pts.join(';')}&k=${k}`;
}

/**
 * The page's DOM is bounded whatever the knot count: the widget's own parts within 3,000 elements,
 * the teaching page's parts (issue 12: the influence map's 60 × 61 cells at most, the why panel's
 * fixed steps) within 5,000.
 */
async function expectBoundedDom(page: Page): Promise<void> {
  const [all, teach] = await page.evaluate(() => [
    document.getElementsByTagName('*').length,
    [...document.querySelectorAll('.ks-teach-slot')].reduce(
      (sum, s) => sum + 1 + s.getElementsByTagName('*').length,
      0,
    ),
  ]);
  expect(all - teach).toBeLessThanOrEqual(3000);
  // The influence map's 60 × 60 window is most of it; its row plot (one mark per shown column,
  // ≤ 60, and an axis) came with issue 25.
  expect(teach).toBeLessThanOrEqual(5500);
}

/** Every hooked control point moved by m_i ΔP (ΔP read off the moved knot's hooks). */
async function expectWindowMoved(page: Page, n: number, k: number, d: [number, number]) {
  const m = shiftMultipliers(n, k, 'open');
  const before = await points(page, 'ctrl-before-');
  const after = await points(page, 'ctrl-after-');
  // Exactly moveKnot's window has hooks (and the handled knots', here all inside it).
  const ids = [...after.keys()].sort((a, b) => a - b);
  expect(ids[0]).toBe(k - WINDOW);
  expect(ids.at(-1)).toBe(k + WINDOW);
  expect(ids).toHaveLength(2 * WINDOW + 1);
  for (const i of ids) {
    expectRel(after.get(i)![0], before.get(i)![0] + m[i]! * d[0], 1e-9, `Q'_${i}.x`);
    expectRel(after.get(i)![1], before.get(i)![1] + m[i]! * d[1], 1e-9, `Q'_${i}.y`);
  }
}

test('a 100,000-knot link opens with a bounded DOM; its moved knot drags at once and the keyboard walks and moves knots', async ({
  page,
}) => {
  test.setTimeout(180_000);
  const count = 100_000;
  const k = count >> 1;
  const n = count + 1;
  const link = waveLink(count, k);
  expect(link.length).toBeGreaterThan(1.3e6);
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(`/${link}`);
  const knot = page.getByTestId(`knot-${k}`);
  await expect(knot).toBeVisible({ timeout: 60_000 });
  // The teaching parts of a big curve come one per task after the figure (src/app/teach.ts).
  await expect(page.getByTestId(`influence-${k}-${k}`)).toBeAttached({ timeout: 30_000 });
  await expectBoundedDom(page);
  expect(await page.locator('g.ks-knot').count()).toBeLessThanOrEqual(6);

  // A mouse drag of the moved knot, at once.
  const start = await knotAt(page, k);
  await mouseDrag(page, k, 30, -20, 8);
  await settle(page);
  const end = await knotAt(page, k);
  const d: [number, number] = [end[0] - start[0], end[1] - start[1]];
  expect(Math.hypot(d[0], d[1])).toBeGreaterThan(0.5);
  await expectWindowMoved(page, n, k, d);

  // The keyboard: an arrow moves the focused knot by one unit; Tab and Shift+Tab go to the next
  // and previous knot, also past the handles drawn at first, with no tab stop per knot.
  await knot.focus();
  await page.keyboard.press('ArrowRight');
  await expect(knot).toHaveAttribute('data-x', String(end[0] + 1));
  await expectWindowMoved(page, n, k, [d[0] + 1, d[1]]);
  const focused = () =>
    page.evaluate(() => document.activeElement?.getAttribute('data-testid') ?? null);
  for (const step of [1, 2, 3, 4])
    await page.keyboard
      .press('Tab')
      .then(async () => expect(await focused()).toBe(`knot-${k + step}`));
  await page.keyboard.press('Shift+Tab');
  expect(await focused()).toBe(`knot-${k + 3}`);
  await page.keyboard.press('ArrowUp');
  await expect(page.getByTestId(`knot-${k + 3}`)).toHaveAttribute('data-y', /\d/);
  // Moving another knot commits the first move; the new one is the moved knot now.
  await expect(page.getByTestId(`knot-${k + 3}`)).toHaveClass(/ks-moved/);
  await expectBoundedDom(page);
  expect(errors).toEqual([]);
});

test('the first touch on a knot with no handle (a dense figure) drags it and does not scroll the page', async ({
  browser,
}) => {
  test.setTimeout(90_000);
  const context = await browser.newContext({
    hasTouch: true,
    isMobile: true,
    viewport: { width: 390, height: 844 },
  });
  const page = await context.newPage();
  const cdp = await context.newCDPSession(page);
  const touch = (type: 'touchStart' | 'touchMove' | 'touchEnd', x: number, y: number) =>
    cdp.send('Input.dispatchTouchEvent', {
      type,
      touchPoints: type === 'touchEnd' ? [] : [{ x, y, id: 1, radiusX: 5, radiusY: 5, force: 1 }],
    });
  const count = 10_000;
  await page.goto(`/${waveLink(count, 200)}`);
  await expect(page.getByTestId('knot-200')).toBeVisible({ timeout: 30_000 });
  // A dot of the dots path far from every handle: its centre on screen.
  const target = await page.evaluate(() => {
    const dots = document.querySelector<SVGPathElement>('.ks-knot-dots')!;
    const subpaths = [...dots.getAttribute('d')!.matchAll(/M([-\d.]+),([-\d.]+)/g)];
    const [, x, y] = subpaths[Math.floor(subpaths.length * 0.7)]!;
    const ctm = dots.ownerSVGElement!.getScreenCTM()!;
    const p = new DOMPoint(Number(x) + 5.5, Number(y)).matrixTransform(ctm);
    return [p.x, p.y] as [number, number];
  });
  // Bring it on screen without a touch, then touch it.
  await page.evaluate((y) => window.scrollTo(0, Math.max(0, y - 400)), target[1]);
  const scrolled = await page.evaluate(() => window.scrollY);
  const [x, y] = [target[0], target[1] - scrolled];
  const before = await page.evaluate(() =>
    [...document.querySelectorAll('g.ks-knot')].map((g) => g.getAttribute('data-testid')),
  );
  await touch('touchStart', x, y);
  for (let s = 1; s <= 8; s++) await touch('touchMove', x, y - 4 * s);
  await touch('touchEnd', x, y - 32);
  await settle(page);
  expect(await page.evaluate(() => window.scrollY)).toBe(scrolled);
  await idle(page); // a big figure's address is written when the page is idle
  const moved = Number(/[#&]k=(\d+)/.exec(page.url())![1]);
  expect(before).not.toContain(`knot-${moved}`);
  const [, dy] = /[#&]d=([-\d.e]+),([-\d.e]+)/.exec(page.url())!.slice(1).map(Number);
  expect(dy).toBeGreaterThan(0.5); // the finger went up, so did the knot (y up)
  await expect(page.getByTestId(`knot-${moved}`)).toHaveClass(/ks-moved/);
  await context.close();
});

test('<knot-shift-demo> with 10,000 knots: a move changes every control point by m_i ΔP, the whole curve (knotshift-change)', async ({
  page,
}) => {
  test.setTimeout(60_000);
  await page.goto(`http://127.0.0.1:${PREVIEW_PORT}/course.html`);
  const count = 10_000;
  const k = 4321;
  const n = count + 1;
  const m = [...shiftMultipliers(n, k, 'open')];
  // In the page: the worst relative error of Q'_i against Q_i + m_i ΔP over i = 0…n.
  const result = await page.evaluate(
    async ({ count, k, m }) => {
      const el = document.createElement('knot-shift-demo');
      const knots: [number, number][] = [];
      for (let j = 0; j < count; j++) knots.push([j / 40, 20 * Math.sin(j / 300)]);
      el.setAttribute('panels', 'figure');
      document.body.prepend(el);
      const demo = el as unknown as { state: { knots: unknown[] } };
      demo.state = { curve: 'open', knots, k, d: [0, 0] } as never;
      // A state this big loads in a later task (issue 15): wait until its moved knot is drawn.
      while (!el.shadowRoot?.querySelector(`[data-testid="knot-${k}"]`))
        await new Promise((r) => setTimeout(r, 20));
      const changed = new Promise<{ controlBefore: number[][]; controlAfter: number[][] }>((r) =>
        el.addEventListener('knotshift-change', (e) => r((e as CustomEvent).detail), {
          once: true,
        }),
      );
      (el as unknown as { moveKnot(k: number, dx: number, dy: number): void }).moveKnot(
        k,
        0.75,
        -1.5,
      );
      const { controlBefore: b, controlAfter: a } = await changed;
      let worst = 0;
      for (let i = 0; i < a.length; i++) {
        const e = (v: number, w: number) => Math.abs(v - w) / Math.max(1, Math.abs(v), Math.abs(w));
        worst = Math.max(
          worst,
          e(a[i]![0]!, b[i]![0]! + m[i]! * 0.75),
          e(a[i]![1]!, b[i]![1]! - m[i]! * 1.5),
        );
      }
      const root = el.shadowRoot!;
      return {
        points: a.length,
        worst,
        hooks: root.querySelectorAll('[data-testid^="ctrl-after-"]').length,
        elements: root.querySelectorAll('*').length,
      };
    },
    { count, k, m },
  );
  expect(result.points).toBe(n + 1);
  expect(result.worst).toBeLessThan(1e-12);
  expect(result.hooks).toBe(2 * WINDOW + 1);
  expect(result.elements).toBeLessThan(600);
});

test("the stress presets are not a student's examples: hidden in the menu, named while one is shown", async ({
  page,
}) => {
  await page.goto('/#preset=fig2');
  const menu = page.getByTestId('preset');
  const offered = () =>
    menu.evaluate((s: HTMLSelectElement) =>
      [...s.options].filter((o) => !o.hidden && !o.disabled).map((o) => o.value),
    );
  expect(await offered()).toEqual(['fig2', 'fig3', 'circle', 'zigzag', 'letter-s', 'letter-d']);
  await page.goto('/#preset=wave-1000');
  await expect(page.getByTestId('knot-500')).toBeVisible();
  await expect(menu).toHaveValue('wave-1000');
  expect(await offered()).toContain('wave-1000');
  expect(await offered()).not.toContain('loop-10000');
  await menu.selectOption('fig3');
  await expect(page.getByTestId('knot-6')).toBeVisible();
  expect(await offered()).not.toContain('wave-1000');
});
