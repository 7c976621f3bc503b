import AxeBuilder from '@axe-core/playwright';
import { expect, type Page, test } from '@playwright/test';
import { mouseDrag, settle } from './helpers.ts';

// The "Why √3 and 2 − √3?" panel (issue 12 §1) on the teaching page.

const shown = (page: Page) => page.locator('.ks-why-step:not([hidden])');
const hash = (page: Page) => page.evaluate(() => location.hash);
const num = async (page: Page, id: string) =>
  Number(await page.getByTestId(id).getAttribute('data-value'));

async function open(page: Page, link = '') {
  await page.goto(`/#preset=fig2${link}`);
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(page.getByTestId('why')).toBeVisible();
}

test('opens on step 1 of Fig. 2 with its numbers; steps by buttons and keys; the link keeps step=', async ({
  page,
}) => {
  await open(page);
  await expect(shown(page)).toHaveAttribute('data-testid', 'why-step-1');
  await expect(page.getByTestId('why-tab-1')).toHaveAttribute('aria-current', 'step');
  // Fig. 2: m_6 of n = 12 (NOTES.md: 1.732049) and the ratio next to k near √3 − 2.
  expect(await num(page, 'why-mk')).toBeCloseTo(1.732049, 6);
  expect(await num(page, 'why-ratio-7')).toBeCloseTo(Math.sqrt(3) - 2, 4);
  await page.getByTestId('why-next').click();
  await expect(shown(page)).toHaveAttribute('data-testid', 'why-step-2');
  await expect(page.getByTestId('why-position')).toContainText('2');
  expect(await hash(page)).toContain('step=2');
  // The keyboard: Tab to the focused panel's buttons, ← and →.
  await page.getByTestId('why-next').focus();
  await page.keyboard.press('ArrowRight');
  await expect(shown(page)).toHaveAttribute('data-testid', 'why-step-3');
  await page.getByTestId('why').focus();
  await page.keyboard.press('ArrowRight');
  await expect(shown(page)).toHaveAttribute('data-testid', 'why-step-4');
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowLeft');
  await expect(shown(page)).toHaveAttribute('data-testid', 'why-step-2');
  expect(await hash(page)).toContain('step=2');
  // The paper's values, computed: b and the footnote.
  for (const [i, b] of [1, 5, 19, 71, 265, 989, 3691, 13775, 51409, 191861].entries())
    expect(await num(page, `b-${i + 1}`)).toBe(b);
  const footnote = [2.54e-1, 1.79e-2, 1.28e-3, 9.2e-5, 6.61e-6];
  for (const [j, e] of footnote.entries())
    expect(Number((await num(page, `footnote-${j + 2}`)).toPrecision(3))).toBe(e);
});

test('#step=3 lands on step 3; the address keeps step= after a knot drag; numbers follow the drag', async ({
  page,
}) => {
  await open(page, '&step=3');
  await expect(shown(page)).toHaveAttribute('data-testid', 'why-step-3');
  await expect(page.getByTestId('why-tab-3')).toHaveAttribute('aria-current', 'step');
  const before = await num(page, 'why-back-3');
  const moveBefore = await num(page, 'why-move');
  // Drag knot 3: it becomes the moved knot, so every m_i of step 3 changes.
  await mouseDrag(page, 3, 0, -40);
  await settle(page);
  await expect.poll(() => hash(page)).toContain('step=3');
  await expect.poll(() => num(page, 'why-back-3')).not.toBe(before);
  // m_3 of n = 12 for k = 3 (a dense-solve oracle in tests/model/why.test.ts): near √3 − tiny.
  expect(await num(page, 'why-back-3')).toBeCloseTo(
    1.7320508 - (2 * Math.sqrt(3) - 3) * (2 - Math.sqrt(3)) ** 4,
    4,
  );
  expect(await num(page, 'why-move')).not.toBe(moveBefore);
  await expect(shown(page)).toHaveAttribute('data-testid', 'why-step-3');
});

test('#step=99 says so clearly, and the figure and the panel still show', async ({ page }) => {
  await page.goto('/#preset=fig2&step=99');
  await expect(page.getByTestId('alert')).toContainText('step=99');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(shown(page)).toHaveAttribute('data-testid', 'why-step-1');
});

test('a hashchange to step=4 moves the panel; Fig. 3 from there shows exact symmetry', async ({
  page,
}) => {
  await open(page);
  await page.evaluate(() => {
    location.hash = `${location.hash.replace(/&step=\d+/, '')}&step=4`;
  });
  await expect(shown(page)).toHaveAttribute('data-testid', 'why-step-4');
  await page.getByTestId('why-fig3').click();
  await expect(page.getByTestId('why-closed-mk')).toBeVisible();
  expect(await num(page, 'why-closed-mk')).toBeCloseTo(1.732051, 6);
  for (let j = 1; j <= 5; j++)
    expect(await num(page, `why-plus-${j}`)).toBe(await num(page, `why-minus-${j}`));
  await expect(shown(page)).toHaveAttribute('data-testid', 'why-step-4');
});

test('the elimination steps by button, plays, and with reduced motion offers no Play', async ({
  page,
}) => {
  await open(page, '&step=2');
  await expect(page.getByTestId('why-stage')).toHaveAttribute('data-value', '0');
  await page.getByTestId('why-stage-on').click();
  await expect(page.getByTestId('why-stage')).toHaveAttribute('data-value', '1');
  const row2 = page.getByTestId('why-row-2');
  await expect(row2).toHaveClass(/ks-why-target-row/);
  expect(Number(await row2.locator('td').nth(1).getAttribute('data-value'))).toBeCloseTo(3.8, 12);
  await page.getByTestId('why-play').click();
  await expect(page.getByTestId('why-play')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.getByTestId('why-stage')).toHaveAttribute('data-value', '3', { timeout: 5000 });
  await page.getByTestId('why-play').click();
  await expect(page.getByTestId('why-play')).toHaveAttribute('aria-pressed', 'false');
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await page.reload();
  await expect(page.getByTestId('why-stage-on')).toBeVisible();
  await expect(page.getByTestId('why-play')).toHaveCount(0);
  await page.getByTestId('why-stage-on').click();
  await expect(page.getByTestId('why-stage')).toHaveAttribute('data-value', '1');
});

test('touch: tapping the step list and Next works on a phone', async ({ browser }) => {
  const context = await browser.newContext({
    hasTouch: true,
    viewport: { width: 390, height: 844 },
  });
  const page = await context.newPage();
  await open(page);
  await page.getByTestId('why-tab-4').tap();
  await expect(shown(page)).toHaveAttribute('data-testid', 'why-step-4');
  await page.getByTestId('why-prev').tap();
  await expect(shown(page)).toHaveAttribute('data-testid', 'why-step-3');
  expect(await hash(page)).toContain('step=3');
  await context.close();
});

test('on a phone: what is wider than the screen scrolls in a box that shows it; “…” for the rows left out; 10⁻³, not e−3', async ({
  browser,
}) => {
  const context = await browser.newContext({
    hasTouch: true,
    isMobile: true,
    viewport: { width: 390, height: 844 },
  });
  const page = await context.newPage();
  // A 40-knot open curve: its pivot table leaves rows out.
  const knots = Array.from({ length: 40 }, (_, i) => `${i * 10},${i % 2 ? 10 : 0}`).join(';');
  await page.goto(`/#curve=open&knots=${knots}&k=6&d=0,5&step=2`);
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(page.getByTestId('why')).toBeVisible();
  await expect(shown(page)).toHaveAttribute('data-testid', 'why-step-2');
  const report = await page.evaluate(() => {
    const why = document.querySelector('[data-testid="why"]')!;
    const out = { unclipped: [] as string[], wide: [] as string[], bare: [] as string[] };
    for (const e of why.querySelectorAll('*')) {
      const r = e.getBoundingClientRect();
      if (r.width === 0 || r.right <= window.innerWidth + 0.5) continue;
      let a = e.parentElement;
      while (a && a !== why && getComputedStyle(a).overflowX === 'visible') a = a.parentElement;
      if (!a || a === why) out.unclipped.push(`${e.tagName}.${e.getAttribute('class')}`);
    }
    for (const e of why.querySelectorAll<HTMLElement>('*')) {
      const s = getComputedStyle(e);
      if (s.overflowX !== 'auto' || e.scrollWidth <= e.clientWidth + 1) continue;
      out.wide.push(e.className);
      // The scroll shadows: covers that scroll with the content over shadows that stay.
      if (!/local/.test(s.backgroundAttachment) || !/scroll/.test(s.backgroundAttachment))
        out.bare.push(e.className);
    }
    return out;
  });
  expect(report.unclipped, 'nothing runs off the screen unclipped').toEqual([]);
  expect(report.wide.length, 'a phone has boxes that scroll').toBeGreaterThan(0);
  expect(report.bare, 'each shows that it scrolls').toEqual([]);
  // The pivots: rows 1–8, a row of “…”, the last row.
  const pivots = page.locator('table:has([data-testid="why-pivot-1"])');
  const heads = await pivots.locator('tbody th').allTextContents();
  const last = Number(heads.at(-1));
  expect(last).toBeGreaterThan(30);
  expect(heads).toEqual(['1', '2', '3', '4', '5', '6', '7', '8', '…', String(last)]);
  await expect(pivots.getByTestId(`why-pivot-${last}`)).toHaveCount(1);
  await expect(pivots.locator('tbody tr').nth(8).locator('td')).toHaveText(['…', '…', '…']);
  const text = (await page.getByTestId('why-step-2').textContent()) ?? '';
  expect(text).toMatch(/\d × 10⁻[¹²³⁴⁵⁶⁷⁸⁹][⁰¹²³⁴⁵⁶⁷⁸⁹]*/);
  expect(text).not.toMatch(/\de[−+-]?\d/);
  await context.close();
});

for (const step of [1, 2, 3, 4]) {
  test(`step ${step} has no serious or critical accessibility violation`, async ({ page }) => {
    await open(page, `&step=${step}`);
    const results = await new AxeBuilder({ page }).include('[data-testid="why"]').analyze();
    const bad = results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
    expect(bad.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`)).toEqual(
      [],
    );
  });
}
