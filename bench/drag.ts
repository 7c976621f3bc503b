// npm run bench:drag — headless Chromium drags one knot with 300 pointermoves on curves of 100,
// 1,000, 10,000 and 100,000 knots and prints the median and p95 time from each pointermove to the next
// painted frame; then the same drag on a JSXGraph board with as many points and its spline.
// A program, not a test: the machine is shared and noisy, so compare the ratio of one run.
//
// Two clocks. "dispatch": from the page receiving the pointermove (its first listener) to the
// frame painted after it — the page's own work, which the targets are about. "event": from the
// event's timeStamp, which adds the browser's wait to dispatch it: Chromium delivers mousemoves
// aligned to the next frame, so this includes up to a frame of waiting that no page can shorten.
// An empty page measured in the same run gives the floor of both.
import { chromium, type Page } from '@playwright/test';
import { createServer } from 'vite';
import { CHROMIUM_ARGS, chromiumPath } from '../playwright.config.ts';
import { median, percentile } from './measure.ts';

const MOVES = 300;
const SIZES = [100, 1000, 10000, 100000];
/** How long a page may take to open (100,000 knots took about two minutes before issue 14). */
const OPEN_TIMEOUT = 240_000;
/** The longest one drag may take; the frames printed say how many moves it got to. */
const DRAG_BUDGET = 60_000;

interface Latencies {
  dispatch: number[];
  event: number[];
}

/** Records, for every pointermove, the time until the frame after it has been painted. */
async function instrument(page: Page): Promise<void> {
  await page.evaluate(() => {
    const w = window as unknown as { latencies: Latencies };
    w.latencies = { dispatch: [], event: [] };
    // On window, capturing: the first listener of all, before d3-drag's and the page's own.
    window.addEventListener(
      'pointermove',
      (e) => {
        const [dispatched, created] = [performance.now(), e.timeStamp];
        // rAF runs before the paint; a task queued from it runs after that paint.
        requestAnimationFrame(() =>
          setTimeout(() => {
            const now = performance.now();
            w.latencies.dispatch.push(now - dispatched);
            w.latencies.event.push(now - created);
          }, 0),
        );
      },
      { capture: true },
    );
  });
}

async function drag(page: Page, x: number, y: number): Promise<Latencies> {
  await instrument(page);
  await page.mouse.move(x, y);
  await page.mouse.down();
  // A budget, so a board taking seconds per frame (JSXGraph at 100,000) ends with fewer frames.
  const end = Date.now() + DRAG_BUDGET;
  for (let s = 1; s <= MOVES && Date.now() < end; s++)
    await page.mouse.move(x + (s % 60) * 0.5, y - s * 0.3);
  await page.mouse.up();
  await page.waitForTimeout(100);
  return page.evaluate(() => {
    const l = (window as unknown as { latencies: Latencies }).latencies;
    return { dispatch: l.dispatch.slice(1), event: l.event.slice(1) };
  });
}

function knotsLink(count: number): string {
  const pts: string[] = [];
  for (let j = 0; j < count; j++) {
    const x = (100 * j) / (count - 1);
    pts.push(`${x.toFixed(4)},${(50 + 18 * Math.sin(x / 8)).toFixed(4)}`);
  }
  return `curve=open&knots=${pts.join(';')}&k=${count >> 1}`;
}

// No HMR and every dependency bundled up front, so nothing reloads a page in the middle of a drag.
const server = await createServer({
  server: { host: '127.0.0.1', port: 0, hmr: false },
  optimizeDeps: {
    include: [
      'jsxgraph',
      'd3-selection',
      'd3-drag',
      'd3-shape',
      'd3-scale',
      'd3-axis',
      'd3-format',
    ],
  },
  logLevel: 'error',
});
await server.listen();
const address = server.httpServer!.address() as { port: number };
const base = `http://127.0.0.1:${address.port}`;
const browser = await chromium.launch({
  executablePath: chromiumPath(),
  // Frames as fast as the work allows, so the figure measures the page's work, not vsync waits.
  args: [...CHROMIUM_ARGS, '--disable-frame-rate-limit', '--disable-gpu-vsync'],
});
let page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
type Row = { median: number; p95: number; eventMedian: number; eventP95: number };
const results: Record<string, Record<number, Row>> = { knotshift: {}, jsxgraph: {} };
const ms = (v: number) => v.toFixed(2).padStart(7);
const row = (who: string, n: number, lat: Latencies) => {
  const r = {
    median: median(lat.dispatch),
    p95: percentile(lat.dispatch, 95),
    eventMedian: median(lat.event),
    eventP95: percentile(lat.event, 95),
  };
  if (who !== 'empty page') results[who]![n] = r;
  const what = who === 'empty page' ? '' : `${String(n).padStart(6)} knots`;
  console.log(
    `${who.padEnd(10)} ${what.padEnd(12)}  dispatch: median ${ms(r.median)} ms  p95 ${ms(r.p95)} ms   event: median ${ms(r.eventMedian)} ms  p95 ${ms(r.eventP95)} ms  (${lat.dispatch.length} frames)`,
  );
};

// Warm up: Vite optimises dependencies on the first visit and may reload the page once.
for (const url of [`${base}/#${knotsLink(100)}`, `${base}/bench/jsxgraph.html?n=10`]) {
  await page.goto(url);
  await page.waitForTimeout(3000);
}
console.log(`pointermove → next painted frame, ${MOVES} moves per drag`);
// The floor: the same drag over a page that only moves a box.
await page.goto(`${base}/bench/empty.html`);
row('empty page', 0, await drag(page, 60, 300));
for (const n of SIZES) {
  // The query forces a fresh document; 'commit', since a big curve may open after the load event.
  await page.goto(`${base}/?n=${n}#${knotsLink(n)}`, { waitUntil: 'commit' });
  const dot = page.getByTestId(`knot-${n >> 1}`).locator('.ks-knot-dot');
  try {
    await dot.waitFor({ timeout: OPEN_TIMEOUT });
  } catch {
    console.log(
      `knotshift  ${String(n).padStart(6)} knots  skipped: the page did not open in ${OPEN_TIMEOUT / 1000} s`,
    );
    await page.close();
    page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
    continue;
  }
  // Let the rest of the opening finish: this runs only once the page is free, then waits a frame.
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 500))));
  const box = (await dot.boundingBox())!;
  row('knotshift', n, await drag(page, box.x + box.width / 2, box.y + box.height / 2));
}
for (const n of SIZES) {
  await page.goto(`${base}/bench/jsxgraph.html?n=${n}`, { waitUntil: 'commit' });
  try {
    await page.waitForFunction(() => 'benchTarget' in window, undefined, {
      timeout: OPEN_TIMEOUT,
    });
  } catch {
    console.log(
      `jsxgraph   ${String(n).padStart(6)} knots  skipped: the board was not built in ${OPEN_TIMEOUT / 1000} s`,
    );
    // The page is still building the board: close it rather than navigate it.
    await page.close();
    page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
    continue;
  }
  const [x, y] = await page.evaluate(
    () => (window as unknown as { benchTarget: [number, number] }).benchTarget,
  );
  row('jsxgraph', n, await drag(page, x, y));
}
for (const n of SIZES) {
  const k = results.knotshift![n];
  const j = results.jsxgraph![n];
  if (!k || !j) continue;
  console.log(
    `n = ${String(n).padStart(5)}: knotshift is ${(j.median / k.median).toFixed(1)}× faster by median, ${(j.p95 / k.p95).toFixed(1)}× by p95 (dispatch); ${(j.eventMedian / k.eventMedian).toFixed(1)}× and ${(j.eventP95 / k.eventP95).toFixed(1)}× (event)`,
  );
}
const big = results.knotshift![100000];
if (SIZES.includes(100000))
  console.log(
    `target (issue 14): p95 dispatch → paint within 16 ms at 100,000 knots: ${big ? `${big.p95 <= 16 ? 'pass' : 'FAIL'} (${big.p95.toFixed(2)} ms)` : 'FAIL (the page did not open)'}`,
  );
await browser.close();
await server.close();
