import { readFileSync } from 'node:fs';
import { type CDPSession, expect, type Page, test } from '@playwright/test';
import { PREVIEW_PORT } from '../playwright.config.ts';
import { knotAt, type Pt, screenOf, settle, tool } from './helpers.ts';

// Issue 10, defect 2: the view never jumps. It changes only when the person asks (wheel, pan,
// pinch, Fit view), or a preset, link or file loads, or the figure is resized.

/** The view as a person sees it: screen px per model unit and the screen place of model (0, 0). */
interface View {
  s: number;
  ox: number;
  oy: number;
}

/** The view, read off two knots that no gesture here moves (their dots on screen and their hooks). */
async function viewOf(page: Page, a = 1, b = 11): Promise<View> {
  const [sa, sb] = [await screenOf(page, a), await screenOf(page, b)];
  const [ma, mb] = [await knotAt(page, a), await knotAt(page, b)];
  const s = Math.hypot(sb[0] - sa[0], sb[1] - sa[1]) / Math.hypot(mb[0] - ma[0], mb[1] - ma[1]);
  return { s, ox: sa[0] - ma[0] * s, oy: sa[1] + ma[1] * s };
}

const toScreen = (v: View, m: Pt): Pt => [v.ox + m[0] * v.s, v.oy - m[1] * v.s];
const toModel = (v: View, p: Pt): Pt => [(p[0] - v.ox) / v.s, (v.oy - p[1]) / v.s];

function expectSameView(a: View, b: View, what: string, tol = 0.5) {
  expect(Math.abs(a.s - b.s) * 100, `${what}: scale ${a.s} vs ${b.s}`).toBeLessThan(tol);
  expect(Math.abs(a.ox - b.ox), `${what}: x offset`).toBeLessThan(tol);
  expect(Math.abs(a.oy - b.oy), `${what}: y offset`).toBeLessThan(tol);
}

/** A point of the figure at least 40 px from every knot and 20 px from the curves: empty space. */
async function emptySpot(page: Page): Promise<Pt> {
  return page.getByTestId('figure').evaluate((svg) => {
    const box = svg.getBoundingClientRect();
    const knots = [...svg.querySelectorAll('.ks-knot-dot')].map((c) => {
      const r = c.getBoundingClientRect();
      return [r.x + r.width / 2, r.y + r.height / 2];
    });
    const curve: number[][] = [];
    for (const p of svg.querySelectorAll<SVGPathElement>('.ks-curve')) {
      const len = p.getTotalLength();
      const m = p.getScreenCTM()!;
      for (let l = 0; l < len; l += 4) {
        const q = p.getPointAtLength(l).matrixTransform(m);
        curve.push([q.x, q.y]);
      }
    }
    for (let y = box.y + box.height / 2; y > box.y + 10; y -= 7)
      for (let x = box.x + box.width / 2; x > box.x + 10; x -= 7) {
        const far = (pts: number[][], r: number) =>
          pts.every(([a, b]) => Math.hypot(a! - x, b! - y) > r);
        if (far(knots, 40) && far(curve, 20)) return [x, y] as [number, number];
      }
    throw new Error('no empty spot');
  });
}

/** The svg's box on screen. */
/** Ctrl + wheel (the figure's zoom), in two wheel events of dy/2 each. */
async function ctrlWheel(page: Page, dy: number) {
  await page.keyboard.down('Control');
  await page.mouse.wheel(0, dy / 2);
  await page.mouse.wheel(0, dy / 2);
  await page.keyboard.up('Control');
}

async function figureBox(page: Page) {
  return (await page.locator('.ks-figure').boundingBox())!;
}

async function open(page: Page, preset = 'fig2') {
  await page.goto(`/#preset=${preset}`);
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await page.locator('.ks-figure').scrollIntoViewIfNeeded();
  await settle(page);
}

/** Fingers through CDP, as a touchscreen sends them. */
function fingers(cdp: CDPSession) {
  return (type: 'touchStart' | 'touchMove' | 'touchEnd', pts: Pt[]) =>
    cdp.send('Input.dispatchTouchEvent', {
      type,
      touchPoints: pts.map(([x, y], i) => ({ x, y, id: i + 1, radiusX: 5, radiusY: 5, force: 1 })),
    });
}

test.describe('desktop 1280×800', () => {
  test.use({ viewport: { width: 1280, height: 800 } });

  test('a drag of P3 by 60 px up: the knot stays under the pointer, the view never changes', async ({
    page,
  }) => {
    await open(page);
    const v0 = await viewOf(page);
    const k = 3;
    const [x, y] = await screenOf(page, k);
    await page.mouse.move(x, y);
    await page.mouse.down();
    for (let i = 1; i <= 12; i++) {
      await page.mouse.move(x, y - 5 * i);
      await settle(page);
      const dot = await screenOf(page, k);
      expect(Math.hypot(dot[0] - x, dot[1] - (y - 5 * i)), `step ${i}`).toBeLessThan(1);
    }
    expectSameView(await viewOf(page), v0, 'during the drag');
    await page.mouse.up();
    for (const when of ['at release', 'a frame later', 'two frames later']) {
      const dot = await screenOf(page, k);
      expect(Math.hypot(dot[0] - x, dot[1] - (y - 60)), when).toBeLessThan(1);
      expectSameView(await viewOf(page), v0, when);
      await settle(page);
    }
  });

  test('keyboard moves leave the view as it was', async ({ page }) => {
    await open(page);
    const v0 = await viewOf(page);
    await page.getByTestId('knot-3').focus();
    for (let i = 0; i < 4; i++) await page.keyboard.press('Shift+ArrowUp');
    await settle(page);
    expect((await knotAt(page, 3))[1]).toBeGreaterThan(60);
    expectSameView(await viewOf(page), v0, 'after four Shift+ArrowUp');
  });

  test('the plain wheel over the figure scrolls the page and leaves the view alone', async ({
    page,
  }) => {
    await open(page);
    const v0 = await viewOf(page);
    const p = await emptySpot(page);
    const y0 = await page.evaluate(() => window.scrollY);
    const top = () => page.getByTestId('figure').evaluate((f) => f.getBoundingClientRect().top);
    const t0 = await top();
    await page.mouse.move(p[0], p[1]);
    await page.mouse.wheel(0, 200);
    await expect.poll(() => page.evaluate(() => window.scrollY)).toBeGreaterThan(y0 + 50);
    await settle(page);
    // The page moved under a still view: the same scale and place in the figure, which went up
    // with the page (or less, where it sticks at the screen's top beside the parts: issue 22).
    const dy = t0 - (await top());
    expect(dy).toBeGreaterThan(0);
    expectSameView(await viewOf(page), { ...v0, oy: v0.oy - dy }, 'after a plain wheel');
  });

  test('Ctrl + wheel zooms about the pointer: the model point under it stays under it', async ({
    page,
  }) => {
    await open(page);
    const v0 = await viewOf(page);
    // Whole px: Chromium delivers the wheel's pointer rounded, and the zoom (×2.3) would scale
    // the rounding of a fractional spot by 1.3 (up to 0.9 px).
    const p = (await emptySpot(page)).map(Math.round) as Pt;
    const m = toModel(v0, p);
    const dot0 = (await page.getByTestId('knot-1').locator('.ks-knot-dot').boundingBox())!;
    await page.mouse.move(p[0], p[1]);
    await ctrlWheel(page, -400);
    await settle(page);
    await settle(page);
    const v1 = await viewOf(page);
    expect(v1.s / v0.s).toBeGreaterThan(1.5);
    const q = toScreen(v1, m);
    expect(Math.hypot(q[0] - p[0], q[1] - p[1])).toBeLessThan(1);
    // Zoomed marks keep their px size: the knot's dot is as big as before.
    const dot = (await page.getByTestId('knot-1').locator('.ks-knot-dot').boundingBox())!;
    expect(dot.width).toBeCloseTo(dot0.width, 1);
    // And the wheel out again, about the same point.
    await ctrlWheel(page, 400);
    await settle(page);
    await settle(page);
    const v2 = await viewOf(page);
    const r = toScreen(v2, m);
    expect(Math.hypot(r[0] - p[0], r[1] - p[1])).toBeLessThan(1);
  });

  test('a drag on empty space pans; the knots keep their model places; Fit view restores the fitted view', async ({
    page,
  }) => {
    await open(page);
    const v0 = await viewOf(page);
    const m0 = await knotAt(page, 5);
    const [x, y] = await emptySpot(page);
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x + 80, y + 40, { steps: 8 });
    await page.mouse.up();
    await settle(page);
    const v1 = await viewOf(page);
    expect(v1.s).toBeCloseTo(v0.s, 3);
    expect(v1.ox - v0.ox).toBeCloseTo(80, 0);
    expect(v1.oy - v0.oy).toBeCloseTo(40, 0);
    expect(await knotAt(page, 5)).toEqual(m0);
    await expect(page.getByTestId('undo')).toBeDisabled(); // the view is not an edit
    const hash = await page.evaluate(() => location.hash);
    await page.getByTestId('fit-view').click();
    await settle(page);
    expectSameView(await viewOf(page), v0, 'after Fit view');
    expect(await page.evaluate(() => location.hash)).toBe(hash);
  });

  test('a double click on the curve inserts a knot and does not zoom', async ({ page }) => {
    await open(page);
    const v0 = await viewOf(page);
    const count = await page.locator('g.ks-knot').count();
    // A point of the curve between P1 and P2, halfway along (away from both knots).
    const [a, b] = [await screenOf(page, 1), await screenOf(page, 2)];
    const at = await page.evaluate(
      ([a, b]) => {
        const p = document.querySelector<SVGPathElement>('[data-testid="curve-before"]')!;
        const m = p.getScreenCTM()!;
        let best: [number, number] = [0, 0];
        let bestD = Number.POSITIVE_INFINITY;
        const mid = [(a![0] + b![0]) / 2, (a![1] + b![1]) / 2];
        for (let l = 0; l < p.getTotalLength(); l += 0.5) {
          const q = p.getPointAtLength(l).matrixTransform(m);
          const d = Math.hypot(q.x - mid[0]!, q.y - mid[1]!);
          if (d < bestD) [bestD, best] = [d, [q.x, q.y]];
        }
        return best;
      },
      [a, b],
    );
    await page.mouse.dblclick(at[0], at[1]);
    await expect(page.locator('g.ks-knot')).toHaveCount(count + 1);
    // The knots keep their screen places (indices after the new one shift by one).
    expectSameView(await viewOf(page, 1, 12), v0, 'after the insert');
  });

  test('Save SVG draws the fitted view, whatever the zoom', async ({ page }) => {
    await open(page);
    const saveSvg = async () => {
      const [download] = await Promise.all([
        page.waitForEvent('download'),
        (await tool(page, 'export-svg')).click(),
      ]);
      return readFileSync((await download.path())!, 'utf8');
    };
    const fitted = await saveSvg();
    const [x, y] = await emptySpot(page);
    await page.mouse.move(x, y);
    await ctrlWheel(page, -400);
    await settle(page);
    const zoomed = await page.getByTestId('curve-before').getAttribute('d');
    const after = await saveSvg();
    expect(after).not.toContain(`d="${zoomed}"`);
    expect(after).toBe(fitted);
    // The live figure keeps its zoom.
    await settle(page);
    expect(await page.getByTestId('curve-before').getAttribute('d')).toBe(zoomed);
  });

  test('a resize keeps the model point at the centre and the zoom relative to the fitted view', async ({
    page,
  }) => {
    await open(page);
    const v0 = await viewOf(page);
    const p = await emptySpot(page);
    await page.mouse.move(p[0], p[1]);
    await ctrlWheel(page, -400);
    await settle(page);
    await settle(page);
    const v1 = await viewOf(page);
    const b1 = await figureBox(page);
    const centre = toModel(v1, [b1.x + b1.width / 2, b1.y + b1.height / 2]);
    await page.setViewportSize({ width: 900, height: 800 });
    await expect.poll(async () => (await figureBox(page)).width).not.toBe(b1.width);
    await settle(page);
    const b2 = await figureBox(page);
    const v2 = await viewOf(page);
    const q = toScreen(v2, centre);
    expect(Math.hypot(q[0] - (b2.x + b2.width / 2), q[1] - (b2.y + b2.height / 2))).toBeLessThan(1);
    expect(v2.s / v1.s).toBeCloseTo(b2.width / b1.width, 1);
    // Fit view at the new size undoes the same relative zoom.
    await page.getByTestId('fit-view').click();
    await settle(page);
    const zoom = v1.s / v0.s;
    expect((await viewOf(page)).s * zoom).toBeCloseTo(v2.s, 1);
  });

  test('every preset of the Example menu is fitted with its move in the frame', async ({
    page,
  }) => {
    await open(page);
    // The Example menu comes with the full toolbar's chunk: wait for it (evaluateAll does not).
    const options = page.getByTestId('preset').locator('option:not([hidden]):not([disabled])');
    await expect(options.first()).toBeAttached();
    const ids = await options.evaluateAll((os) => os.map((o) => (o as HTMLOptionElement).value));
    expect(ids.length).toBeGreaterThan(4);
    for (const id of ids) {
      await page.getByTestId('preset').selectOption(id);
      await settle(page);
      const box = await figureBox(page);
      const out = await page.getByTestId('figure').evaluate(
        (svg, b) =>
          [
            ...svg.querySelectorAll(
              '[data-testid^="ctrl-after-"], [data-testid^="ctrl-before-"], .ks-knot-dot',
            ),
          ]
            .map((el) => el.getBoundingClientRect())
            .filter(
              (r) => r.x < b.x || r.y < b.y || r.right > b.x + b.width || r.bottom > b.y + b.height,
            )
            .map((r) => `${r.x},${r.y},${r.right},${r.bottom}`),
        box,
      );
      expect(out, `${id} in ${JSON.stringify(box)}`).toEqual([]);
    }
  });
});

test.describe('touch, phone 390×844', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });

  test('two fingers pinch-zoom the figure and the page does not scroll', async ({ page }) => {
    await open(page);
    const cdp = await page.context().newCDPSession(page);
    const touch = fingers(cdp);
    const v0 = await viewOf(page);
    const scroll0 = await page.evaluate(() => window.scrollY);
    const box = await figureBox(page);
    const c: Pt = [box.x + box.width / 2, box.y + box.height / 2];
    const m = toModel(v0, c);
    const at = (d: number): Pt[] => [
      [c[0] - d, c[1]],
      [c[0] + d, c[1]],
    ];
    await touch('touchStart', at(40));
    for (let i = 1; i <= 8; i++) await touch('touchMove', at(40 + 5 * i));
    await touch('touchEnd', []);
    await settle(page);
    const v1 = await viewOf(page);
    expect(v1.s / v0.s).toBeCloseTo(2, 1);
    const q = toScreen(v1, m);
    expect(Math.hypot(q[0] - c[0], q[1] - c[1])).toBeLessThan(1.5);
    expect(await page.evaluate(() => window.scrollY)).toBe(scroll0);
    // Two fingers moved together pan.
    await touch('touchStart', at(40));
    for (let i = 1; i <= 6; i++)
      await touch(
        'touchMove',
        at(40).map(([x, y]) => [x, y + 5 * i]),
      );
    await touch('touchEnd', []);
    await settle(page);
    const v2 = await viewOf(page);
    expect(v2.oy - v1.oy).toBeCloseTo(30, 0);
    expect(await page.evaluate(() => window.scrollY)).toBe(scroll0);
  });

  test('one finger on empty figure space scrolls the page; one finger on a knot drags it', async ({
    page,
  }) => {
    await open(page);
    const cdp = await page.context().newCDPSession(page);
    const touch = fingers(cdp);
    const v0 = await viewOf(page);
    const [x, y] = await emptySpot(page);
    const scroll0 = await page.evaluate(() => window.scrollY);
    await touch('touchStart', [[x, y]]);
    for (let i = 1; i <= 10; i++) await touch('touchMove', [[x, y - 10 * i]]);
    await touch('touchEnd', []);
    await expect.poll(() => page.evaluate(() => window.scrollY)).toBeGreaterThan(scroll0 + 40);
    // The scroll may fling on a little: read the view and the scroll once it stopped.
    let scrolled = -1;
    await expect
      .poll(async () => {
        const last = scrolled;
        await page.waitForTimeout(150);
        scrolled = (await page.evaluate(() => window.scrollY)) - scroll0;
        return scrolled === last;
      })
      .toBe(true);
    const v1 = await viewOf(page);
    expect(v1.s).toBeCloseTo(v0.s, 3); // the page moved, not the view
    expect(v0.oy - v1.oy).toBeCloseTo(scrolled, 0);
    await page.locator('.ks-figure').scrollIntoViewIfNeeded();
    await settle(page);
    const v2 = await viewOf(page);
    const scroll1 = await page.evaluate(() => window.scrollY);
    const [kx, ky] = await screenOf(page, 3);
    await touch('touchStart', [[kx, ky]]);
    for (let i = 1; i <= 6; i++) await touch('touchMove', [[kx + 3 * i, ky - 4 * i]]);
    await touch('touchEnd', []);
    await settle(page);
    const dot = await screenOf(page, 3);
    expect(Math.hypot(dot[0] - (kx + 18), dot[1] - (ky - 24))).toBeLessThan(1);
    expect(await page.evaluate(() => window.scrollY)).toBe(scroll1);
    expectSameView(await viewOf(page), v2, 'after the knot drag');
  });
});

// The built bundles give d3-zoom a no-op interrupt instead of d3-transition (vite.config.ts):
// zoom, pan and Fit view must work there as on the dev server.
test('on the built site: Ctrl + wheel zooms, a drag on empty space pans, Fit view restores', async ({
  page,
}) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.goto(`http://127.0.0.1:${PREVIEW_PORT}/index.html#preset=fig2`);
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await page.locator('.ks-figure').scrollIntoViewIfNeeded();
  await settle(page);
  const v0 = await viewOf(page);
  const p = await emptySpot(page);
  await page.mouse.move(p[0], p[1]);
  await ctrlWheel(page, -400);
  await settle(page);
  const v1 = await viewOf(page);
  expect(v1.s / v0.s).toBeGreaterThan(1.5);
  const q = await emptySpot(page);
  await page.mouse.move(q[0], q[1]);
  await page.mouse.down();
  await page.mouse.move(q[0] + 60, q[1] + 30, { steps: 6 });
  await page.mouse.up();
  await settle(page);
  const v2 = await viewOf(page);
  expect(v2.ox - v1.ox).toBeCloseTo(60, 0);
  await page.getByTestId('fit-view').click();
  await settle(page);
  expectSameView(await viewOf(page), v0, 'after Fit view');
  expect(errors).toEqual([]);
});

test('undo and redo across a load fit the view when the figure they bring back would be off-screen', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  // A linked curve far from Fig. 2's coordinates, then Fig. 2 from the menu, then Undo.
  await page.goto('/#curve=open&knots=1000,900;1010,905;1020,900;1030,905;1040,900');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await page.getByTestId('preset').selectOption('fig2');
  await expect(page.getByTestId('knot-11')).toBeVisible();
  const inside = async (k: number) => {
    const b = await figureBox(page);
    const [x, y] = await screenOf(page, k);
    return x >= b.x && x <= b.x + b.width && y >= b.y && y <= b.y + b.height;
  };
  expect(await inside(6)).toBe(true);
  await page.getByTestId('undo').click();
  await expect(page.getByTestId('knot-5')).toHaveAttribute('data-x', '1040');
  for (const k of [1, 3, 5]) expect(await inside(k), `knot ${k} after Undo`).toBe(true);
  await page.keyboard.press('Control+Shift+Z');
  await expect(page.getByTestId('knot-11')).toBeVisible();
  for (const k of [1, 6, 11]) expect(await inside(k), `knot ${k} after Redo`).toBe(true);
});

test('Fit view is there with readonly, and Ctrl + wheel zooms a readonly figure', async ({
  page,
}) => {
  await page.goto('/embed.html?preset=fig2&readonly');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await settle(page);
  const v0 = await viewOf(page);
  const p = await emptySpot(page);
  await page.mouse.move(p[0], p[1]);
  await ctrlWheel(page, -400);
  await settle(page);
  expect((await viewOf(page)).s / v0.s).toBeGreaterThan(1.5);
  await page.getByTestId('fit-view').click();
  await settle(page);
  expectSameView(await viewOf(page), v0, 'after Fit view');
});

test('a 100,000-knot figure: wheel steps within a frame redraw once, about the pointer, and the moved knot still drags under it', async ({
  page,
}) => {
  test.setTimeout(180_000);
  const count = 100_000;
  const k = count >> 1;
  const pts: string[] = [];
  for (let j = 0; j < count; j++) {
    const x = (100 * j) / (count - 1);
    pts.push(`${x.toFixed(3)},${(50 + 18 * Math.sin(x / 8)).toFixed(3)}`);
  }
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.goto(`/#curve=open&knots=${pts.join(';')}&k=${k}`);
  await expect(page.getByTestId(`knot-${k}`)).toBeVisible({ timeout: 60_000 });
  await page.locator('.ks-figure').scrollIntoViewIfNeeded();
  await settle(page);
  const v0 = await viewOf(page, k - 1, k + 1);
  const [kx, ky] = await screenOf(page, k);
  const m = toModel(v0, [kx + 30, ky]);
  // Five wheel steps in one task, at a point 30 px right of the moved knot: the dense figure's
  // dots path (rewritten whenever the scales change) is written once, in the next frame; that
  // frame's redraw time is measured (the frame's callbacks until ours, which runs after it).
  const { writes, ms } = await page.getByTestId('figure').evaluate(
    async (svg, [x, y]) => {
      const dots = svg.querySelector('.ks-knot-dots')!;
      let writes = 0;
      const seen = new MutationObserver((list) => {
        writes += list.length;
      });
      seen.observe(dots, { attributes: true, attributeFilter: ['d'] });
      for (let i = 0; i < 5; i++)
        svg.dispatchEvent(
          new WheelEvent('wheel', {
            deltaY: -8, // a trackpad pinch's small steps: 2^0.16 each
            ctrlKey: true,
            clientX: x,
            clientY: y,
            bubbles: true,
            cancelable: true,
          }),
        );
      const ms = await new Promise<number>((res) =>
        requestAnimationFrame((ts) => res(performance.now() - ts)),
      );
      await new Promise((res) => requestAnimationFrame(() => requestAnimationFrame(res)));
      seen.disconnect();
      return { writes, ms };
    },
    [kx + 30, ky],
  );
  console.log(`100k knots: one wheel-zoom redraw took ${ms.toFixed(0)} ms`);
  expect(writes).toBe(1);
  const v1 = await viewOf(page, k - 1, k + 1);
  expect(v1.s / v0.s).toBeGreaterThan(1.5);
  const q = toScreen(v1, m);
  expect(Math.hypot(q[0] - (kx + 30), q[1] - ky)).toBeLessThan(1);
  // The moved knot drags with the pointer at the new scales.
  const [x, y] = await screenOf(page, k);
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 20, y - 15, { steps: 5 });
  await settle(page);
  const dot = await screenOf(page, k);
  expect(Math.hypot(dot[0] - (x + 20), dot[1] - (y - 15))).toBeLessThan(1);
  await page.mouse.up();
  await settle(page);
  const after = await screenOf(page, k);
  expect(Math.hypot(after[0] - (x + 20), after[1] - (y - 15))).toBeLessThan(1);
});
