import { expect, type Page, test } from '@playwright/test';
import { PREVIEW_PORT } from '../playwright.config.ts';
import { shiftMultipliers } from '../src/spline/index.ts';
import { knotshift } from '../src/testing/index.ts';
import { expectRel, tool } from './helpers.ts';

const BASE = `http://127.0.0.1:${PREVIEW_PORT}`;

/** Opens the built course page, recording CSP violations, console errors and off-origin requests. */
async function openCourse(page: Page) {
  const problems: string[] = [];
  page.on('console', (m) => m.type() === 'error' && problems.push(`console: ${m.text()}`));
  page.on('pageerror', (e) => problems.push(`error: ${e.message}`));
  page.on('request', (r) => {
    const url = new URL(r.url());
    if (url.protocol !== 'data:' && url.protocol !== 'blob:' && url.origin !== BASE)
      problems.push(`request: ${r.url()}`);
  });
  await page.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (e) => {
      (window as unknown as { cspViolations: string[] }).cspViolations ??= [];
      (window as unknown as { cspViolations: string[] }).cspViolations.push(
        `${e.violatedDirective} ${e.blockedURI}`,
      );
    });
  });
  await page.goto(`${BASE}/course.html`);
  await expect(page.locator('#demo-en').getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(page.locator('#demo-ja').getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(page.frameLocator('#demo-frame').getByTestId('curve-after')).toHaveAttribute(
    'd',
    /^M/,
  );
  return problems;
}

test('the course page runs under default-src self: no CSP violation, no console error, no request off the origin', async ({
  page,
}) => {
  const problems = await openCourse(page);
  // Work the widgets a little so lazily run code runs too.
  await page.locator('#demo-en').getByTestId('knot-6').focus();
  await page.keyboard.press('ArrowUp');
  await page.locator('#demo-ja').getByTestId('knot-6').focus();
  await page.keyboard.press('ArrowLeft');
  await page.waitForTimeout(200);
  expect(
    await page.evaluate(
      () => (window as unknown as { cspViolations?: string[] }).cspViolations ?? [],
    ),
  ).toEqual([]);
  expect(problems).toEqual([]);
});

test('a host page themes the element with --ks-* on it or on an ancestor; defaults otherwise', async ({
  page,
}) => {
  await openCourse(page);
  const stroke = (host: string, id: string) =>
    page
      .locator(host)
      .getByTestId(id)
      .evaluate((el) => getComputedStyle(el).stroke);
  // The defaults of tokens.css.
  expect(await stroke('#demo-en', 'curve-before')).toBe('rgb(29, 29, 31)');
  expect(await stroke('#demo-en', 'curve-after')).toBe('rgb(10, 91, 181)');
  // CSSOM, which the page's default-src 'self' allows (a <style> would be refused).
  await page.evaluate(() => {
    document.querySelector('main')!.style.setProperty('--ks-ink', 'rgb(0, 128, 0)');
    document
      .querySelector<HTMLElement>('#demo-en')!
      .style.setProperty('--ks-after', 'rgb(255, 0, 0)');
  });
  expect(await stroke('#demo-en', 'curve-before')).toBe('rgb(0, 128, 0)');
  expect(await stroke('#demo-en', 'curve-after')).toBe('rgb(255, 0, 0)');
  expect(await stroke('#demo-ja', 'curve-before')).toBe('rgb(0, 128, 0)');
  expect(await stroke('#demo-ja', 'curve-after')).toBe('rgb(10, 91, 181)');
});

test('two elements on one page are independent: state, undo and focus', async ({ page }) => {
  await openCourse(page);
  const en = knotshift(page, '#demo-en');
  const ja = knotshift(page, '#demo-ja');
  const ja0 = await ja.knotAt(6);
  await en.dragKnot(6, 3, 3, { steps: 8 });
  expect(await ja.knotAt(6)).toEqual(ja0);
  await expect(en.root.getByTestId('undo')).toBeEnabled();
  await expect(ja.root.getByTestId('undo')).toBeDisabled();
  await en.knot(6).focus();
  await page.keyboard.press('Control+z');
  await expect(en.root.getByTestId('undo')).toBeDisabled();
  expect(await ja.knotAt(6)).toEqual(ja0);
});

test('knotshift-change fires with the new state and control points; attributes re-render; bad ones keep the state', async ({
  page,
}) => {
  await openCourse(page);
  const events = page.evaluate(
    () =>
      new Promise<unknown>((resolve) => {
        document
          .getElementById('demo-en')!
          .addEventListener('knotshift-change', (e) => resolve((e as CustomEvent).detail), {
            once: true,
          });
      }),
  );
  await page.evaluate(() =>
    (
      document.getElementById('demo-en') as unknown as {
        moveKnot(k: number, dx: number, dy: number): void;
      }
    ).moveKnot(6, 3, 4),
  );
  const detail = (await events) as {
    state: { curve: string; k: number; d: [number, number] };
    controlBefore: [number, number][];
    controlAfter: [number, number][];
  };
  expect(detail.state.k).toBe(6);
  expect(detail.state.d).toEqual([3, 18]); // the preset's [0, 14] plus [3, 4]
  const m = shiftMultipliers(12, 6, 'open');
  detail.controlAfter.forEach(([x, y], i) => {
    expectRel(x, detail.controlBefore[i]![0] + m[i]! * 3, 1e-9, `x${i}`);
    expectRel(y, detail.controlBefore[i]![1] + m[i]! * 18, 1e-9, `y${i}`);
  });
  // An attribute change re-renders.
  await page.evaluate(() =>
    document.getElementById('demo-en')!.setAttribute('knots', '0,0;10,20;20,0;30,20'),
  );
  await page.evaluate(() => document.getElementById('demo-en')!.removeAttribute('preset'));
  await expect(page.locator('#demo-en').locator('g.ks-knot')).toHaveCount(4);
  // An invalid one shows a message inside the element and keeps the last good state.
  await page.evaluate(() => document.getElementById('demo-en')!.setAttribute('k', '99'));
  await expect(page.locator('#demo-en').getByTestId('alert')).toContainText(
    'k must be a whole number from 1 to 4',
  );
  await expect(page.locator('#demo-en').locator('g.ks-knot')).toHaveCount(4);
  // The state setter validates too.
  const message = await page.evaluate(() => {
    try {
      (document.getElementById('demo-en') as unknown as { state: unknown }).state = {
        curve: 'open',
        knots: [[0, 0]],
      };
      return 'accepted';
    } catch (e) {
      return (e as Error).message;
    }
  });
  expect(message).toMatch(/at least 2 knots/);
});

test('the iframe reports its height and answers knotshift:set', async ({ page }) => {
  await openCourse(page);
  await expect
    .poll(async () => (await page.locator('#demo-frame').boundingBox())!.height)
    .toBeGreaterThan(500);
  const frame = page.frameLocator('#demo-frame');
  await page.evaluate(() => {
    const f = document.getElementById('demo-frame') as HTMLIFrameElement;
    f.contentWindow!.postMessage(
      {
        type: 'knotshift:set',
        state: {
          curve: 'closed',
          knots: [
            [0, 0],
            [10, 0],
            [10, 10],
            [0, 10],
          ],
          k: 1,
          d: [1, 2],
        },
      },
      '*',
    );
  });
  await expect(frame.locator('g.ks-knot')).toHaveCount(4);
  await expect(frame.getByTestId('knot-1')).toHaveAttribute('data-x', '11');
  // Other protocols' messages are ignored; an unknown knotshift type, a set without a state and
  // a bad state are each answered with an error, and change nothing.
  const replies = await page.evaluate(
    () =>
      new Promise<unknown[]>((resolve) => {
        const got: unknown[] = [];
        window.addEventListener('message', (e) => {
          if ((e.data as { type?: string }).type !== 'knotshift:error') return;
          got.push(e.data);
          if (got.length === 3) resolve(got);
        });
        const f = document.getElementById('demo-frame') as HTMLIFrameElement;
        f.contentWindow!.postMessage({ type: 'other-library:ping' }, '*');
        f.contentWindow!.postMessage('hello', '*');
        f.contentWindow!.postMessage({ type: 'knotshift:sett', state: {} }, '*');
        f.contentWindow!.postMessage({ type: 'knotshift:set' }, '*');
        f.contentWindow!.postMessage(
          { type: 'knotshift:set', state: { curve: 'open', knots: 'nope' } },
          '*',
        );
      }),
  );
  expect(replies).toEqual([
    {
      type: 'knotshift:error',
      error: expect.stringMatching(/Unknown message type "knotshift:sett"/),
    },
    { type: 'knotshift:error', error: expect.stringMatching(/needs a state/) },
    { type: 'knotshift:error', error: expect.stringMatching(/knots must be an array/) },
  ]);
  await expect(frame.locator('g.ks-knot')).toHaveCount(4);
});

test('a drag holds the widget’s height: at the course page’s end the frame does not jump under the pointer', async ({
  page,
}) => {
  // The line under the figure said “Moving knot 6…” in one line where the move's sentence had
  // taken three: the frame reported a height 20 px less on press, and a page scrolled to its end
  // scrolled up 20 px under the pointer (CI met it: the knot landed 4.3 model units off).
  await openCourse(page);
  const heights: number[] = [];
  await page.exposeFunction('frameHeight', (h: number) => heights.push(h));
  await page.evaluate(() => {
    const f = document.getElementById('demo-frame')!;
    new ResizeObserver(() =>
      (window as unknown as { frameHeight(h: number): void }).frameHeight(f.offsetHeight),
    ).observe(f);
    window.scrollTo(0, document.documentElement.scrollHeight);
  });
  const frame = page.frame({ url: /\/embed\.html\?/ })!;
  const dot = frame.getByTestId('knot-6').locator('.ks-knot-dot');
  await dot.scrollIntoViewIfNeeded();
  await expect.poll(() => heights.length).toBeGreaterThan(0);
  const scrollY = await page.evaluate(() => window.scrollY);
  const before = heights.length;
  const b = (await dot.boundingBox())!;
  const [x, y] = [Math.round(b.x + b.width / 2), Math.round(b.y + b.height / 2)];
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 20, y - 20, { steps: 8 });
  const during = (await dot.boundingBox())!;
  expect(heights.slice(before), 'the frame’s height during the drag').toEqual([]);
  expect(await page.evaluate(() => window.scrollY)).toBe(scrollY);
  // The dot is under the pointer still (it moved 20 px each way, to within the rounding).
  expect(Math.abs(during.x + during.width / 2 - (x + 20))).toBeLessThan(1.5);
  expect(Math.abs(during.y + during.height / 2 - (y - 20))).toBeLessThan(1.5);
  await page.mouse.up();
});

test('under default-src self, Save PNG names the CSP as the reason; a normal page gives no sandbox remark', async ({
  page,
}) => {
  await page.goto(`${BASE}/course.html`);
  const demo = page.locator('#demo-en');
  await expect(demo.getByTestId('knot-6')).toBeVisible();
  await (await tool(demo, 'export-png')).click();
  await expect(demo.locator('.ks-alert')).toContainText('Content-Security-Policy');
  await expect(demo.locator('.ks-alert')).toContainText('img-src blob:');
  const download = page.waitForEvent('download');
  await (await tool(demo, 'export-svg')).click();
  await download;
  await expect(demo.locator('.ks-status')).not.toContainText('sandbox');
});

test('in a frame sandboxed without allow-downloads, a Save says that nothing may have been saved and why', async ({
  page,
}) => {
  await page.goto(`${BASE}/course.html`);
  const frame = page.frameLocator('#demo-frame');
  await expect(frame.getByTestId('knot-6')).toBeVisible();
  await (await tool(frame, 'export-svg')).click();
  await expect(frame.locator('.ks-status')).toContainText('allow-downloads');
});
