import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { expect, test } from '@playwright/test';
import { PREVIEW_PORT } from '../playwright.config.ts';
import { shiftMultipliers } from '../src/spline/index.ts';
import type * as Testing from '../src/testing/index.ts';
import { expectRel, hostPage } from './helpers.ts';

// knotshift/testing (issue 28, item 9) as a tester gets it: the built dist/testing/index.js (npm
// test builds dist/ first), on the teaching page, an element of the course page and embed.html in
// a frame. Each claim is checked against the math (src/spline) or the element's own state.
const BASE = `http://127.0.0.1:${PREVIEW_PORT}`;
let knotshift: typeof Testing.knotshift;
const m = shiftMultipliers(12, 6, 'open');

test.beforeAll(async () => {
  ({ knotshift } = (await import(
    pathToFileURL(resolve('dist/testing/index.js')).href
  )) as typeof Testing);
});

/**
 * dragKnot rounds a move to whole pixels: within half a pixel on each axis. The figures here draw
 * 4.5 (the frame's) to about 10 CSS pixels per model unit.
 */
const TOL = 0.5 / 4.5 + 1e-9;

test('on the teaching page: dragKnot moves knot k by (dx, dy) model units; rows and parts', async ({
  page,
}) => {
  await page.goto('/#preset=fig2');
  const w = knotshift(page);
  await w.waitForPart('table1');
  await w.waitForPart('decay');
  const [x0, y0] = await w.knotAt(6);
  await w.dragKnot(6, 4, -3);
  const [x1, y1] = await w.knotAt(6);
  expect(Math.abs(x1 - x0 - 4), `dx ${x1 - x0}`).toBeLessThan(TOL);
  expect(Math.abs(y1 - y0 + 3), `dy ${y1 - y0}`).toBeLessThan(TOL);
  const row = await w.row('m', 6);
  expect(row.exact).toBe(m[6]);
  expect(row.printed).not.toBeNull();
  expect((await w.controlPoints('after')).length).toBe(13);
  await expect(w.waitForPart('nope')).rejects.toThrow(/no part "nope" \(one of figure, table1/);
  await expect(w.state()).rejects.toThrow(/teaching page keeps its state in its address/);
});

test('on an element and in a frame: the state, the knot and every control point agree with the math', async ({
  page,
}) => {
  await page.goto(`${BASE}/course.html`);
  const en = knotshift(page, '#demo-en');
  await en.waitForPart('table1');
  const ja = await knotshift(page, '#demo-ja').state();
  await en.dragKnot(6, -2, 3, { steps: 6 });
  const s = await en.state();
  expect(s.k).toBe(6);
  expect(Math.abs(s.d[0] + 2)).toBeLessThan(TOL);
  expect(Math.abs(s.d[1] - 17)).toBeLessThan(TOL); // the preset's 14, and 3
  // The knot's hook is its place before the move plus d (knots in paper order from P_1).
  const [kx, ky] = await en.knotAt(6);
  expectRel(kx, s.knots[5]![0] + s.d[0], 1e-12, 'knot x');
  expectRel(ky, s.knots[5]![1] + s.d[1], 1e-12, 'knot y');
  const before = await en.controlPoints('before');
  const after = await en.controlPoints('after');
  after.forEach(([x, y], i) => {
    expectRel(x, before[i]![0] + m[i]! * s.d[0], 1e-9, `Q${i} x`);
    expectRel(y, before[i]![1] + m[i]! * s.d[1], 1e-9, `Q${i} y`);
  });
  // The other element on the page is another widget: untouched.
  expect(await knotshift(page, '#demo-ja').state()).toEqual(ja);

  // embed.html in a sandboxed frame (Fig. 3, closed): found by its frame, dragged through the page.
  const frame = page.frame({ url: /\/embed\.html\?/ })!;
  const framed = knotshift(frame);
  await framed.waitForPart('table1');
  const f0 = await framed.state();
  await framed.dragKnot(f0.k!, 1, 1);
  const f1 = await framed.state();
  expect(Math.abs(f1.d[0] - f0.d[0] - 1)).toBeLessThan(TOL);
  expect(Math.abs(f1.d[1] - f0.d[1] - 1)).toBeLessThan(TOL);
});

test('dragKnot waits for a page still laying out: content growing above the widget does not bend the drag', async ({
  page,
}) => {
  // A course page whose banner grows for 1.5 s, as a lazy part of a widget above this one does
  // (CI met it on course.html: the frame's dy came out 4.3 model units short).
  await hostPage(
    page,
    `${BASE}/shifting.html`,
    `<div id="banner" style="height:0"></div>
<knot-shift-demo preset="fig2" panels="figure,table1"></knot-shift-demo>`,
  );
  await page.goto(`${BASE}/shifting.html`);
  const w = knotshift(page);
  await w.waitForPart('table1');
  const s0 = await w.state();
  await page.evaluate(() => {
    const banner = document.getElementById('banner')!;
    let h = 0;
    const grow = setInterval(() => {
      h += 2;
      banner.style.height = `${h}px`;
      if (h >= 60) clearInterval(grow);
    }, 50);
  });
  await w.dragKnot(6, 2, -2);
  const s1 = await w.state();
  expect(Math.abs(s1.d[0] - s0.d[0] - 2)).toBeLessThan(TOL);
  expect(Math.abs(s1.d[1] - s0.d[1] + 2)).toBeLessThan(TOL);
});
