// Issue 27 in the page: the degree and the spacing are state (toolbar, link, reload, undo), and
// the figure draws that curve: the drawn after-curve is checked against the interpolation it
// must be (it passes through every knot after the move), not against itself.
import AxeBuilder from '@axe-core/playwright';
import { expect, type Page, test } from '@playwright/test';
import { finger, phonePage, screenOf, settle, tool } from './helpers.ts';

const SHOTS = process.env.SHOTS_DIR ?? 'test-results/degree-state';

/**
 * The largest distance (CSS px) from a knot's dot to the polyline of the path `testid`: the
 * after-curve interpolates the knots after the move, so every one lies on it (to the sampling's
 * chord error, well under a pixel at 12 samples a segment).
 */
async function worstKnotMiss(page: Page, testid: string): Promise<number> {
  return page.evaluate((id) => {
    const path = document.querySelector<SVGPathElement>(`[data-testid="${id}"]`)!;
    const m = path.getScreenCTM()!;
    const nums = (path.getAttribute('d') ?? '').match(/-?[\d.]+(?:e-?\d+)?/g)!.map(Number);
    const pts: [number, number][] = [];
    for (let i = 0; i + 1 < nums.length; i += 2) {
      const p = new DOMPoint(nums[i]!, nums[i + 1]!).matrixTransform(m);
      pts.push([p.x, p.y]);
    }
    let worst = 0;
    // The figure's knots, and while a drag lifts the moved one, its copy in the overlay (the
    // figure's own is hidden then).
    for (const dot of document.querySelectorAll(
      '.ks-figure .ks-knot-dot, .ks-figure-overlay .ks-knot-dot',
    )) {
      if (getComputedStyle(dot).visibility === 'hidden') continue;
      const b = dot.getBoundingClientRect();
      if (b.width === 0) continue;
      const [x, y] = [b.x + b.width / 2, b.y + b.height / 2];
      let best = Number.POSITIVE_INFINITY;
      for (let j = 1; j < pts.length; j++) {
        const [ax, ay] = pts[j - 1]!;
        const [bx, by] = pts[j]!;
        const L = (bx - ax) ** 2 + (by - ay) ** 2;
        const t =
          L === 0 ? 0 : Math.max(0, Math.min(1, ((x - ax) * (bx - ax) + (y - ay) * (by - ay)) / L));
        best = Math.min(best, Math.hypot(ax + t * (bx - ax) - x, ay + t * (by - ay) - y));
      }
      worst = Math.max(worst, best);
    }
    return worst;
  }, testid);
}

const d = (page: Page, id: string) => page.getByTestId(id).getAttribute('d');

/** Chooses degree 5 and chord spacing in the full toolbar, as a person would. */
async function chooseDegree5Chord(page: Page): Promise<void> {
  await (await tool(page, 'degree')).selectOption('5');
  await expect(page).toHaveURL(/&degree=5(&|$)/);
  await (await tool(page, 'spacing')).selectOption('chord');
  await expect(page).toHaveURL(/&degree=5&spacing=chord$/);
  await expect(page.getByTestId('beyond-after')).toHaveAttribute('d', /M/);
}

test('1280×800: degree 5 and chord spacing from the toolbar, in the link, after a reload, undone', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.goto('/#preset=fig2');
  await chooseDegree5Chord(page);
  // The cubic's curves give way to this one's; it goes through every knot after the move.
  await expect(page.getByTestId('curve-after')).toBeHidden();
  await expect(page.getByTestId('beyond-after')).toBeVisible();
  expect(await worstKnotMiss(page, 'beyond-after')).toBeLessThan(1.5);
  const drawn = await d(page, 'beyond-after');
  // Undo goes back through the spacing, then the degree, to the paper's cubic; redo returns.
  await page.getByTestId('undo').click();
  await expect(page).toHaveURL(/&degree=5$/);
  await page.getByTestId('undo').click();
  await expect(page).not.toHaveURL(/degree=|spacing=/);
  await expect(page.getByTestId('curve-after')).toBeVisible();
  await expect(page.getByTestId('beyond-after')).toBeHidden();
  await expect(page.getByTestId('table1-degree')).toBeHidden();
  await expect(page.getByTestId('beyond-note')).toBeHidden();
  await expect(page.getByTestId('cubic-only-findings')).toBeHidden();
  await page.getByTestId('redo').click();
  await page.getByTestId('redo').click();
  await expect(page).toHaveURL(/&degree=5&spacing=chord$/);
  await expect(page.getByTestId('beyond-after')).toHaveAttribute('d', drawn!);
  // A reload restores both from the link, and the same drawing.
  await page.reload();
  await expect(page.getByTestId('degree')).toHaveValue('5');
  await expect(page.getByTestId('spacing')).toHaveValue('chord');
  await expect(page.getByTestId('beyond-after')).toHaveAttribute('d', drawn!);
});

test('1280×800: a mouse drag and the arrow keys re-solve the after-curve; axe passes', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.goto('/#preset=fig2&degree=5&spacing=chord');
  await expect(page.getByTestId('beyond-after')).toHaveAttribute('d', /M/);
  // Table 1 gives degree 5 its own limit (the Euler–Frobenius root of modulus < 1, and the
  // central multiplier of the bi-infinite row), and the figure says what the page below is.
  await expect(page.getByTestId('table1-degree')).toHaveText(
    /degree 5 with chord-length spacing; .*mₖ → 2\.8422 .*λ = −0\.4306; with this spacing the ratio varies/,
  );
  await expect(page.getByTestId('beyond-note')).toHaveText(
    /^Degree 5, chord-length spacing, not-a-knot ends: .*say so\.$/,
  );
  // Each part that is only about the uniform cubic says so in one line; the findings are
  // restated for this degree and spacing instead (their numbers: tests/model/degreeFindings).
  for (const part of ['errata', 'why', 'influence'])
    await expect(page.getByTestId(`cubic-only-${part}`), part).toHaveText(
      "This section is about the paper's uniform cubic; the figure shows degree 5 with chord-length spacing.",
    );
  await expect(page.getByTestId('cubic-only-findings')).toBeHidden();
  const findings = page.getByTestId('findings-panel');
  await expect(findings.getByRole('heading')).toHaveText(
    /restated for degree 5 with chord-length spacing/,
  );
  await expect(findings.getByTestId('finding-degree-ratio')).toContainText(
    'With chord-length spacing the ratio is not one number',
  );
  await expect(findings.getByTestId('finding-degree-reach')).toContainText(
    'So degree 5 is less local than the cubic',
  );
  await expect(findings.getByTestId('finding-centre')).toHaveCount(0);
  const before = await d(page, 'beyond-after');
  const [x, y] = await screenOf(page, 4);
  await page.mouse.move(x, y);
  await page.mouse.down();
  // Mid-drag the frame draws the re-solved curve through the knot under the pointer.
  await page.mouse.move(x + 20, y - 30, { steps: 8 });
  await settle(page);
  expect(await worstKnotMiss(page, 'beyond-after')).toBeLessThan(1.5);
  await page.mouse.up();
  await settle(page);
  await expect(page).toHaveURL(/&k=4&/);
  const dragged = await d(page, 'beyond-after');
  expect(dragged).not.toBe(before);
  // The caption speaks of the re-solved degree-5 curve the figure draws, not the cubic's √3 and
  // −0.268 (its numbers against scipy and respline: tests/model/announceBeyond.test.ts).
  const caption = page.getByTestId('announce');
  await expect(caption).toContainText(
    /^Knot 4 moved [\d.]+ units; its control point moved [\d.]+ units, [\d.]+ times as far\. Neighbours: .* step by step /,
  );
  await expect(caption).not.toContainText('√3');
  expect(await worstKnotMiss(page, 'beyond-after')).toBeLessThan(1.5);
  await page.getByTestId('knot-4').focus();
  await page.keyboard.press('ArrowUp');
  await expect.poll(() => d(page, 'beyond-after')).not.toBe(dragged);
  expect(await worstKnotMiss(page, 'beyond-after')).toBeLessThan(1.5);
  // The Ends menu shows the ends the curve is solved with; the paper's Q₀ = Q₁ is the cubic's.
  await tool(page, 'end');
  await expect(page.getByTestId('end')).toHaveValue('not-a-knot');
  await expect(page.locator('[data-testid="end"] option[value="paper"]')).toBeDisabled();
  await expect(page.locator('[data-testid="end"] option[value="natural"]')).toBeEnabled();
  await tool(page, 'degree');
  const results = await new AxeBuilder({ page }).analyze();
  const bad = results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
  expect(bad.map((v) => `${v.id}: ${v.nodes.map((n) => n.target).join(' ')}`)).toEqual([]);
  // The toolbar's two menus are 44 px touch targets.
  for (const id of ['degree', 'spacing'])
    expect((await page.getByTestId(id).boundingBox())!.height).toBeGreaterThanOrEqual(44);
  await page.screenshot({ path: `${SHOTS}/desktop-en.png` });
});

test('390×844 touch: a tap that is no drag changes nothing, a finger drag re-solves the curve', async ({
  browser,
}) => {
  const { context, page } = await phonePage(browser);
  await page.goto('/#preset=fig2&degree=5&spacing=chord');
  await expect(page.getByTestId('beyond-after')).toHaveAttribute('d', /M/);
  await page.locator('.ks-figure').scrollIntoViewIfNeeded();
  await settle(page);
  const touch = await finger(page);
  const url = page.url();
  const before = await d(page, 'beyond-after');
  const [x, y] = await screenOf(page, 8);
  await touch('touchStart', x, y);
  await touch('touchEnd', x, y);
  await settle(page);
  expect(page.url()).toBe(url);
  expect(await d(page, 'beyond-after')).toBe(before);
  await touch('touchStart', x, y);
  for (let i = 1; i <= 6; i++) await touch('touchMove', x + 3 * i, y - 4 * i);
  await touch('touchEnd', x + 18, y - 24);
  await settle(page);
  await expect(page).toHaveURL(/&k=8&/);
  expect(await d(page, 'beyond-after')).not.toBe(before);
  expect(await worstKnotMiss(page, 'beyond-after')).toBeLessThan(1.5);
  await page.screenshot({ path: `${SHOTS}/phone-en.png`, fullPage: false });
  await context.close();
});

test('screenshots in Japanese, 1280×800 and 390×844, with the toolbar’s menu open', async ({
  browser,
  page,
}) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.goto('/?lang=ja#preset=fig2&degree=5&spacing=chord');
  await expect(page.getByTestId('beyond-after')).toHaveAttribute('d', /M/);
  await tool(page, 'degree');
  await expect(page.getByTestId('degree')).toHaveValue('5');
  await expect(page.locator('.ks-degree')).toContainText('次数');
  await page.screenshot({ path: `${SHOTS}/desktop-ja.png` });
  const { context, page: phone } = await phonePage(browser);
  await phone.goto('/?lang=ja#preset=fig2&degree=2&spacing=centripetal');
  await expect(phone.getByTestId('beyond-after')).toHaveAttribute('d', /M/);
  await tool(phone, 'spacing');
  await expect(phone.getByTestId('spacing')).toHaveValue('centripetal');
  await phone.screenshot({ path: `${SHOTS}/phone-ja.png` });
  await phone.getByTestId('beyond-note').scrollIntoViewIfNeeded();
  await phone.screenshot({ path: `${SHOTS}/phone-ja-note.png` });
  await context.close();
});

test('a link with a degree its knots are too few for is refused with one sentence', async ({
  page,
}) => {
  await page.goto('/#curve=open&knots=0,0;10,5;20,0;30,5&degree=5');
  await expect(page.getByTestId('alert')).toHaveText(
    /Degree 5 needs at least 6 knots \(this curve has 4\)\./,
  );
});
