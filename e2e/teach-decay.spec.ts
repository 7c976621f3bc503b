import { readFileSync } from 'node:fs';
import AxeBuilder from '@axe-core/playwright';
import { expect, type Page, test } from '@playwright/test';
import { evaluate } from '../src/spline/index.ts';
import { finger, knotAt, type Pt, phonePage, screenOf, settle, tool } from './helpers.ts';

// Issue 12 §3: the decay in the figure itself. On the page's first preset (the paper's Fig. 2,
// knot 6 moved): the segments' Dᵢ labels, the ×1 / ×10 / ×100 magnifier (by mouse, touch and
// keyboard; the dragged knot stays under the pointer and every hook keeps its true values) and
// the decay plot beside the figure at 1440 × 900.

/** The Béziers of a path d3's curveBasisOpen wrote (M, then one C per segment), in the svg's px. */
function beziers(d: string): Pt[][] {
  const nums = (d.match(/-?\d+(?:\.\d+)?(?:e-?\d+)?/g) ?? []).map(Number);
  const out: Pt[][] = [];
  for (let at = 2; at + 6 <= nums.length; at += 6)
    out.push([-2, 0, 2, 4].map((o) => [nums[at + o]!, nums[at + o + 1]!] as Pt));
  return out;
}

/** A Bézier's point at t. */
function bezierAt(p: Pt[], t: number): Pt {
  const w = [(1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t * t * (1 - t), t ** 3];
  return [0, 1].map((c) => w.reduce((sum, wj, j) => sum + wj * p[j]![c]!, 0)) as Pt;
}

/**
 * Fig. 2's magnified curve (k = 6, open n = 12), against the rule read from the hooks: Q_5, Q_6,
 * Q_7 true, every other control point before + f·ΔQ with f = M, but no farther from its place
 * than the farthest true move (max |ΔQ|), the curve drawn from them (d3's curveBasisOpen: one
 * Bézier per segment, each evaluate() of that segment, in px from two knots' hooks and dots).
 * Returns the largest miss in px and the largest true |ΔQ| in px (so a test sees it is not 0).
 */
async function magnifiedMiss(page: Page, factor: number): Promise<[number, number]> {
  const got = await page.evaluate(() => {
    const pts = (p: string) =>
      [...document.querySelectorAll(`[data-testid^="${p}"]`)]
        .map((el) => [
          Number(el.getAttribute('data-testid')!.slice(p.length)),
          Number(el.getAttribute('data-x')),
          Number(el.getAttribute('data-y')),
        ])
        .sort((a, b) => a[0]! - b[0]!);
    const dot = (k: number) => {
      const g = document.querySelector(`[data-testid="knot-${k}"]`)!;
      const c = g.querySelector('.ks-knot-dot')!;
      return ['data-x', 'data-y']
        .map((a) => Number(g.getAttribute(a)))
        .concat(['cx', 'cy'].map((a) => Number(c.getAttribute(a))));
    };
    return {
      before: pts('ctrl-before-'),
      after: pts('ctrl-after-'),
      a: dot(1),
      b: dot(11),
      d: document.querySelector('.ks-mag-curve')!.getAttribute('d') ?? '',
    };
  });
  const k = 6;
  const total = got.before.length;
  expect(total).toBe(13);
  const [ax, ay, acx, acy] = got.a as [number, number, number, number];
  const s = (got.b[2]! - acx) / (got.b[0]! - ax);
  const dq = got.after.map((q, i) =>
    Math.hypot(q[1]! - got.before[i]![1]!, q[2]! - got.before[i]![2]!),
  );
  const largest = Math.max(...dq);
  const q = new Float64Array(2 * total);
  for (let i = 0; i < total; i++) {
    const twin = Math.min(Math.max(i, 1), total - 2); // Q_0 = Q_1, Q_n = Q_{n−1}
    const f =
      Math.abs(twin - k) <= 1
        ? 1
        : dq[i]! > 0
          ? Math.max(1, Math.min(factor, largest / dq[i]!))
          : 1;
    for (const c of [1, 2])
      q[2 * i + c - 1] = got.before[i]![c]! + f * (got.after[i]![c]! - got.before[i]![c]!);
  }
  const drawn = beziers(got.d);
  expect(drawn).toHaveLength(10);
  let miss = 0;
  drawn.forEach((p, j) => {
    for (const t of [0, 0.25, 0.5, 0.8, 1]) {
      const e = evaluate(q, 'open', j + 1, t);
      const [bx, by] = bezierAt(p, t);
      miss = Math.max(miss, Math.hypot(bx - (acx + s * (e.x - ax)), by - (acy - s * (e.y - ay))));
    }
  });
  return [miss, largest * s];
}

/** Each label's id (segment index), data-value, text and whether it is shown. */
async function segmentLabels(page: Page) {
  return page.evaluate(() =>
    [...document.querySelectorAll('[data-testid^="segment-label-"]')].map((el) => ({
      i: Number(el.getAttribute('data-testid')!.slice('segment-label-'.length)),
      value: Number(el.getAttribute('data-value')),
      text: el.textContent,
      shown: el.getAttribute('data-shown') === 'true',
    })),
  );
}

/** Table 2's exact Dᵢ, by segment, from its rows' hooks. */
async function table2(page: Page): Promise<Map<number, number>> {
  const rows = await page.evaluate(() =>
    [...document.querySelectorAll('tr[data-testid^="D-"]')].map((tr) => [
      Number(tr.getAttribute('data-testid')!.slice(2)),
      Number(tr.getAttribute('data-exact')),
    ]),
  );
  return new Map(rows as [number, number][]);
}

/** CSS px per model unit, from two knots' dots on screen and their hooks. */
async function pxPerUnit(page: Page, a: number, b: number): Promise<number> {
  const [sa, sb] = [await screenOf(page, a), await screenOf(page, b)];
  const [ma, mb] = [await knotAt(page, a), await knotAt(page, b)];
  return Math.hypot(sb[0] - sa[0], sb[1] - sa[1]) / Math.hypot(mb[0] - ma[0], mb[1] - ma[1]);
}

async function open(page: Page, width = 1280, height = 800): Promise<void> {
  await page.setViewportSize({ width, height });
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  // The magnify part is a chunk of its own: slow to come on a busy machine.
  await expect(page.getByTestId('segment-label-5')).toBeAttached({ timeout: 30_000 });
}

test('Fig. 2: the segments show Dᵢ / D_max of Table 2, clear of the P and Q labels', async ({
  page,
}) => {
  await open(page);
  const D = await table2(page);
  const max = Math.max(...D.values());
  const labels = await segmentLabels(page);
  expect(labels.map((l) => l.i).sort((a, b) => a - b)).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9, 10]);
  for (const l of labels) {
    expect(l.value).toBe(D.get(l.i));
    expect(l.text).toBe(`${Number(((100 * D.get(l.i)!) / max).toPrecision(2))} %`);
  }
  // What a person reads going out from knot 6: 100 %, 14 %, 3.7 %, 0.99 %, 0.28 %.
  const text = new Map(labels.map((l) => [l.i, l.text]));
  expect([6, 7, 8, 9, 10].map((i) => text.get(i))).toEqual([
    '100 %',
    '14 %',
    '3.7 %',
    '0.99 %',
    '0.28 %',
  ]);
  expect(labels.filter((l) => l.shown).length).toBeGreaterThanOrEqual(8);
  // As the browser draws them: no shown segment label's glyphs cover a P or Q label's.
  const overlaps = await page.evaluate(() => {
    const svg = document.querySelector('[data-testid="figure"]') as SVGSVGElement;
    // In the svg's frame: a knot's label is drawn in its handle's translated group.
    const box = (el: SVGGraphicsElement) => {
      const b = el.getBBox();
      const m = svg.getScreenCTM()!.inverse().multiply(el.getScreenCTM()!);
      return { x: b.x + m.e, y: b.y + m.f, width: b.width, height: b.height };
    };
    const pq = [...svg.querySelectorAll<SVGTextElement>('.ks-knot-label, .ks-q-label')]
      .filter((t) => t.textContent !== '' && !t.closest('[visibility="hidden"]'))
      .map((t) => [t.textContent, box(t)] as const);
    const segs = [...svg.querySelectorAll<SVGTextElement>('.ks-seg-label[data-shown="true"]')];
    const out: string[] = [];
    for (const s of segs) {
      const a = box(s);
      for (const [name, b] of pq) {
        const w = Math.min(a.x + a.width, b.x + b.width) - Math.max(a.x, b.x);
        const h = Math.min(a.y + a.height, b.y + b.height) - Math.max(a.y, b.y);
        if (w > 0.5 && h > 0.5) out.push(`${s.textContent} over ${name}`);
      }
    }
    return out;
  });
  expect(overlaps).toEqual([]);
});

test('×10 by keyboard draws the change ×10 beyond k ± 1; curve-after and the knots keep their true data', async ({
  page,
}) => {
  await open(page);
  const trueD = await page.getByTestId('curve-after').getAttribute('d');
  const knot6 = await knotAt(page, 6);
  const q7 = await page.getByTestId('ctrl-after-7').getAttribute('data-y');
  await expect(page.getByTestId('magnify-1')).toBeChecked();
  await page.getByTestId('magnify-1').focus();
  await page.keyboard.press('ArrowRight');
  await expect(page.getByTestId('magnify-10')).toBeChecked();
  await expect(page.getByTestId('magnify-badge')).toHaveText('change ×10');
  await expect(page.getByTestId('magnify-note')).toContainText('×10');
  const [miss, change] = await magnifiedMiss(page, 10);
  expect(change).toBeGreaterThan(10); // knot 6 moved 14 units: Q_6 tens of px
  expect(miss).toBeLessThan(0.1); // the paths' and hooks' rounding
  // The true figure is there, unseen, with its true hooks.
  expect(await page.getByTestId('curve-after').getAttribute('d')).toBe(trueD);
  await expect(page.getByTestId('curve-after')).toBeHidden();
  expect(await knotAt(page, 6)).toEqual(knot6);
  expect(await page.getByTestId('ctrl-after-7').getAttribute('data-y')).toBe(q7);
  await expect(page.getByTestId('knot-6').locator('.ks-knot-dot')).toBeVisible();
  // ×100, then back to ×1 by keys.
  await page.keyboard.press('ArrowRight');
  await expect(page.getByTestId('magnify-100')).toBeChecked();
  expect((await magnifiedMiss(page, 100))[0]).toBeLessThan(1);
  await page.keyboard.press('ArrowRight'); // wraps to ×1, as radio groups do
  await expect(page.getByTestId('magnify-1')).toBeChecked();
  await expect(page.getByTestId('curve-after')).toBeVisible();
  await expect(page.getByTestId('magnify-badge')).toHaveText('');
});

for (const [name, width, height] of [
  ['desktop', 1280, 800],
  ['phone', 390, 844],
] as const)
  test(`×100 (${name}): every drawn segment meets the figure, each % label is anchored on its own drawn segment`, async ({
    page,
  }) => {
    await open(page, width, height);
    await page.getByTestId('magnify-100').check();
    await expect(page.getByTestId('magnify-badge')).toHaveText('change ×100');
    const got = await page.evaluate(() => {
      const svg = document.querySelector<SVGSVGElement>('[data-testid="figure"]')!;
      const [, , w, h] = svg.getAttribute('viewBox')!.split(' ').map(Number);
      return {
        w: w!,
        h: h!,
        d: document.querySelector('.ks-mag-curve')!.getAttribute('d') ?? '',
        labels: [...document.querySelectorAll('.ks-seg-label')].map((el) => ({
          i: Number(el.getAttribute('data-testid')!.slice('segment-label-'.length)),
          x: Number(el.getAttribute('data-anchor-x')),
          y: Number(el.getAttribute('data-anchor-y')),
        })),
      };
    });
    // Fig. 2's n = 12: one Bézier per segment 1 … 10, in order.
    const drawn = beziers(got.d);
    expect(drawn).toHaveLength(10);
    const outside: number[] = [];
    drawn.forEach((p, j) => {
      const pts = Array.from({ length: 41 }, (_, s) => bezierAt(p, s / 40));
      const xs = pts.map((v) => v[0]);
      const ys = pts.map((v) => v[1]);
      if (
        Math.max(...xs) < 0 ||
        Math.min(...xs) > got.w ||
        Math.max(...ys) < 0 ||
        Math.min(...ys) > got.h
      )
        outside.push(j + 1);
    });
    expect(outside).toEqual([]);
    expect(got.labels.map((l) => l.i).sort((a, b) => a - b)).toEqual([
      1, 2, 3, 4, 5, 6, 7, 8, 9, 10,
    ]);
    for (const l of got.labels) {
      // At t = ½ of its own segment as drawn: d3's Bézier of a B-spline segment keeps its t.
      const mid = bezierAt(drawn[l.i - 1]!, 0.5);
      expect(Math.hypot(l.x - mid[0], l.y - mid[1]), `label ${l.i}`).toBeLessThan(0.05);
    }
    // The magnified curve goes through the moved knot (Q_5, Q_6, Q_7 true): segment 6 starts there.
    const knot = await page.evaluate(() => {
      const c = document.querySelector('[data-testid="knot-6"] .ks-knot-dot')!;
      return [Number(c.getAttribute('cx')), Number(c.getAttribute('cy'))];
    });
    const start = drawn[5]![0]!;
    expect(Math.hypot(start[0] - knot[0]!, start[1] - knot[1]!)).toBeLessThan(0.05);
  });

test('a mouse drag with ×10: the knot stays under the pointer, every number stays true', async ({
  page,
}) => {
  await open(page);
  await page.getByTestId('magnify-10').check();
  const s = await pxPerUnit(page, 1, 11);
  const p0 = await knotAt(page, 6);
  const [x, y] = await screenOf(page, 6);
  const [dx, dy] = [24, 30];
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx, y + dy, { steps: 10 });
  await settle(page);
  // Mid-drag, in the overlays: the knot under the pointer, the magnified window following it.
  const [mx, my] = await screenOf(page, 6);
  expect(Math.hypot(mx - x - dx, my - y - dy)).toBeLessThan(1);
  await expect(page.locator('.ks-figure-overlay .ks-curve-after')).toBeHidden();
  await page.mouse.up();
  await settle(page);
  const p1 = await knotAt(page, 6);
  expect(Math.hypot((p1[0] - p0[0]) * s - dx, -(p1[1] - p0[1]) * s - dy)).toBeLessThan(1);
  // The labels keep Table 2's D (a unit move's), the magnified curve the new move's ×10.
  const D = await table2(page);
  for (const l of await segmentLabels(page)) expect(l.value).toBe(D.get(l.i));
  expect((await magnifiedMiss(page, 10))[0]).toBeLessThan(0.1);
});

test('a touch drag with ×100 on a phone: the knot stays under the finger', async ({ browser }) => {
  const { context, page } = await phonePage(browser);
  const touch = await finger(page);
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await page.getByTestId('magnify-100').tap();
  await expect(page.getByTestId('magnify-100')).toBeChecked();
  await page.locator('.ks-figure').scrollIntoViewIfNeeded();
  await settle(page);
  const s = await pxPerUnit(page, 1, 11);
  const p0 = await knotAt(page, 6);
  const [x, y] = await screenOf(page, 6);
  const [dx, dy] = [16, -20];
  await touch('touchStart', x, y);
  for (let i = 1; i <= 6; i++) await touch('touchMove', x + (dx * i) / 6, y + (dy * i) / 6);
  await settle(page);
  const [mx, my] = await screenOf(page, 6);
  expect(Math.hypot(mx - x - dx, my - y - dy)).toBeLessThan(1);
  await touch('touchEnd', x + dx, y + dy);
  await settle(page);
  const p1 = await knotAt(page, 6);
  expect(Math.hypot((p1[0] - p0[0]) * s - dx, -(p1[1] - p0[1]) * s - dy)).toBeLessThan(1);
  expect((await magnifiedMiss(page, 100))[0]).toBeLessThan(1);
  await context.close();
});

test('at 1440 × 900 the decay plot is beside the figure, in the first screen', async ({ page }) => {
  await open(page, 1440, 900);
  const plot = (await page.locator('[part="decay"]').boundingBox())!;
  const figure = (await page.getByTestId('figure').boundingBox())!;
  expect(plot.y).toBeGreaterThanOrEqual(0);
  expect(plot.y + plot.height).toBeLessThanOrEqual(900);
  expect(plot.x + plot.width).toBeLessThanOrEqual(1440);
  expect(plot.x).toBeGreaterThanOrEqual(figure.x + figure.width); // beside, not over it
  await expect(page.locator('[part="decay"] svg').first()).toBeVisible();
  // The differences plot in the same column, under it (the figure's column is the figure's,
  // which stays in view as the parts beside it are read: issue 22).
  const differences = (await page.locator('[part="differences"]').boundingBox())!;
  expect(differences.y).toBeGreaterThanOrEqual(plot.y + plot.height);
  expect(differences.x).toBeGreaterThanOrEqual(figure.x + figure.width);
  // Narrower: back under the tables, in its own row with the differences plot, as before.
  await page.setViewportSize({ width: 1280, height: 800 });
  await expect(page.locator('.ks-plots > [part="decay"]')).toBeAttached();
  const tables = (await page.locator('.ks-tables').boundingBox())!;
  const below = (await page.locator('[part="decay"]').boundingBox())!;
  expect(below.y).toBeGreaterThanOrEqual(tables.y + tables.height);
});

for (const [name, width, height] of [
  ['desktop', 1280, 800],
  ['phone', 390, 844],
] as const)
  test(`magnified ×10 (${name}) has no serious or critical accessibility violation`, async ({
    page,
  }) => {
    await open(page, width, height);
    await page.getByTestId('magnify-10').check();
    await expect(page.getByTestId('magnify-badge')).toHaveText('change ×10');
    const results = await new AxeBuilder({ page }).analyze();
    const bad = results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
    expect(bad.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`)).toEqual(
      [],
    );
  });

test('Save SVG draws what is shown: the segment labels, and ×10’s magnified curve', async ({
  page,
}) => {
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  const saveSvg = async () => {
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      (await tool(page, 'export-svg')).click(),
    ]);
    return readFileSync((await download.path())!, 'utf8');
  };
  const plain = await saveSvg();
  for (const text of ['>100 %<', '>14 %<', '>3.7 %<']) expect(plain).toContain(text);
  expect(plain).not.toContain('#00785a'); // ×1: no magnified drawing, not even empty paths
  await page.getByTestId('magnify-10').check();
  const magnified = await saveSvg();
  expect(magnified).toMatch(/<path d="M[^"]+" fill="none" stroke="#00785a"/);
  expect(magnified).toContain('×10');
});
