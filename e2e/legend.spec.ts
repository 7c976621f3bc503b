import { expect, type Page, test } from '@playwright/test';
import { tool } from './helpers.ts';

// Issue 10, defect 5: the legend promises what is drawn. Every +, band, bar and decay mark is
// drawn (getComputedStyle, the browser's cascade) in the colour of the legend's swatch for the
// decade its value falls in — the value read from the tables' and plots' own hooks, the decade
// computed here — and no band is paler than its swatch.

/** The decade class of a value: < 10⁻³, 10⁻³–0.01, 0.01–0.1, 0.1–1, ≥ 1. */
const decade = (v: number) => {
  const a = Math.abs(v) * (1 + 1e-9);
  return a >= 1 ? 4 : a >= 0.1 ? 3 : a >= 0.01 ? 2 : a >= 1e-3 ? 1 : 0;
};

/** Computed paint of every element matching `selector`: its test id, value, stroke, fill, width, opacity. */
async function drawn(page: Page, selector: string) {
  return page.evaluate((sel) => {
    return [...document.querySelectorAll(sel)].map((el) => {
      const cs = getComputedStyle(el);
      let opacity = 1;
      for (let e: Element | null = el; e; e = e.parentElement)
        opacity *= Number(getComputedStyle(e).opacity);
      return {
        id: el.getAttribute('data-testid') ?? '',
        value: Number(el.getAttribute('data-value')),
        cls: [...el.classList].find((c) => c.startsWith('ks-enc-')) ?? '',
        stroke: cs.stroke,
        fill: cs.fill,
        width: cs.strokeWidth,
        opacity,
      };
    });
  }, selector);
}

for (const preset of ['fig2', 'fig3', 'letter-d'])
  test(`${preset}: marks, bands, bars and decay marks are drawn as the legend's swatches`, async ({
    page,
  }) => {
    await page.setViewportSize({ width: 1280, height: 800 });
    await page.goto(`/#preset=${preset}`);
    await expect(page.getByTestId('D-bar-6')).toBeAttached();
    const mark = await drawn(page, '[data-testid^="legend-mark-"]');
    const band = await drawn(page, '[data-testid^="legend-band-"]');
    const key = (list: typeof mark, c: number) => list.find((s) => s.id.endsWith(`-${c}`))!;
    // The five classes are five different colours.
    expect(new Set(mark.map((m) => m.stroke)).size).toBe(5);
    // Every + in the class of its m_i (Table 1's exact value), drawn as that class's swatch.
    const rows = await page.evaluate(() =>
      [...document.querySelectorAll('[data-testid^="m-"]')].map((r) => [
        Number(r.getAttribute('data-testid')!.slice(2)),
        Number(r.getAttribute('data-exact')),
      ]),
    );
    expect(rows.length).toBeGreaterThan(5);
    const plus = await drawn(page, '[data-testid^="ctrl-after-"]');
    for (const [i, m] of rows) {
      const p = plus.find((x) => x.id === `ctrl-after-${i}`)!;
      const c = decade(m!);
      expect(p.cls, p.id).toBe(`ks-enc-${c}`);
      expect([p.stroke, p.width], p.id).toEqual([key(mark, c).stroke, key(mark, c).width]);
    }
    // Every band opaque, in its D_i's class colour: the swatch's fill.
    const bands = await drawn(page, '.ks-figure path.ks-band');
    expect(bands.length).toBeGreaterThan(5);
    for (const b of bands) {
      const c = decade(b.value);
      expect(c).toBeGreaterThan(0);
      expect(b.stroke).toBe(key(band, c).fill);
      expect(b.opacity).toBe(1);
    }
    expect(key(band, 1).opacity).toBe(1);
    for (let c = 1; c < 5; c++) expect(key(band, c).fill).toBe(key(mark, c).stroke);
    // The bar chart's bars and the decay plot's marks are filled in the same classes.
    for (const bar of await drawn(page, '[data-testid^="D-bar-"]'))
      expect(bar.fill, bar.id).toBe(key(mark, decade(bar.value)).stroke);
    for (const point of await drawn(page, '[data-testid^="decay-point-"]'))
      expect(point.fill, point.id).toBe(key(mark, decade(point.value)).stroke);
    if (preset === 'fig2')
      await page.getByTestId('legend').screenshot({ path: 'e2e/screenshots/legend-fig2.png' });
  });

test('the Layers menu hides polygons, bands and the before-curve, and Save SVG leaves them out', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.goto('/#preset=fig2');
  await expect(page.locator('.ks-figure path.ks-band')).not.toHaveCount(0);
  await page.getByTestId('layers').click();
  for (const name of ['polygons', 'band', 'before'])
    await page.getByTestId(`layer-${name}`).uncheck();
  await page.getByTestId('layer-arrows').check();
  await expect(page.getByTestId('show-arrows')).toBeChecked();
  const display = await page.evaluate(() =>
    ['.ks-polygons', '.ks-bands', '.ks-curve-before'].map(
      (s) => getComputedStyle(document.querySelector(`.ks-figure ${s}`)!).display,
    ),
  );
  expect(display).toEqual(['none', 'none', 'none']);
  await page.getByTestId('figure').screenshot({ path: 'e2e/screenshots/layers-off-fig2.png' });
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    (await tool(page, 'export-svg')).click(),
  ]);
  const { readFileSync } = await import('node:fs');
  const svg = readFileSync((await download.path())!, 'utf8');
  const before = await page.getByTestId('curve-before').getAttribute('d');
  expect(svg).not.toContain(`d="${before}"`);
  // No band (an opaque stroke 8–14 px wide) and no polygon (0.8 px) in the file; ΔQ arrows are.
  expect(svg).not.toMatch(/stroke-width="(8|10|12|14)"/);
  expect(svg).not.toMatch(/stroke-width="0\.8"/);
  expect(svg).toMatch(/stroke-width="1\.2"/);
});

test('the legend says "Q₀ = Q₁: two in one place" only where the figure draws them as one', async ({
  page,
}) => {
  const qEntry = page.getByTestId('legend').locator('li > span', { hasText: 'control point Qᵢ' });
  await page.goto('/#preset=fig2');
  await expect(qEntry).toHaveText(/\(Q₀ = Q₁, Q₁₂ = Q₁₁: two in one place\)$/);
  // Natural ends: Q₀ = 2Q₁ − Q₂ is not Q₁; the switch takes the words away.
  await (await tool(page, 'end')).selectOption('natural');
  await expect(qEntry).toHaveText('control point Qᵢ, row i of Table 1');
  await page.goto('/#preset=fig3');
  await expect(qEntry).toHaveText('control point Qᵢ, row i of Table 1');
});
