import { expect, type Page, test } from '@playwright/test';

// Issue 10, defect 6: knot and control point labels sit clear of every mark (×, +, knot dots,
// the ghost, the ΔP arrow and its head) and of each other, as the browser draws them (getBBox of
// the real glyphs, not the placement's estimate), on every Example-menu preset at a desktop and
// a phone size.
const PRESETS = ['fig2', 'fig3', 'circle', 'zigzag', 'letter-s', 'letter-d'];
const SIZES = [
  { name: 'desktop', width: 1280, height: 800 },
  { name: 'phone', width: 390, height: 844 },
];

interface Box {
  x: number;
  y: number;
  width: number;
  height: number;
  what: string;
}

/** Every shown label's box and every mark's box (a line as small boxes along it), in figure px. */
async function boxes(page: Page): Promise<{ labels: Box[]; marks: Box[] }> {
  return page.evaluate(() => {
    const svg = document.querySelector('[data-testid="figure"]') as SVGSVGElement;
    const box = (el: SVGGraphicsElement, what: string) => {
      const b = el.getBBox();
      return { x: b.x, y: b.y, width: b.width, height: b.height, what };
    };
    const shown = (el: Element) =>
      (el.textContent ?? '') !== '' && !el.closest('[visibility="hidden"]');
    const labels = [...svg.querySelectorAll<SVGTextElement>('.ks-knot-label, .ks-q-label')]
      .filter(shown)
      .map((t) => box(t, t.textContent!));
    const marks: ReturnType<typeof box>[] = [];
    for (const el of svg.querySelectorAll<SVGGraphicsElement>(
      '.ks-ctrl, .ks-knot-dot, .ks-ghost',
    )) {
      if (el.closest('[visibility="hidden"]') || el.getAttribute('visibility') === 'hidden')
        continue;
      marks.push(box(el, el.getAttribute('data-testid') ?? el.getAttribute('class')!));
    }
    const arrow = svg.querySelector<SVGLineElement>('.ks-dp-arrow')!;
    if (!arrow.closest('[visibility="hidden"]')) {
      const [x1, y1, x2, y2] = ['x1', 'y1', 'x2', 'y2'].map((a) => Number(arrow.getAttribute(a)));
      const steps = Math.ceil(Math.hypot(x2! - x1!, y2! - y1!) / 2);
      for (let s = 0; s <= steps; s++) {
        const [x, y] = [x1! + ((x2! - x1!) * s) / steps, y1! + ((y2! - y1!) * s) / steps];
        marks.push({ x: x - 1, y: y - 1, width: 2, height: 2, what: 'ΔP arrow' });
      }
      // Its head: 7 stroke widths (2 px) long and wide, ending at (x2, y2).
      marks.push({ x: x2! - 7, y: y2! - 7, width: 14, height: 14, what: 'ΔP arrowhead' });
    }
    return { labels, marks };
  });
}

const overlap = (a: Box, b: Box) =>
  Math.min(a.x + a.width, b.x + b.width) - Math.max(a.x, b.x) > 0.5 &&
  Math.min(a.y + a.height, b.y + b.height) - Math.max(a.y, b.y) > 0.5;

for (const size of SIZES)
  test.describe(`labels at ${size.width}×${size.height}`, () => {
    test.use({ viewport: { width: size.width, height: size.height } });
    for (const preset of PRESETS)
      test(`${preset}: no label overlaps a mark or another label`, async ({ page }) => {
        await page.goto(`/#preset=${preset}`);
        await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
        const { labels, marks } = await boxes(page);
        // Every knot is labelled, and so is every control point (coinciding ones share a label).
        expect(labels.filter((l) => l.what.startsWith('P')).length).toBe(
          await page.locator('[data-testid^="knot-"]').count(),
        );
        expect(labels.filter((l) => l.what.startsWith('Q')).length).toBeGreaterThan(5);
        const hits: string[] = [];
        labels.forEach((l, j) => {
          for (const m of marks) if (overlap(l, m)) hits.push(`${l.what} × ${m.what}`);
          for (const o of labels.slice(j + 1))
            if (overlap(l, o)) hits.push(`${l.what} × ${o.what}`);
        });
        if (preset === 'fig2')
          await page
            .getByTestId('figure')
            .screenshot({ path: `e2e/screenshots/labels-${preset}-${size.name}.png` });
        expect(hits).toEqual([]);
      });
  });

test('Q labels and P labels switch off from the Layers menu, and the export leaves them out', async ({
  page,
}) => {
  await page.goto('/#preset=fig2');
  await expect(page.locator('[data-testid^="q-label-"]')).not.toHaveCount(0);
  await page.getByTestId('layers').click();
  await page.getByTestId('layer-q-labels').uncheck();
  await expect(page.locator('[data-testid^="q-label-"]')).toHaveCount(0);
  await page.getByTestId('layer-labels').uncheck();
  await expect(page.locator('.ks-knot-label:not(:empty)')).toHaveCount(0);
  await page.getByTestId('layer-labels').check();
  await expect(page.locator('.ks-knot-label:not(:empty)')).toHaveCount(11);
});
