import { expect, type Page, test } from '@playwright/test';
import { idle, screenOf, settle } from './helpers.ts';

// Issue 10: presentation mode, for a teacher at a 1024×768 projector.

/** Rendered text sizes in px: each element's computed font size, in the figure times its px scale. */
async function textSizes(page: Page, selector: string): Promise<{ text: string; px: number }[]> {
  return page.evaluate((sel) => {
    const visible = (el: Element) => {
      const r = el.getBoundingClientRect();
      return r.width > 0 && r.height > 0 && getComputedStyle(el).visibility !== 'hidden';
    };
    return [...document.querySelectorAll(sel)]
      .filter((el) => visible(el) && (el.textContent ?? '').trim() !== '')
      .map((el) => {
        const size = Number.parseFloat(getComputedStyle(el).fontSize);
        const svg = el instanceof SVGElement ? el.ownerSVGElement : null;
        // SVG text is sized in user units: the svg's on-screen width over its viewBox width.
        const scale = svg ? svg.getBoundingClientRect().width / svg.viewBox.baseVal.width : 1;
        return { text: el.textContent!.trim().slice(0, 30), px: size * scale };
      });
  }, selector);
}

/** The smallest rendered text size among `selector`'s visible elements (and how many there are). */
async function smallest(page: Page, selector: string): Promise<{ count: number; px: number }> {
  const sizes = await textSizes(page, selector);
  return { count: sizes.length, px: Math.min(...sizes.map((s) => s.px)) };
}

/** The header cells a person sees in each table. */
const visibleHeads = (page: Page) =>
  page.evaluate(() =>
    [...document.querySelectorAll('.ks-table')].map((t) =>
      [...t.querySelectorAll('thead th')]
        .filter((th) => th.getBoundingClientRect().width > 0)
        .map((th) => th.textContent),
    ),
  );

test.beforeEach(async ({ page }) => {
  await page.setViewportSize({ width: 1024, height: 768 });
});

test('?present at 1024×768: ≥ 18 px text in the figure, tables, toolbar and captions; the figure most of the screen', async ({
  page,
}) => {
  await page.goto('/?present#preset=fig2');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(page.getByTestId('present')).toHaveAttribute('aria-pressed', 'true');
  // The tables are a part in a chunk of its own: they come after the figure.
  await expect(page.locator('.ks-table td').first()).toBeVisible();
  for (const [what, selector] of [
    ['knot labels', '.ks-knot-label'],
    ['tables', '.ks-table th, .ks-table td, .ks-table caption'],
    ['toolbar', '.ks-toolbar button, .ks-toolbar label'],
    ['the sentence under the figure', '[data-testid="announce"]'],
    ['legend', '.ks-figure-legend li'],
  ] as const) {
    const s = await smallest(page, selector);
    expect(s.count, what).toBeGreaterThan(0);
    expect(s.px, what).toBeGreaterThanOrEqual(18);
  }
  const fig = (await page.getByTestId('figure').boundingBox())!;
  // Full width (the page's margins aside), wholly on the first screen, over half of it.
  expect(fig.width).toBeGreaterThan(0.9 * 1024);
  expect(fig.y + fig.height).toBeLessThanOrEqual(768);
  expect((fig.width * fig.height) / (1024 * 768)).toBeGreaterThan(0.5);
  // A compact toolbar: one row of 44 px controls.
  const bar = (await page.locator('.ks-toolbar').boundingBox())!;
  expect(bar.height).toBeLessThan(80);
  // The tables keep the student's columns: i, exact, measured.
  expect(await visibleHeads(page)).toEqual([
    ['i', 'exact mᵢ', 'measured'],
    ['i', 'exact Dᵢ', 'measured'],
  ]);
});

test('the same page without ?present is what it was: small labels, the figure beside the tables', async ({
  page,
}) => {
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(page.getByTestId('present')).toHaveAttribute('aria-pressed', 'false');
  await expect(page.getByTestId('present')).toHaveText('Present');
  expect((await smallest(page, '.ks-knot-label')).px).toBeLessThan(18);
  const fig = (await page.getByTestId('figure').boundingBox())!;
  expect(fig.width).toBeLessThan(0.7 * 1024);
});

test('the button enters and leaves presentation mode, Escape leaves it, the URL follows', async ({
  page,
}) => {
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  const label = page.locator('.ks-knot-label', { hasText: 'P3' });
  const before = (await label.boundingBox())!.height;
  await page.getByTestId('present').click();
  await expect(page.locator('.ks-app')).toHaveClass(/ks-present/);
  expect(new URL(page.url()).search).toBe('?present');
  expect((await label.boundingBox())!.height).toBeGreaterThan(1.4 * before);
  await page.getByTestId('present').click();
  await expect(page.locator('.ks-app')).not.toHaveClass(/ks-present/);
  expect(new URL(page.url()).search).toBe('');
  await page.getByTestId('present').click();
  await page.locator('body').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('Escape');
  await expect(page.locator('.ks-app')).not.toHaveClass(/ks-present/);
  await expect(page.getByTestId('present')).toHaveAttribute('aria-pressed', 'false');
  expect(new URL(page.url()).search).toBe('');
  // The hash (the figure) is untouched by either.
  expect(new URL(page.url()).hash).toContain('preset=fig2');
});

test('Escape on a focused knot resets the move and stays in presentation mode', async ({
  page,
}) => {
  await page.goto('/?present#preset=fig2');
  await expect(page.getByTestId('ghost')).toBeVisible();
  await page.getByTestId('knot-6').focus();
  await page.keyboard.press('Escape');
  await expect(page.getByTestId('ghost')).toBeHidden();
  await expect(page.locator('.ks-app')).toHaveClass(/ks-present/);
  // With no move left, the next Escape on the same knot leaves presentation mode.
  await page.keyboard.press('Escape');
  await expect(page.locator('.ks-app')).not.toHaveClass(/ks-present/);
});

test('Escape that closes the Share dialog stays in presentation mode', async ({ page }) => {
  await page.goto('/?present#preset=fig2');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await page.getByTestId('share').click();
  await expect(page.getByTestId('share-dialog')).toBeVisible();
  await page.keyboard.press('Escape');
  await expect(page.getByTestId('share-dialog')).toBeHidden();
  await expect(page.locator('.ks-app')).toHaveClass(/ks-present/);
});

test('Escape in the element leaves presentation mode and clears its present attribute', async ({
  page,
}) => {
  await page.goto('/embed.html?preset=fig2&present');
  const el = page.locator('knot-shift-demo');
  await expect(el.locator('.ks-app')).toHaveClass(/ks-present/);
  // On a knot: the first Escape resets the move, the second leaves presentation mode.
  await el.getByTestId('knot-6').focus();
  await page.keyboard.press('Escape');
  await expect(el.getByTestId('ghost')).toBeHidden();
  await page.keyboard.press('Escape');
  await expect(el.locator('.ks-app')).not.toHaveClass(/ks-present/);
  expect(await el.evaluate((e) => e.hasAttribute('present'))).toBe(false);
  // A remount (another language) keeps it off.
  await el.evaluate((e) => e.setAttribute('lang', 'ja'));
  await expect(el.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(el.locator('.ks-app')).not.toHaveClass(/ks-present/);
});

test('in presentation mode a dragged knot stays under the pointer (the figure is drawn scaled)', async ({
  page,
}) => {
  await page.goto('/?present#preset=fig2');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(page.locator('.ks-app')).toHaveClass(/ks-present/);
  // The parts come in chunks and the figure is sized to the room under its top: a person grabs
  // the knot where the page has come to rest (twice on 2026-12-24, on a busy machine, the knot
  // ended 44 px off the height where the drag began).
  await idle(page);
  let at = await screenOf(page, 4);
  await expect
    .poll(async () => {
      const was = at;
      await page.waitForTimeout(150);
      at = await screenOf(page, 4);
      return Math.hypot(at[0] - was[0], at[1] - was[1]);
    })
    .toBeLessThan(0.5);
  const [x, y] = at;
  const x0 = Number(await page.getByTestId('knot-4').getAttribute('data-x'));
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 15, y, { steps: 5 });
  await settle(page);
  await page.mouse.up();
  await settle(page);
  const [x1, y1] = await screenOf(page, 4);
  expect(Math.abs(x1 - (x + 15))).toBeLessThan(2);
  expect(Math.abs(y1 - y)).toBeLessThan(2);
  // 15 screen px are 10 figure px at the scale of 1.5: the model moved by what was drawn.
  expect(Number(await page.getByTestId('knot-4').getAttribute('data-x'))).toBeGreaterThan(x0);
});

test('presentation mode fits a phone: no sideways scrolling at 390×844', async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await page.goto('/?present&lang=ja#preset=fig2');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(page.locator('.ks-app')).toHaveClass(/ks-present/);
  // A phone's column draws the figure at 1.2, not 1.5 (which left paper under a squat curve).
  const scale = await page
    .getByTestId('figure')
    .evaluate(
      (svg) => svg.getBoundingClientRect().width / (svg as SVGSVGElement).viewBox.baseVal.width,
    );
  expect(scale).toBeGreaterThan(1.15);
  expect(scale).toBeLessThan(1.25);
  const overflow = await page.evaluate(
    () => document.documentElement.scrollWidth - document.documentElement.clientWidth,
  );
  expect(overflow).toBeLessThanOrEqual(0);
});

test('the element takes a present attribute, and embed.html a present query key', async ({
  page,
}) => {
  await page.goto('/embed.html?preset=fig2&present');
  const el = page.locator('knot-shift-demo');
  await expect(el.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(el.locator('.ks-app')).toHaveClass(/ks-present/);
  await el.evaluate((e) => e.removeAttribute('present'));
  await expect(el.locator('.ks-app')).not.toHaveClass(/ks-present/);
  await el.evaluate((e) => e.setAttribute('present', ''));
  await expect(el.locator('.ks-app')).toHaveClass(/ks-present/);
});

test('the page’s Present button is a control: print leaves it out', async ({ page }) => {
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('present')).toBeVisible();
  await page.emulateMedia({ media: 'print' });
  await expect(page.getByTestId('present')).toBeHidden();
});

test('the toolbar of an embedded figure is unchanged: Present is the page’s, the element has its attribute', async ({
  page,
}) => {
  await page.goto('/embed.html?preset=fig2&panels=figure');
  const el = page.locator('knot-shift-demo');
  await expect(el.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(el.getByTestId('present')).toHaveCount(0);
});
