import {
  type Browser,
  type BrowserContext,
  expect,
  type Frame,
  type FrameLocator,
  type Locator,
  type Page,
} from '@playwright/test';

export type Pt = [number, number];

/** data-x / data-y of every element whose test id starts with `prefix`, keyed by the rest of the id. */
export async function points(page: Page, prefix: string): Promise<Map<number, Pt>> {
  const rows = await page.evaluate((p) => {
    return [...document.querySelectorAll(`[data-testid^="${p}"]`)].map((el) => [
      el.getAttribute('data-testid')!.slice(p.length),
      Number(el.getAttribute('data-x')),
      Number(el.getAttribute('data-y')),
    ]);
  }, prefix);
  return new Map(rows.map(([id, x, y]) => [Number(id), [x as number, y as number]]));
}

/** One knot's model position from its test hooks. */
export async function knotAt(page: Page, k: number): Promise<Pt> {
  const el = page.getByTestId(`knot-${k}`);
  return [Number(await el.getAttribute('data-x')), Number(await el.getAttribute('data-y'))];
}

/** The knot's dot centre on screen, in CSS px. */
export async function screenOf(page: Page, k: number): Promise<Pt> {
  const box = (await page.getByTestId(`knot-${k}`).locator('.ks-knot-dot').boundingBox())!;
  return [box.x + box.width / 2, box.y + box.height / 2];
}

/** Drags knot k by (dx, dy) screen px with the mouse, in steps, as a person would. */
export async function mouseDrag(
  page: Page,
  k: number,
  dx: number,
  dy: number,
  steps = 12,
): Promise<void> {
  const [x, y] = await screenOf(page, k);
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx, y + dy, { steps });
  await page.mouse.up();
}

/** Waits until the figure has drawn a frame after the last input (drag steps draw on animation frames). */
export async function settle(page: Page): Promise<void> {
  await page.evaluate(
    () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))),
  );
}

/** Expects two numbers to agree within a relative tolerance (of the larger magnitude, at least 1). */
export function expectRel(actual: number, expected: number, rel: number, what: string): void {
  const scale = Math.max(1, Math.abs(actual), Math.abs(expected));
  expect(Math.abs(actual - expected), `${what}: ${actual} vs ${expected}`).toBeLessThanOrEqual(
    rel * scale,
  );
}

/**
 * Waits for a test host page of e2e/hosts/ (it sets body[data-ready]). The dev server may be
 * re-optimizing the hosts' packages (reveal.js, React) when the page first loads, which leaves a
 * failed module import and no reload: then one reload, and wait again.
 */
export async function readyHost(page: Page): Promise<void> {
  const ready = page.locator('body[data-ready="true"]');
  try {
    await ready.waitFor({ state: 'attached', timeout: 15_000 });
  } catch {
    await page.reload();
    await ready.waitFor({ state: 'attached', timeout: 15_000 });
  }
}

/** A new phone (390×844, touch, mobile) and its page, as a student's phone opens the page. */
export async function phonePage(
  browser: Browser,
): Promise<{ context: BrowserContext; page: Page }> {
  const context = await browser.newContext({
    hasTouch: true,
    isMobile: true,
    viewport: { width: 390, height: 844 },
  });
  return { context, page: await context.newPage() };
}

/** One finger on `page` through CDP, as a phone's touchscreen sends it (a first touch included). */
export async function finger(
  page: Page,
): Promise<
  (type: 'touchStart' | 'touchMove' | 'touchEnd', x: number, y: number) => Promise<unknown>
> {
  const cdp = await page.context().newCDPSession(page);
  return (type, x, y) =>
    cdp.send('Input.dispatchTouchEvent', {
      type,
      touchPoints: type === 'touchEnd' ? [] : [{ x, y, id: 1, radiusX: 5, radiusY: 5, force: 1 }],
    });
}

/**
 * Waits until the page has been idle once: what a change leaves for idle time (a big figure's
 * address, the saved figure) is written by then (app/idleWrite.ts; its callbacks run first).
 */
export async function idle(page: Page): Promise<void> {
  await page.evaluate(
    () => new Promise((r) => requestIdleCallback(() => r(null), { timeout: 5000 })),
  );
}

/**
 * Serves a page at `url` (on the built site's origin: a course page as a teacher writes it) that
 * loads the element and holds `body`.
 */
export async function hostPage(page: Page, url: string, body: string): Promise<void> {
  await page.route(url, (route) =>
    route.fulfill({
      status: 200,
      contentType: 'text/html; charset=utf-8',
      body: `<!doctype html><html lang="en"><head><meta charset="utf-8" /><title>host</title>
<script type="module" src="/knotshift-embed.js"></script></head><body>${body}</body></html>`,
    }),
  );
}

/**
 * A control that may sit in one of the toolbar's menus (Edit curve, Save & share): its locator,
 * after opening its menu with a click on the menu's button if the menu is closed, as a person
 * would. `root` is the page, a frame or the widget's locator.
 */
export async function tool(
  root: Page | Frame | Locator | FrameLocator,
  id: string,
): Promise<Locator> {
  const control = root.getByTestId(id);
  await control.first().waitFor({ state: 'attached' });
  const panel = root.locator(`.ks-menu-panel:has([data-testid="${id}"])`).first();
  if ((await panel.count()) > 0 && (await panel.isHidden())) {
    const menu = await panel.getAttribute('id');
    await root.locator(`[aria-controls="${menu}"]`).first().click();
  }
  return control;
}
