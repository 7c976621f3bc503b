import AxeBuilder from '@axe-core/playwright';
import { expect, type Locator, type Page, test } from '@playwright/test';
import { PREVIEW_PORT } from '../playwright.config.ts';
import { parseLink } from '../src/formats/link.ts';
import { compareDegrees, hasPanel } from '../src/model/degreeCompare.ts';
import type { AppState } from '../src/model/state.ts';
import { DECAY_RATIOS, DEGREES, interpolate, sampleSpline } from '../src/spline/degrees.ts';
import { hostPage, mouseDrag, settle } from './helpers.ts';

// Issue 27, the page: the "Compare degrees" view (panels=degrees) draws the figure's knots and
// move at degree 2, 3 and 5, each with how many segments changed by more than 1 % — checked here
// against knotshift/spline/degrees itself, after a drag with the mouse, on the teaching page and in
// the element on a course page (the built site).

/** The page's state, read back from its link (the address bar). */
async function stateOf(page: Page): Promise<AppState> {
  const parsed = parseLink(await page.evaluate(() => location.hash));
  if (!parsed.ok) throw new Error(parsed.error);
  return parsed.state;
}

/** The points of a panel's "M x,y L x,y …" path, model y up. */
async function drawn(where: Locator, testid: string): Promise<number[]> {
  const d = (await where.getByTestId(testid).getAttribute('d'))!;
  return [...d.matchAll(/[ML](-?[\d.]+),(-?[\d.]+)/g)].flatMap((m) => [
    Number(m[1]),
    -Number(m[2]),
  ]);
}

/** The worst |a − b| over two arrays of one length. */
function worst(a: ArrayLike<number>, b: ArrayLike<number>): number {
  expect(a.length).toBe(b.length);
  let w = 0;
  for (let i = 0; i < a.length; i++) w = Math.max(w, Math.abs(a[i]! - b[i]!));
  return w;
}

/** Every panel's count and curves against the library's, for the state `s`. */
async function expectPanels(where: Locator, s: AppState): Promise<void> {
  const c = compareDegrees(s.knots, s.curve, s.end ?? 'paper', s.k, s.d);
  const moved = s.knots.slice();
  const j = s.curve === 'open' ? s.k! - 1 : s.k!;
  moved[2 * j] = moved[2 * j]! + s.d[0];
  moved[2 * j + 1] = moved[2 * j + 1]! + s.d[1];
  for (const p of c.panels) {
    if (!hasPanel(p)) throw new Error(`degree ${p.degree}: no panel`);
    await expect(where.getByTestId(`degrees-${p.degree}-changed`)).toHaveAttribute(
      'data-value',
      String(p.changed),
    );
    // The drawn curves, point for point, against the library's samples of the re-solved curves
    // (the path keeps 3 decimals).
    const samples = p.before.length / 2;
    const spec = { degree: p.degree, curve: s.curve, end: p.end };
    const before = sampleSpline(interpolate({ ...spec, knots: s.knots }), samples);
    const after = sampleSpline(interpolate({ ...spec, knots: moved }), samples);
    expect(worst(await drawn(where, `degrees-${p.degree}-before`), before)).toBeLessThan(6e-4);
    expect(worst(await drawn(where, `degrees-${p.degree}-after`), after)).toBeLessThan(6e-4);
  }
}

test('the teaching page: drag knot 4 of Fig. 2 with the mouse, and each degree’s count and curve follow the library', async ({
  page,
}) => {
  await page.goto('/#preset=fig2');
  const view = page.locator('[part="degrees"]');
  await expect(view.getByRole('heading', { name: 'Compare degrees' })).toBeVisible();
  await expectPanels(view, await stateOf(page));
  await view.scrollIntoViewIfNeeded();
  await page.evaluate(() => scrollTo({ top: 0, behavior: 'instant' as ScrollBehavior }));
  await mouseDrag(page, 4, 0, -40);
  await settle(page);
  await expect.poll(async () => (await stateOf(page)).k).toBe(4);
  const s = await stateOf(page);
  expect(s.d[1]).toBeGreaterThan(0);
  await expectPanels(view, s);
  // A higher degree reaches further: its count is never smaller (computed, not assumed).
  const counts = await Promise.all(
    [2, 3, 5].map(async (d) =>
      Number(await view.getByTestId(`degrees-${d}-changed`).getAttribute('data-value')),
    ),
  );
  expect(counts[0]!).toBeLessThanOrEqual(counts[1]!);
  expect(counts[1]!).toBeLessThan(counts[2]!);
});

test('the element on a course page: panels="figure,degrees" in Japanese fetches the view’s chunk and shows the library’s counts', async ({
  page,
}) => {
  const base = `http://127.0.0.1:${PREVIEW_PORT}`;
  const fetched: string[] = [];
  page.on('request', (r) => fetched.push(new URL(r.url()).pathname));
  await hostPage(
    page,
    `${base}/degrees-host.html`,
    '<knot-shift-demo id="demo" preset="fig3" panels="figure,degrees" lang="ja"></knot-shift-demo>',
  );
  await page.goto(`${base}/degrees-host.html`);
  const demo = page.locator('#demo');
  await expect(demo.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(demo.getByRole('heading', { name: '次数の比較' })).toBeVisible();
  const s = parseLink('preset=fig3');
  if (!s.ok) throw new Error(s.error);
  await expectPanels(demo, s.state);
  await expect(demo.getByTestId('degrees-5-changed')).toContainText('区間が 1\u00a0% を超えて変化');
  expect(fetched.some((p) => /^\/chunks\/degrees-[\w-]+\.js$/.test(p))).toBe(true);
  // Only the parts asked for.
  await expect(demo.locator('.ks-tables')).toHaveCount(0);
  await expect(demo.locator('[part="influence"]')).toHaveCount(0);
});

test('the decay plot’s switch fetches the degree lines and draws degree 2–5 with the library’s ratios', async ({
  page,
}) => {
  const fetched: string[] = [];
  page.on('request', (r) => fetched.push(new URL(r.url()).pathname));
  await page.goto('/#preset=fig3');
  const plot = page.getByTestId('decay-plot');
  await expect(plot.locator('[data-testid^="decay-point-"]').first()).toBeAttached();
  await expect(plot.locator('.ks-degree-line')).toHaveCount(0);
  expect(fetched.some((p) => p.includes('degreeLines'))).toBe(false);
  // As big as the toolbar's boxes, in a row a finger finds (it was a 13 px box).
  const box = (await page.getByTestId('decay-degrees').boundingBox())!;
  const row = (await page.locator('.ks-degree-toggle').boundingBox())!;
  expect(Math.min(box.width, box.height)).toBeGreaterThanOrEqual(20);
  expect(row.height).toBeGreaterThanOrEqual(44);
  await page.locator('.ks-degree-toggle span').click(); // the words toggle it too
  await expect(page.getByTestId('decay-degrees')).toBeChecked();
  await page.getByTestId('decay-degrees').uncheck();
  await page.getByTestId('decay-degrees').check();
  for (const d of DEGREES)
    await expect(plot.getByTestId(`decay-degree-${d}`)).toHaveAttribute(
      'data-ratio',
      String(DECAY_RATIOS[d][0]),
    );
  expect(fetched.some((p) => p.includes('degreeLines'))).toBe(true);
  await expect(plot.getByTestId('decay-degree-3')).toHaveClass(/ks-current/);
  await expect(plot.locator('.ks-legend')).toContainText('d = 5: λ = −0.431');
  await page.getByTestId('decay-degrees').uncheck();
  await expect(plot.locator('.ks-degree-lines path')).toHaveCount(0);
});

test('while an exercise question is open the comparison is out of sight (it would show the move); axe finds nothing serious in it', async ({
  page,
}) => {
  await page.goto('/#preset=fig2');
  const view = page.locator('[part="degrees"]');
  await expect(view.getByTestId('degrees-5-changed')).toBeAttached();
  const results = await new AxeBuilder({ page }).include('[part="degrees"]').analyze();
  const bad = results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
  expect(bad.map((v) => v.id)).toEqual([]);
  await page.goto('about:blank');
  await page.goto('/#exercise=basics');
  await expect(page.getByTestId('exercise-reveal')).toBeVisible();
  await expect(view).toBeHidden();
  await expect(page.getByTestId('decay-degrees')).toBeHidden();
});
