import { type Browser, type CDPSession, expect, type Page, test } from '@playwright/test';
import { knotAt, type Pt, screenOf, settle } from './helpers.ts';

// A class on phones and iPads: the first touch on any knot drags it (issue 10, defect 1). Each
// knot is tried on a fresh page (a reload), since a second drag of the same knot always worked.

const DEVICES = [
  { name: 'phone 390×844', viewport: { width: 390, height: 844 }, isMobile: true },
  { name: 'tablet 820×1180', viewport: { width: 820, height: 1180 }, isMobile: false },
] as const;

/** The knots (paper indices) of the preset on the page. */
async function knotIds(page: Page): Promise<number[]> {
  return page.evaluate(() =>
    [...document.querySelectorAll('[data-testid^="knot-"]')].map((el) =>
      Number(el.getAttribute('data-testid')!.slice(5)),
    ),
  );
}

/** CSS px per model unit, from two knots' dots on screen and their hooks. */
async function pxPerUnit(page: Page, a: number, b: number): Promise<number> {
  const [sa, sb] = [await screenOf(page, a), await screenOf(page, b)];
  const [ma, mb] = [await knotAt(page, a), await knotAt(page, b)];
  return Math.hypot(sb[0] - sa[0], sb[1] - sa[1]) / Math.hypot(mb[0] - ma[0], mb[1] - ma[1]);
}

/** A one-finger touch through CDP, as a phone's touchscreen sends it. */
function finger(cdp: CDPSession) {
  return (type: 'touchStart' | 'touchMove' | 'touchEnd', x: number, y: number) =>
    cdp.send('Input.dispatchTouchEvent', {
      type,
      touchPoints: type === 'touchEnd' ? [] : [{ x, y, id: 1, radiusX: 5, radiusY: 5, force: 1 }],
    });
}

async function touchPage(browser: Browser, device: (typeof DEVICES)[number]) {
  const context = await browser.newContext({
    hasTouch: true,
    isMobile: device.isMobile,
    viewport: device.viewport,
  });
  const page = await context.newPage();
  const cdp = await context.newCDPSession(page);
  return { context, page, touch: finger(cdp) };
}

for (const device of DEVICES) {
  for (const preset of ['fig2', 'letter-s']) {
    test(`${device.name}, ${preset}: the first touch drag of every knot moves it and does not scroll`, async ({
      browser,
    }) => {
      test.setTimeout(120_000);
      const { context, page, touch } = await touchPage(browser, device);
      await page.goto(`/#preset=${preset}`);
      const ids = await knotIds(page);
      expect(ids.length).toBeGreaterThan(4);
      const failures: string[] = [];
      for (const k of ids) {
        // A fresh page of the preset: a reload would load the address the last drag wrote (its
        // move kept, the last knot moved next to this one and taking the touch on its dot).
        await page.goto('about:blank');
        await page.goto(`/#preset=${preset}`);
        await page.locator('.ks-figure').scrollIntoViewIfNeeded();
        await settle(page);
        const s = await pxPerUnit(page, ids[0]!, ids[Math.floor(ids.length / 2)]!);
        const scroll0 = await page.evaluate(() => window.scrollY);
        const p0 = await knotAt(page, k);
        const [x, y] = await screenOf(page, k);
        const [dx, dy] = [18, -24];
        await touch('touchStart', x, y);
        for (let i = 1; i <= 6; i++) await touch('touchMove', x + (dx * i) / 6, y + (dy * i) / 6);
        await touch('touchEnd', x + dx, y + dy);
        await settle(page);
        const p1 = await knotAt(page, k);
        const scroll1 = await page.evaluate(() => window.scrollY);
        // The finger's move in model units (y up), within a pixel.
        const miss = Math.hypot((p1[0] - p0[0]) * s - dx, -(p1[1] - p0[1]) * s - dy);
        if (miss > 1 || scroll1 !== scroll0)
          failures.push(
            `knot ${k}: ${miss.toFixed(1)} px off the finger, scrollY ${scroll0} → ${scroll1}`,
          );
      }
      expect(failures).toEqual([]);
      await context.close();
    });
  }

  test(`${device.name}: one finger over empty space outside the figure still scrolls the page`, async ({
    browser,
  }) => {
    const { context, page, touch } = await touchPage(browser, device);
    await page.goto('/#preset=fig2');
    await settle(page);
    const { width, height } = device.viewport;
    // The parts under the figure arrive lazily (on a busy CI the page was still 1,409 px tall, so
    // the scroll below stopped at its end and the swipe had nowhere to go): wait for the room.
    await expect
      .poll(() =>
        page.evaluate((h) => {
          const f = document.querySelector('.ks-figure-box')!.getBoundingClientRect();
          return document.documentElement.scrollHeight - (scrollY + f.bottom - h / 2) - h;
        }, height),
      )
      .toBeGreaterThan(400);
    // The figure's bottom at mid-screen (at 820 × 1180 the figure reaches the screen's bottom).
    // An instant scroll, read back at once (elementFromPoint below lays the page out itself).
    await page.evaluate((h) => {
      const f = document.querySelector('.ks-figure-box')!.getBoundingClientRect();
      window.scrollBy({ top: Math.max(0, f.bottom - h / 2), behavior: 'instant' });
    }, height);
    // A point near the screen's bottom outside the figure (the panels' text), not on a control.
    const x = Math.round(width * 0.9);
    const y = await page.evaluate(
      ([x, height]) => {
        for (let y = height! - 20; y > height! / 2; y -= 20) {
          const el = document.elementFromPoint(x!, y);
          if (el && !el.closest('.ks-figure-box, button, input, select, a, summary, label'))
            return y;
        }
        return null;
      },
      [x, height],
    );
    expect(y, 'a point outside the figure in the lower half of the screen').not.toBeNull();
    if (y === null) return;
    const scroll0 = await page.evaluate(() => window.scrollY);
    await touch('touchStart', x, y);
    for (let i = 1; i <= 10; i++) await touch('touchMove', x, y - 30 * i);
    await touch('touchEnd', x, y - 300);
    await expect.poll(() => page.evaluate(() => window.scrollY)).toBeGreaterThan(scroll0 + 50);
    await context.close();
  });
}

/** The centre of an element's box on screen. */
async function centre(page: Page, testid: string): Promise<Pt> {
  const b = (await page.getByTestId(testid).boundingBox())!;
  return [b.x + b.width / 2, b.y + b.height / 2];
}

// Other people's tests read `knot-{k}`'s box mid-drag (issue 10, defect 3): the hooked element is
// the one drawn under the pointer at every frame, and its data-x / data-y are the drawn place.
for (const input of ['mouse', 'touch'] as const) {
  test(`${input}: mid-drag, knot-{k}'s box follows the pointer frame by frame`, async ({
    browser,
  }) => {
    const { context, page, touch } = await touchPage(browser, DEVICES[1]);
    await page.goto('/#preset=fig2');
    await page.getByTestId('reset').click();
    await page.locator('.ks-figure').scrollIntoViewIfNeeded();
    await settle(page);
    const k = 4;
    const s = await pxPerUnit(page, 1, 6);
    const p0 = await knotAt(page, k);
    const [x, y] = await screenOf(page, k);
    const c0 = await centre(page, `knot-${k}`);
    const grab: Pt = [c0[0] - x, c0[1] - y];
    if (input === 'mouse') {
      await page.mouse.move(x, y);
      await page.mouse.down();
    } else await touch('touchStart', x, y);
    const misses: string[] = [];
    for (let i = 1; i <= 8; i++) {
      const [px, py] = [x + 5 * i, y - 4 * i];
      if (input === 'mouse') await page.mouse.move(px, py);
      else await touch('touchMove', px, py);
      await settle(page);
      const c = await centre(page, `knot-${k}`);
      const dot = await screenOf(page, k);
      const p = await knotAt(page, k);
      const off = Math.hypot(c[0] - (px + grab[0]), c[1] - (py + grab[1]));
      const dotOff = Math.hypot(dot[0] - px, dot[1] - py);
      const hookOff = Math.hypot((p[0] - p0[0]) * s - 5 * i, -(p[1] - p0[1]) * s + 4 * i);
      if (off > 1 || dotOff > 1 || hookOff > 1)
        misses.push(
          `step ${i}: box ${off.toFixed(1)} px, dot ${dotOff.toFixed(1)} px, data-x/y ${hookOff.toFixed(1)} px off`,
        );
      // The hooked element is the one drawn, not a hidden stand-in.
      await expect(page.getByTestId(`knot-${k}`).locator('.ks-knot-dot')).toBeVisible();
    }
    if (input === 'mouse') await page.mouse.up();
    else await touch('touchEnd', x + 40, y - 32);
    expect(misses).toEqual([]);
    await context.close();
  });
}

// The full toolbar's menus and export group come in a chunk of their own after the figure is
// drawn; the toolbar's row above the figure is held from the start (toolbar.css), so a
// first touch lands on the knot it aims at (CI met knot 1 of letter-s 11 px off at 820 × 1180).
for (const [width, height] of [
  [820, 1180],
  [1024, 768],
] as const)
  for (const lang of ['en', 'ja'])
    test(`${width}×${height} ${lang}: the figure does not move once drawn, as the toolbar's lazy export group arrives`, async ({
      browser,
    }) => {
      const page = await browser.newPage({ viewport: { width, height } });
      await page.addInitScript(() => {
        const tops: number[] = [];
        (window as unknown as { figureTops: number[] }).figureTops = tops;
        const t0 = performance.now();
        const tick = () => {
          const f = document.querySelector('[data-testid="figure"]');
          const top = f && Math.round(f.getBoundingClientRect().top + window.scrollY);
          if (top !== null && top !== tops.at(-1)) tops.push(top);
          if (performance.now() - t0 < 8000) setTimeout(tick, 10);
        };
        tick();
      });
      await page.goto(`/?lang=${lang}#preset=letter-s`);
      await expect(page.getByTestId('export-svg')).toBeAttached({ timeout: 15_000 });
      await page.waitForTimeout(500);
      const tops = await page.evaluate(
        () => (window as unknown as { figureTops: number[] }).figureTops,
      );
      expect(tops.length, `the figure's top: ${tops.join(' → ')}`).toBe(1);
      await page.close();
    });
