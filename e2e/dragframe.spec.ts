import { expect, type Page, test } from '@playwright/test';
import { screenOf, settle } from './helpers.ts';

/**
 * The share of pixels (0…1) that differ by more than `tolerance` in any channel between two PNG
 * screenshots of the same size, decoded and compared by the browser's own canvas.
 */
async function differingShare(page: Page, a: Buffer, b: Buffer, tolerance = 48): Promise<number> {
  return page.evaluate(
    async ([a, b, tolerance]) => {
      const pixels = async (b64: string) => {
        const img = new Image();
        img.src = `data:image/png;base64,${b64}`;
        await img.decode();
        const c = document.createElement('canvas');
        [c.width, c.height] = [img.width, img.height];
        const g = c.getContext('2d')!;
        g.drawImage(img, 0, 0);
        return g.getImageData(0, 0, c.width, c.height).data;
      };
      const [p, q] = [await pixels(a as string), await pixels(b as string)];
      if (p.length !== q.length) return 1;
      let differ = 0;
      for (let i = 0; i < p.length; i += 4) {
        const d = Math.max(
          Math.abs(p[i]! - q[i]!),
          Math.abs(p[i + 1]! - q[i + 1]!),
          Math.abs(p[i + 2]! - q[i + 2]!),
        );
        if (d > (tolerance as number)) differ++;
      }
      return differ / (p.length / 4);
    },
    [a.toString('base64'), b.toString('base64'), tolerance] as const,
  );
}

// A drag frame is drawn in overlays (only moveKnot's window of the after-curve, its marks and
// knots); the figure the gesture's end draws must look the same.
// Fig. 2 and 3 are short enough that the window is the whole curve; the long presets have a
// static rest on both sides (or around) the window.
// On a phone the figure is scaled down to the column (max-width: 100%): the overlays must scale
// with it.
for (const [name, preset, k, phone] of [
  ['Fig. 2 (open)', 'fig2', 6, false],
  ['Fig. 3 (closed)', 'fig3', 6, false],
  ['Fig. 3 (closed) on a phone', 'fig3', 6, true],
  ['1,000 knots (open)', 'wave-1000', 500, false],
  ['10,000 knots (closed)', 'loop-10000', 2500, false],
] as const) {
  test(`${name}: a drag frame looks like the figure the gesture's end draws`, async ({ page }) => {
    test.setTimeout(60_000);
    if (phone) await page.setViewportSize({ width: 390, height: 844 });
    await page.goto(`/#preset=${preset}`);
    await page.getByTestId('reset').click(); // on a phone the toolbar is below the figure
    await page.locator('.ks-figure').scrollIntoViewIfNeeded();
    const [x, y] = await screenOf(page, k);
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x + 30, y - 24, { steps: 8 });
    await settle(page);
    const box = page.locator('.ks-figure-box');
    await expect(page.locator('.ks-figure-overlay')).toBeVisible();
    const shot = `e2e/screenshots/drag-frame-${preset}${phone ? '-phone' : ''}`;
    const during = await box.screenshot({ path: `${shot}-during.png` });
    // The figure's own moved knot shows nothing while its copy follows the pointer (no ring left
    // behind), and the overlay holds each knot once.
    const lifted = page.locator('.ks-figure .ks-knot.ks-lifted > *');
    for (const el of await lifted.all()) await expect(el).toHaveCSS('visibility', 'hidden');
    await expect(page.locator('.ks-figure-overlay .ks-knot.ks-moved')).toHaveCount(1);
    await page.mouse.up();
    await settle(page);
    await expect(page.locator('.ks-figure-overlay')).toBeHidden();
    // Nothing of the drag stays drawn: no overlay element is visible (a child with its own
    // visibility="visible" would show inside the hidden overlay).
    const shown = () =>
      page.evaluate(
        () =>
          [...document.querySelectorAll('.ks-figure-overlay *, .ks-figure-underlay *')].filter(
            (e) => getComputedStyle(e).visibility === 'visible',
          ).length,
      );
    expect(await shown()).toBe(0);
    const after = await box.screenshot({ path: `${shot}-after.png` });
    // The knot dragged (the nearest to the pointer) is the one selected and focused: on a dense
    // curve, not the neighbour whose touch target is on top.
    const moved = page.locator('.ks-figure .ks-knot.ks-moved');
    await expect(moved).toHaveClass(/ks-selected/);
    await expect(moved).toBeFocused();
    const id = Number((await moved.getAttribute('data-testid'))!.slice('knot-'.length));
    expect(Math.abs(id - k)).toBeLessThanOrEqual(k > 1000 ? 5 : 0);
    await page.keyboard.press('Escape'); // reset: still nothing of the drag left
    expect(await shown()).toBe(0);
    const share = await differingShare(page, during, after);
    console.log(`${name}: ${(100 * share).toFixed(3)}% of the figure's pixels differ`);
    expect(share).toBeLessThan(0.004);
  });
}
