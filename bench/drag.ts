// npm run bench:drag [-- --rounds 3 --sizes 100,1000,10000,100000 --no-build] — headless Chromium
// drags one knot with 300 pointermoves on curves of 100, 1,000, 10,000 and 100,000 knots of the
// built site (dist/, as a teacher hosts it; rebuilt first unless --no-build and dist/ exists), and
// the same drag over an empty page and over a JSXGraph board with as many points and its spline
// (both production bundles, bench/site.ts). It prints, per round and then as the median of the
// rounds, the median and p95 time from each pointermove to the next painted frame, and issue 23's
// targets, each `ok` or `FAIL (value)`. A program, not a test: the machine is shared and noisy,
// so the rounds are interleaved (empty page, knotshift, JSXGraph, again) and their medians compared.
//
// Two clocks. "dispatch": from the page receiving the pointermove (its first listener) to the
// frame painted after it — the page's own work. "event": from the event's timeStamp, which adds
// the browser's wait to dispatch it: Chromium delivers mousemoves aligned to the next frame, so
// this includes up to a frame of waiting that no page can shorten, and moves that queue behind
// slow frames. The empty page gives the floor of both.
import { type Browser, chromium, type Page } from '@playwright/test';
import { CHROMIUM_ARGS, chromiumPath } from '../playwright.config.ts';
import { cdpMouse } from './input.ts';
import { median, percentile } from './measure.ts';
import { benchSite } from './site.ts';

const arg = (name: string) => {
  const i = process.argv.indexOf(`--${name}`);
  return i < 0 ? undefined : process.argv[i + 1];
};
const ROUNDS = Number(arg('rounds') ?? 3);
const SIZES = (arg('sizes') ?? '100,1000,10000,100000').split(',').map(Number);
const MOVES = 300;
/** How long a page may take to open (100,000 knots took about two minutes before issue 14). */
const OPEN_TIMEOUT = 240_000;
/** The longest one drag may take; the frames printed say how many moves it got to. */
const DRAG_BUDGET = 60_000;
/**
 * JSXGraph takes 0.6 s a frame at 10,000 points and 6.5 s at 100,000: those boards are dragged in
 * the first round only, with this budget (the targets compare with JSXGraph at 100 only).
 */
const JSX_BIG = 10_000;
const JSX_BIG_BUDGET = 30_000;

// Issue 23's targets.
const MAX_P95 = 8; // ms, p95 dispatch → paint at every n
const VS_JSXGRAPH = 0.8; // × JSXGraph's p95 dispatch → paint at 100 knots
const EVENT_SLACK = 10; // ms over the empty page's p95 from the event's timestamp
const EVENT_SIZES = [10_000, 100_000];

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

/** One drag of MOVES moves from (x, y), sent as the browser's own input (cdpMouse) on every page alike. */
async function drag(page: Page, x: number, y: number, budget = DRAG_BUDGET): Promise<Latencies> {
  await instrument(page);
  const mouse = await cdpMouse(page);
  await mouse.down(x, y);
  // A budget, so a board taking seconds per frame (JSXGraph at 100,000) ends with fewer frames.
  const end = Date.now() + budget;
  let [px, py] = [x, y];
  for (let s = 1; s <= MOVES && Date.now() < end; s++) {
    [px, py] = [x + (s % 60) * 0.5, y - s * 0.3];
    await mouse.move(px, py);
  }
  await mouse.up(px, py);
  await mouse.detach();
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

const { site, bench, close } = await benchSite(!process.argv.includes('--no-build'));
const browser: Browser = await chromium.launch({
  executablePath: chromiumPath(),
  // Frames as fast as the work allows, so the figure measures the page's work, not vsync waits.
  args: [...CHROMIUM_ARGS, '--disable-frame-rate-limit', '--disable-gpu-vsync'],
});
const newPage = () => browser.newPage({ viewport: { width: 1280, height: 900 } });
let page = await newPage();

type Who = 'empty page' | 'knotshift' | 'jsxgraph';
type Row = { median: number; p95: number; eventMedian: number; eventP95: number; frames: number };
/** Every round's row, per page and knot count (0 for the empty page). */
const rounds: Record<Who, Map<number, Row[]>> = {
  'empty page': new Map(),
  knotshift: new Map(),
  jsxgraph: new Map(),
};
/** Why a page has no row (it did not open): it is not tried again. */
const skipped: Record<Who, Map<number, string>> = {
  'empty page': new Map(),
  knotshift: new Map(),
  jsxgraph: new Map(),
};
const ms = (v: number) => v.toFixed(2).padStart(7);
const label = (who: Who, n: number) =>
  `${who.padEnd(10)} ${(who === 'empty page' ? '' : `${String(n).padStart(6)} knots`).padEnd(12)}`;
const line = (who: Who, n: number, r: Row, note = '') =>
  console.log(
    `${label(who, n)}  dispatch: median ${ms(r.median)} ms  p95 ${ms(r.p95)} ms   event: median ${ms(r.eventMedian)} ms  p95 ${ms(r.eventP95)} ms  (${r.frames} frames${note})`,
  );
const record = (who: Who, n: number, lat: Latencies) => {
  const r: Row = {
    median: median(lat.dispatch),
    p95: percentile(lat.dispatch, 95),
    eventMedian: median(lat.event),
    eventP95: percentile(lat.event, 95),
    frames: lat.dispatch.length,
  };
  if (!rounds[who].has(n)) rounds[who].set(n, []);
  rounds[who].get(n)!.push(r);
  line(who, n, r);
};
const skip = async (who: Who, n: number, why: string) => {
  skipped[who].set(n, why);
  console.log(`${label(who, n)}  skipped: ${why}`);
  // The page may still be building the figure: close it rather than navigate it.
  await page.close();
  page = await newPage();
};

// Warm up: the browser's first pages pay for its start.
for (const url of [`${site}/index.html#${knotsLink(100)}`, `${bench}/jsxgraph.html?n=10`]) {
  await page.goto(url);
  await page.waitForTimeout(2000);
}
console.log(
  `pointermove → next painted frame, ${MOVES} moves per drag, ${ROUNDS} rounds, built site (${site})`,
);
for (let round = 1; round <= ROUNDS; round++) {
  console.log(`round ${round}`);
  // The floor: the same drag over a page that only moves a box.
  await page.goto(`${bench}/empty.html`);
  record('empty page', 0, await drag(page, 60, 300));
  for (const n of SIZES) {
    if (skipped.knotshift.has(n)) continue;
    // The query forces a fresh document; 'commit', since a big curve may open after the load event.
    await page.goto(`${site}/index.html?n=${n}&r=${round}#${knotsLink(n)}`, {
      waitUntil: 'commit',
    });
    const dot = page.getByTestId(`knot-${n >> 1}`).locator('.ks-knot-dot');
    try {
      await dot.waitFor({ timeout: OPEN_TIMEOUT });
    } catch {
      await skip('knotshift', n, `the page did not open in ${OPEN_TIMEOUT / 1000} s`);
      continue;
    }
    // Let the rest of the opening finish: the parts below the figure draw one to a task after it
    // (issue 23) until the widget's root has data-parts-drawn; then once the page is free, a wait.
    try {
      await page.locator('.ks-app[data-parts-drawn]').waitFor({
        state: 'attached',
        timeout: OPEN_TIMEOUT,
      });
    } catch {
      await skip('knotshift', n, `its parts were not all drawn in ${OPEN_TIMEOUT / 1000} s`);
      continue;
    }
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 500))));
    const box = (await dot.boundingBox())!;
    record('knotshift', n, await drag(page, box.x + box.width / 2, box.y + box.height / 2));
  }
  for (const n of SIZES) {
    if (skipped.jsxgraph.has(n) || (n >= JSX_BIG && round > 1)) continue;
    await page.goto(`${bench}/jsxgraph.html?n=${n}&r=${round}`, { waitUntil: 'commit' });
    try {
      await page.waitForFunction(() => 'benchTarget' in window, undefined, {
        timeout: OPEN_TIMEOUT,
      });
    } catch {
      await skip('jsxgraph', n, `the board was not built in ${OPEN_TIMEOUT / 1000} s`);
      continue;
    }
    const [x, y] = await page.evaluate(
      () => (window as unknown as { benchTarget: [number, number] }).benchTarget,
    );
    record('jsxgraph', n, await drag(page, x, y, n >= JSX_BIG ? JSX_BIG_BUDGET : DRAG_BUDGET));
  }
}
await browser.close();
await close();

/** The median over the rounds of each figure of a row. */
function summary(who: Who, n: number): Row | null {
  const rs = rounds[who].get(n);
  if (!rs?.length) return null;
  const m = (key: keyof Row) => median(rs.map((r) => r[key]));
  return {
    median: m('median'),
    p95: m('p95'),
    eventMedian: m('eventMedian'),
    eventP95: m('eventP95'),
    frames: rs.reduce((a, r) => a + r.frames, 0),
  };
}

console.log(`\nmedian of the rounds (frames: all rounds together)`);
const empty = summary('empty page', 0);
if (empty) line('empty page', 0, empty, `, ${rounds['empty page'].get(0)!.length} rounds`);
for (const who of ['knotshift', 'jsxgraph'] as const)
  for (const n of SIZES) {
    const r = summary(who, n);
    if (r) line(who, n, r, `, ${rounds[who].get(n)!.length} rounds`);
    else console.log(`${label(who, n)}  ${skipped[who].get(n) ?? 'not measured'}`);
  }
for (const n of SIZES) {
  const k = summary('knotshift', n);
  const j = summary('jsxgraph', n);
  if (!k || !j) continue;
  console.log(
    `n = ${String(n).padStart(6)}: knotshift is ${(j.median / k.median).toFixed(1)}× faster by median, ${(j.p95 / k.p95).toFixed(1)}× by p95 (dispatch); ${(j.eventMedian / k.eventMedian).toFixed(1)}× and ${(j.eventP95 / k.eventP95).toFixed(1)}× (event)`,
  );
}

// Issue 23's targets, on the medians of the rounds.
console.log('\ntargets (issue 23)');
const f = (v: number) => `${v.toFixed(2)} ms`;
const target = (what: string, value: number | null, ok: (v: number) => boolean, why = '') =>
  console.log(
    `  ${what.padEnd(76)} ${value === null ? `FAIL (${why || 'not measured'})` : ok(value) ? `ok (${f(value)})` : `FAIL (${f(value)})`}`,
  );
const why = (who: Who, n: number) => skipped[who].get(n) ?? 'not measured';
for (const n of SIZES) {
  const k = summary('knotshift', n);
  target(
    `p95 dispatch → paint ≤ ${MAX_P95} ms at ${n.toLocaleString('en-US')} knots`,
    k?.p95 ?? null,
    (v) => v <= MAX_P95,
    why('knotshift', n),
  );
}
if (SIZES.includes(100)) {
  const k = summary('knotshift', 100);
  const j = summary('jsxgraph', 100);
  target(
    `p95 dispatch → paint at 100 knots ≤ ${VS_JSXGRAPH}× JSXGraph's (${j ? f(j.p95) : '—'} → ${j ? f(VS_JSXGRAPH * j.p95) : '—'})`,
    k && j ? k.p95 : null,
    (v) => v <= VS_JSXGRAPH * j!.p95,
    k ? why('jsxgraph', 100) : why('knotshift', 100),
  );
}
for (const n of EVENT_SIZES) {
  if (!SIZES.includes(n)) continue;
  const k = summary('knotshift', n);
  target(
    `p95 from the event's timestamp at ${n.toLocaleString('en-US')} knots ≤ empty page's + ${EVENT_SLACK} ms (${empty ? f(empty.eventP95) : '—'} → ${empty ? f(empty.eventP95 + EVENT_SLACK) : '—'})`,
    k && empty ? k.eventP95 : null,
    (v) => v <= empty!.eventP95 + EVENT_SLACK,
    why('knotshift', n),
  );
}
