// npm run bench:load [-- --reps 3 --sizes 100,1000,10000,100000 --limit 180 --no-build] — how long the built
// site (dist/, as a teacher hosts it) takes to open a big curve, against Fig. 2 in the same run and
// against a JSXGraph board with as many points and its spline. For each load, in a fresh browser
// context: the time from navigation start to the first frame with the curve drawn, the DOM's
// elements (the page's, open shadow roots included, and the figure's own), the JS heap after a
// GC, the longest task and the blocking
// time (Σ of each long task's part over 50 ms) until the page has been quiet for a second, and the
// page's knotshift:parse/solve/draw measures where it records them. Then knot k = n/2 is dragged
// with the mouse at once by 30 px, and every hooked control point is checked against
// ctrl-before-i + m_i·ΔP. A program, not a test: the machine is shared and noisy, read the ratios.
//
// dist/ is always rebuilt first (`npm run build`, ~30 s), so the figures are of the code in the
// tree; --no-build measures dist/ as it is. The JSXGraph page (bench/jsxgraph.html) is built by
// Vite into a temporary directory, so both sides are production bundles (bench/site.ts).
// The targets (issue 14's times, issue 23's DOM and opening) print `ok` or `FAIL (value)`.
import { type Browser, type CDPSession, chromium, type Page } from '@playwright/test';
import { CHROMIUM_ARGS, chromiumPath } from '../playwright.config.ts';
import { presetState } from '../src/model/presets.ts';
import { type Curve, firstIndex, nFromKnotCount, shiftMultipliers } from '../src/spline/index.ts';
import {
  controlHooks,
  findKnot,
  type Handle,
  installProbe,
  pageFigures,
  whenQuiet,
} from './loadProbe.ts';
import { median } from './measure.ts';
import { benchSite } from './site.ts';

const arg = (name: string) => {
  const i = process.argv.indexOf(`--${name}`);
  return i < 0 ? undefined : process.argv[i + 1];
};
const REPS = Number(arg('reps') ?? 3);
const SIZES = (arg('sizes') ?? '100,1000,10000,100000').split(',').map(Number);
/** Fewer loads of the largest curve: one takes minutes today. */
const REPS_100K = Math.min(REPS, 1);
/** Per load, and again per drag (--limit, in seconds). */
const LIMIT = 1000 * Number(arg('limit') ?? 180);
const QUIET = 1000; // the page is "open" once no long task ran for this long
const PHASES = ['knotshift:parse', 'knotshift:solve', 'knotshift:draw'];
const TOLERANCE = 1e-9; // model units, for ctrl-after-i against ctrl-before-i + m_i ΔP
const DRAG: [number, number] = [18, -24]; // px, 30 px up and right

// Issue 23's targets. The figure draws every knot's marks up to 100 knots (DENSE; 2,000 until
// 2026-12-24, when the 1,000-knot figure held 7,050 elements), a window of them above; the tables, plots and teaching parts show windows around k. On 2026-12-23 (built
// site, Fig. 2 → 100 → 1,000 → 10,000 knots): the figure held 155 → 770 → 7,068 → 235 elements,
// the page 3,569 → 7,945 → 14,210 → 7,359, of which the influence part's window 247 → 3,856 → … →
// 3,838. The constants bound those windows with some room (a part may grow a little), so that a
// part drawing per knot (as the figure did below DENSE = 2,000) fails and a bounded window passes.
/** The figure's DOM (its svg and everything in it), in elements, at any n. */
const FIGURE_DOM = 1000;
/**
 * The page's DOM beyond Fig. 2's page measured in the same run, in elements, at any n. 4,500 until
 * 2026-12-24, which left 644 elements beside the influence window and was used up by the parts
 * since (100 knots: +4,683). What the page may hold beyond Fig. 2 by design: the influence map's
 * cells, each with its hook (issue 12: the whole matrix up to 60 knots, 60 × 61 cells and 60 rows,
 * about 3,800 elements), the figure below DENSE (about 750) and the tables' and plots' windows
 * (about 450). A part drawing per knot still fails it at 1,000 knots, and the growth bound below
 * at any step.
 */
const PAGE_EXTRA = 5000;
/** From one knot count to the next bigger one, the most either DOM may grow, in elements. */
const GROWTH = 100;
/** Opening Fig. 2 or a 100-knot link: no task longer than this, in ms. */
const OPEN_TASK = 200;
/** Fig. 2's knotshift:draw, in ms. */
const FIG2_DRAW = 100;

/** One figure to open: its link (the hash), and what it holds, for the drag check. */
interface Case {
  id: string;
  count: number;
  hash: string;
  curve: Curve;
  knots: Float64Array;
  k: number;
  /** The move already in the link (a preset's own). */
  d: [number, number];
  jsxgraph: boolean;
}

/** The wave of bench:drag, coordinates with 3 decimals (100,000 knots: about 1.4 MB). */
function wave(count: number): Case {
  const knots = new Float64Array(2 * count);
  const pts: string[] = [];
  for (let j = 0; j < count; j++) {
    const x = ((100 * j) / (count - 1)).toFixed(3);
    const y = (50 + 18 * Math.sin((100 * j) / (count - 1) / 8)).toFixed(3);
    pts.push(`${x},${y}`);
    knots[2 * j] = Number(x);
    knots[2 * j + 1] = Number(y);
  }
  const k = count >> 1;
  const hash = `curve=open&knots=${pts.join(';')}&k=${k}`;
  return { id: `link-${count}`, count, hash, curve: 'open', knots, k, d: [0, 0], jsxgraph: true };
}

function preset(id: string): Case {
  const s = presetState(id)!;
  const count = s.knots.length / 2;
  return { id, count, hash: `preset=${id}`, ...s, k: s.k!, jsxgraph: false };
}

interface Load {
  drawn: number;
  /** knotshift: every part drawn (NaN for JSXGraph, or never). */
  whole: number;
  elements: number;
  figure: number;
  heap: number;
  longest: number;
  blocking: number;
  tasks: number;
  quiet: number;
  measures: Record<string, number>;
}

interface DragCheck {
  how: Handle['how'] | 'no handle';
  movedDuring: boolean;
  dP: [number, number];
  checked: number;
  hooks: number;
  worst: number;
  /** From pointerup to the end of the last long task after it (0 if none). */
  busyAfterUp: number;
  note?: string;
}

class Timeout extends Error {}

/** Runs `p`, or throws Timeout after `ms`; a late rejection of `p` is swallowed. */
function within<T>(ms: number, p: Promise<T>): Promise<T> {
  p.catch(() => {});
  let timer: NodeJS.Timeout | undefined;
  return Promise.race([
    p,
    new Promise<never>((_, reject) => {
      timer = setTimeout(() => reject(new Timeout()), ms);
    }),
  ]).finally(() => clearTimeout(timer));
}

async function figures(page: Page, cdp: CDPSession, since: number, deadline: number) {
  const quiet = await within(
    deadline - Date.now(),
    page.evaluate(whenQuiet, [QUIET, since] as [number, number]),
  );
  const f = await page.evaluate(pageFigures);
  await cdp.send('HeapProfiler.collectGarbage');
  const { usedSize } = await cdp.send('Runtime.getHeapUsage');
  const tasks = f.probe.tasks.filter(([s]) => s < quiet);
  return {
    drawn: f.probe.drawn!,
    whole: f.probe.whole ?? Number.NaN,
    elements: f.elements,
    figure: f.figure,
    heap: usedSize,
    longest: Math.max(0, ...tasks.map(([, d]) => d)),
    blocking: tasks.reduce((a, [, d]) => a + Math.max(0, d - 50), 0),
    tasks: tasks.length,
    quiet: quiet - QUIET,
    measures: f.measures,
  };
}

/** Drags knot k by DRAG px and checks every hooked control point against before + m_i ΔP. */
async function dragCheck(page: Page, c: Case, deadline: number): Promise<DragCheck> {
  const j = c.k - firstIndex(c.curve);
  const p0: [number, number] = [c.knots[2 * j]!, c.knots[2 * j + 1]!];
  const at: [number, number] = [p0[0] + c.d[0], p0[1] + c.d[1]];
  const none = { movedDuring: false, dP: [0, 0] as [number, number], checked: 0, hooks: 0 };
  const t = <T>(p: Promise<T>) => within(deadline - Date.now(), p);
  const probe = () =>
    t(
      page.evaluate(() => (window as unknown as { __bench: { down: number; up: number } }).__bench),
    );
  const knot = () => t(page.evaluate(findKnot, [c.k, at] as [number, [number, number]]));
  const h = await knot();
  if (!h) return { how: 'no handle', ...none, worst: Number.NaN, busyAfterUp: Number.NaN };
  const start = h.data ?? at;
  await t(page.mouse.move(h.x, h.y));
  await t(page.mouse.down());
  await t(page.mouse.move(h.x + DRAG[0], h.y + DRAG[1], { steps: 6 }));
  const mid = await knot();
  await t(page.mouse.up());
  const movedDuring = mid?.data != null && (mid.data[0] !== start[0] || mid.data[1] !== start[1]);
  const quiet = await t(page.evaluate(whenQuiet, [QUIET, (await probe()).up] as [number, number]));
  const busyAfterUp = quiet - QUIET - (await probe()).up;
  const after = await knot();
  if (!after?.data)
    return {
      how: h.how,
      ...none,
      movedDuring,
      worst: Number.NaN,
      busyAfterUp,
      note: `no knot-${c.k} hook after the drag`,
    };
  const dP: [number, number] = [after.data[0] - p0[0], after.data[1] - p0[1]];
  const { before, after: ctrl } = await t(page.evaluate(controlHooks));
  const n = nFromKnotCount(c.count, c.curve);
  const m = shiftMultipliers(n, c.k, c.curve);
  const q0 = new Map(before.map(([i, x, y]) => [i!, [x!, y!]]));
  let checked = 0;
  let worst = 0;
  for (const [i, x, y] of ctrl) {
    const b = q0.get(i!);
    if (!b || i! < 0 || i! > n) continue;
    checked++;
    worst = Math.max(
      worst,
      Math.hypot(x! - (b[0]! + m[i!]! * dP[0]), y! - (b[1]! + m[i!]! * dP[1])),
    );
  }
  const moved = after.data[0] !== start[0] || after.data[1] !== start[1];
  return {
    how: h.how,
    movedDuring,
    dP,
    checked,
    hooks: ctrl.length,
    worst,
    busyAfterUp,
    ...(moved ? {} : { note: `knot-${c.k} did not move` }),
  };
}

/** Opens `url` in a fresh context; the figures, or why there are none. */
async function load(
  browser: Browser,
  url: string,
  kind: 'knotshift' | 'jsxgraph',
  c: Case | null,
): Promise<{ load?: Load; drag?: DragCheck; failed?: string }> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  try {
    // tsx compiles with esbuild's keepNames, which wraps inner functions in `__name(fn, 'name')`:
    // the functions sent to the page need that helper there (it only names them).
    await context.addInitScript('globalThis.__name = globalThis.__name || ((f) => f);');
    await context.addInitScript(installProbe, kind);
    const page = await context.newPage();
    const cdp = await context.newCDPSession(page);
    let deadline = Date.now() + LIMIT;
    let l: Load;
    try {
      await within(LIMIT, page.goto(url, { waitUntil: 'commit', timeout: 0 }));
      await within(
        deadline - Date.now(),
        page.waitForFunction(
          () => (window as unknown as { __bench: { drawn?: number } }).__bench.drawn !== undefined,
          undefined,
          { timeout: 0, polling: 200 },
        ),
      );
    } catch (e) {
      if (e instanceof Timeout) return { failed: `did not open in ${LIMIT / 1000} s` };
      throw e;
    }
    try {
      l = await figures(page, cdp, 0, deadline);
    } catch (e) {
      if (!(e instanceof Timeout)) throw e;
      const drawn = await within(
        10_000,
        page.evaluate(() => (window as unknown as { __bench: { drawn: number } }).__bench.drawn),
      ).catch(() => Number.NaN);
      return { failed: `drawn in ${s(drawn)}, still busy at ${LIMIT / 1000} s` };
    }
    if (!c) return { load: l };
    deadline = Date.now() + LIMIT;
    try {
      return { load: l, drag: await dragCheck(page, c, deadline) };
    } catch (e) {
      if (e instanceof Timeout)
        return { load: l, failed: `the drag did not finish in ${LIMIT / 1000} s` };
      throw e;
    }
  } finally {
    await within(30_000, context.close()).catch(() => {});
  }
}

const s = (ms: number) => `${(ms / 1000).toFixed(2)} s`;
const int = (v: number) => Math.round(v).toLocaleString('en-US');
const mb = (bytes: number) => `${(bytes / 2 ** 20).toFixed(1)} MB`;
const phases = (m: Record<string, number>) =>
  PHASES.map((p) => `${p.slice(10)} ${m[p] === undefined ? '—' : `${int(m[p]!)} ms`}`).join(', ');

function describe(who: string, id: string, r: number, l: Load): void {
  console.log(
    `${who.padEnd(9)} ${id.padEnd(12)} #${r + 1}: drawn ${s(l.drawn).padStart(8)}${Number.isNaN(l.whole) ? '' : `, all parts ${s(l.whole)}`}, quiet ${s(l.quiet).padStart(8)}, DOM ${int(l.elements).padStart(7)} (figure ${int(l.figure).padStart(6)}), heap ${mb(l.heap).padStart(9)}, longest task ${int(l.longest).padStart(7)} ms (${l.tasks} long, blocking ${int(l.blocking)} ms)${who === 'knotshift' ? `; ${phases(l.measures)}` : ''}`,
  );
}

function describeDrag(c: Case, d: DragCheck): string {
  if (d.how === 'no handle') return `drag ${c.id}: no handle for knot-${c.k}`;
  const err = Number.isNaN(d.worst) ? '—' : d.worst.toExponential(1);
  return `drag ${c.id}: knot-${c.k} by its ${d.how}, ${d.movedDuring ? 'moved during the drag' : 'did NOT move during the drag'}; busy ${s(d.busyAfterUp)} after pointerup; ΔP = (${d.dP.map((v) => v.toFixed(3)).join(', ')}); ${int(d.checked)} control points checked of ${int(d.hooks)} ctrl-after hooks (n + 1 = ${int(nFromKnotCount(c.count, c.curve) + 1)}), worst |Q − (Q₀ + mᵢΔP)| = ${err}${d.note ? ` — ${d.note}` : ''}`;
}

const { site: base, bench, close } = await benchSite(!process.argv.includes('--no-build'));
const browser = await chromium.launch({ executablePath: chromiumPath(), args: CHROMIUM_ARGS });

const cases: Case[] = [preset('fig2')];
for (const n of SIZES) {
  cases.push(wave(n));
  if (n === 10000) cases.push(preset('loop-10000'));
}
type Runs = { loads: Load[]; failed?: string; drag?: DragCheck; dragFailed?: string };
const ks = new Map<string, Runs>(cases.map((c) => [c.id, { loads: [] }]));
const jx = new Map<string, Runs>(cases.map((c) => [c.id, { loads: [] }]));
// A warm-up load of each page, not counted: the first context of a browser pays for its start.
await load(browser, `${base}/index.html?warm#preset=fig2`, 'knotshift', null);
await load(browser, `${bench}/jsxgraph.html?n=100&warm`, 'jsxgraph', null);
const started = Date.now();
console.log(
  `${REPS} loads each (${REPS_100K} of 100,000 knots), a limit of ${LIMIT / 1000} s per load; quiet = no long task for ${QUIET} ms`,
);
for (let r = 0; r < REPS; r++) {
  for (const c of cases) {
    if (c.count >= 100_000 && r >= REPS_100K) continue;
    for (const who of ['knotshift', 'jsxgraph'] as const) {
      if (who === 'jsxgraph' && !c.jsxgraph) continue;
      const runs = (who === 'knotshift' ? ks : jx).get(c.id)!;
      if (runs.failed) continue; // one load over the limit is enough
      const url =
        who === 'knotshift'
          ? `${base}/index.html?n=${c.count}&r=${r}#${c.hash}`
          : `${bench}/jsxgraph.html?n=${c.count}&r=${r}`;
      const out = await load(browser, url, who, who === 'knotshift' && r === 0 ? c : null);
      if (out.load) {
        runs.loads.push(out.load);
        describe(who, c.id, r, out.load);
      }
      if (out.drag) {
        runs.drag = out.drag;
        console.log(`          ${describeDrag(c, out.drag)}`);
      }
      if (out.failed && !out.load) {
        runs.failed = out.failed;
        console.log(`${who.padEnd(9)} ${c.id.padEnd(12)} #${r + 1}: ${out.failed}`);
      } else if (out.failed) {
        runs.dragFailed = out.failed;
        console.log(`          drag ${c.id}: ${out.failed}`);
      }
    }
  }
}

const med = (runs: Runs, key: keyof Omit<Load, 'measures'>) =>
  runs.loads.length ? median(runs.loads.map((l) => l[key])) : Number.NaN;
const fig2 = med(ks.get('fig2')!, 'drawn');
const cell = (v: number, f: (v: number) => string, w: number) =>
  (Number.isNaN(v) ? '—' : f(v)).padStart(w);
console.log(`\nmedians (Fig. 2 drawn in ${s(fig2)}); the ratio is to Fig. 2's time in this run`);
console.log(
  `${'figure'.padEnd(12)} ${'knots'.padStart(7)} | ${'knotshift'.padStart(9)} ${'× Fig. 2'.padStart(8)} ${'DOM'.padStart(8)} ${'figure'.padStart(7)} ${'heap'.padStart(9)} ${'longest'.padStart(9)} | ${'JSXGraph'.padStart(9)} ${'DOM'.padStart(8)} ${'heap'.padStart(9)} ${'longest'.padStart(9)}`,
);
for (const c of cases) {
  const k = ks.get(c.id)!;
  const j = jx.get(c.id)!;
  const left = k.failed
    ? k.failed.padStart(64)
    : `${cell(med(k, 'drawn'), s, 9)} ${cell(med(k, 'drawn') / fig2, (v) => `${v.toFixed(1)}×`, 8)} ${cell(med(k, 'elements'), int, 8)} ${cell(med(k, 'figure'), int, 7)} ${cell(med(k, 'heap'), mb, 9)} ${cell(med(k, 'longest'), (v) => `${int(v)} ms`, 9)}`;
  const right = !c.jsxgraph
    ? ''
    : j.failed
      ? j.failed.padStart(38)
      : `${cell(med(j, 'drawn'), s, 9)} ${cell(med(j, 'elements'), int, 8)} ${cell(med(j, 'heap'), mb, 9)} ${cell(med(j, 'longest'), (v) => `${int(v)} ms`, 9)}`;
  console.log(`${c.id.padEnd(12)} ${int(c.count).padStart(7)} | ${left} | ${right}`);
}
// The figure and its toolbar draw in the opening task, the parts below it one to a task after.
console.log(
  `every part drawn (median): ${cases
    .filter((c) => !ks.get(c.id)!.failed)
    .map((c) => `${c.id} ${s(med(ks.get(c.id)!, 'whole'))}`)
    .join(', ')}`,
);

/** Prints one target: `ok (value)` when it holds, else `FAIL (value)` (or why there is none). */
const target = (what: string, ok: boolean, shown: string) =>
  console.log(`  ${what.padEnd(72)} ${ok ? 'ok' : 'FAIL'} (${shown})`);
const opened = (k: Runs): boolean => !k.failed && k.loads.length > 0;

// Issue 14's: big curves open in a time proportional to Fig. 2's, never locking the page, and
// drag at once.
console.log('\ntargets (issue 14)');
for (const [id, ratio] of [
  ['link-10000', 3],
  ['loop-10000', 3],
  ['link-100000', 8],
] as const) {
  const k = ks.get(id);
  if (!k) continue;
  const t = med(k, 'drawn') / fig2;
  const longest = med(k, 'longest');
  const open = opened(k) && !Number.isNaN(t);
  target(
    `${id}: drawn within ${ratio}× Fig. 2`,
    open && t <= ratio,
    open ? `${t.toFixed(1)}×` : k.failed!,
  );
  target(
    `${id}: no task longer than 1 s`,
    open && longest <= 1000,
    open ? `${int(longest)} ms` : k.failed!,
  );
  const d = k.drag;
  const dragOk = d
    ? d.how !== 'no handle' && d.movedDuring && !d.note && d.checked > 0 && d.worst <= TOLERANCE
    : false;
  target(
    `${id}: knot dragged at once, its control points by mᵢΔP`,
    open && dragOk,
    d
      ? `${d.how === 'no handle' ? 'no handle' : `${int(d.checked)} checked, worst ${Number.isNaN(d.worst) ? '—' : d.worst.toExponential(1)}`}${d.note ? `, ${d.note}` : ''}`
      : (k.dragFailed ?? k.failed ?? '—'),
  );
}

// Issue 23's: the DOM bounded by constants, not growing with n; opening the small figures fast.
console.log('\ntargets (issue 23)');
const fig2Runs = ks.get('fig2')!;
const fig2Page = med(fig2Runs, 'elements');
const dom = cases.filter((c) => c.id !== 'fig2');
for (const c of dom) {
  const k = ks.get(c.id)!;
  const v = med(k, 'figure');
  target(
    `${c.id}: the figure's DOM ≤ ${int(FIGURE_DOM)} elements`,
    opened(k) && v <= FIGURE_DOM,
    opened(k) ? int(v) : k.failed!,
  );
}
for (const c of dom) {
  const k = ks.get(c.id)!;
  const v = med(k, 'elements');
  target(
    `${c.id}: the page's DOM ≤ Fig. 2's page (${int(fig2Page)}) + ${int(PAGE_EXTRA)} elements`,
    opened(k) && opened(fig2Runs) && v <= fig2Page + PAGE_EXTRA,
    opened(k) ? `${int(v)}, +${int(v - fig2Page)}` : k.failed!,
  );
}
// The links by knot count: each step up may add at most GROWTH elements to either DOM.
const links = SIZES.map((n) => [n, ks.get(`link-${n}`)!] as const).sort((a, b) => a[0] - b[0]);
for (const [key, what] of [
  ['figure', "the figure's DOM"],
  ['elements', "the page's DOM"],
] as const) {
  let worst = Number.NEGATIVE_INFINITY;
  let where = '';
  let all = links.length > 1;
  for (let i = 1; i < links.length; i++) {
    const [[n0, a], [n1, b]] = [links[i - 1]!, links[i]!];
    if (!opened(a) || !opened(b)) {
      all = false;
      continue;
    }
    const step = med(b, key) - med(a, key);
    if (step > worst) [worst, where] = [step, `${int(n0)} → ${int(n1)} knots`];
  }
  target(
    `${what} does not grow with n: ≤ +${GROWTH} from one link size to the next`,
    all && worst <= GROWTH,
    where
      ? `${worst >= 0 ? '+' : ''}${int(worst)}, ${where}${all ? '' : '; some did not open'}`
      : 'not measured',
  );
}
for (const id of ['fig2', 'link-100']) {
  const k = ks.get(id);
  if (!k) continue;
  const v = med(k, 'longest');
  target(
    `${id}: opens with no task over ${OPEN_TASK} ms`,
    opened(k) && v <= OPEN_TASK,
    opened(k) ? `${int(v)} ms` : k.failed!,
  );
}
const draws = fig2Runs.loads
  .map((l) => l.measures['knotshift:draw'])
  .filter((v) => v !== undefined);
const draw = draws.length ? median(draws) : Number.NaN;
target(
  `fig2: knotshift:draw under ${FIG2_DRAW} ms`,
  draw < FIG2_DRAW,
  Number.isNaN(draw) ? 'no knotshift:draw measure' : `${int(draw)} ms`,
);
console.log(`\n${s(Date.now() - started)} of loads`);
await browser.close();
await close();
