// Issue 15, defect 2: no accepted input blocks the main thread for more than a second, at every
// entry point — link, element attribute, el.state, postMessage to embed.html, state file,
// local storage — with the largest input each accepts (100,000 knots at full precision, 3.7 M
// characters; a link Chromium opens holds at most 2 MB, so the opened link has 3 decimals), and
// a figure restored from storage never locks the page. A buffered 'longtask' observer, installed
// before any script of the page (and of its frames), records every task over 50 ms with its start.
//
// Issue 23: the tests measure the input, not the machine. Only the tasks the input under test
// causes count: a test that first opens a page (Fig. 2, the course page) waits for it to be drawn
// and quiet (`baseline`) — a cold load of Fig. 2 alone took over 1 s in 9 of about 72 loads on a
// busy 2-core machine — and a document the input opens (a link, a revisit restoring from storage)
// counts from its start, since its opening is the input. And a task is held to the budget by its
// main-thread CPU time (a Chromium trace's thread time, `tdur`), not its wall time: with other
// test runs on the two cores a 300 ms busy loop took 79 ms of CPU, so wall times measure the
// neighbours. The observer's wall times are shown beside them. The second of CPU stays the budget:
// a ReDoS in the link's reader or a 100,000-knot figure drawn in one task takes several (the
// biggest task of a 100,000-knot link is about 0.35 s). On the built site (dist/, as a teacher
// hosts it; npm test builds it first).
// The big inputs of scripts are made inside the page (window.__wave…), as a host's script would: a
// 100,000-pair argument sent by the test harness would itself be deserialised in one long task.
import { writeFileSync } from 'node:fs';
import { type Browser, expect, type Frame, type Locator, type Page, test } from '@playwright/test';
import { PREVIEW_PORT } from '../playwright.config.ts';
import { formatLink } from '../src/formats/link.ts';
import { stateToJson } from '../src/formats/stateFile.ts';
import { MAX_KNOTS } from '../src/model/limits.ts';
import type { AppState } from '../src/model/state.ts';

test.use({ baseURL: `http://127.0.0.1:${PREVIEW_PORT}` });

/** The rule: no task of the input takes more of the main thread's CPU than this, in ms. */
const LONGEST = 1000;
/** A refused input's rule (issue 25, item 21): it is refused at once, no task over this, in ms. */
const REFUSED = 200;
/**
 * A refused file chosen in Load state: the browser's handing over of a 10 MB file (the test's
 * setInputFiles) is in the input's tasks too, 125–214 ms of CPU with none of our script in it on
 * this 2-core machine. The refusal itself takes about 1 ms; the old code's 1,960 ms fails this
 * by six times.
 */
const REFUSED_FILE = 320;
/** How long drawing may take in all; a figure that freezes the page for minutes fails on this. */
const DRAWN_WITHIN = 60_000;
/** A baseline page is quiet once no long task has run in any frame for this long, in ms. */
const QUIET = 1000;
/** The longest wait for a baseline page to be quiet; then the mark is set anyway. */
const QUIET_WITHIN = 20_000;

/** The largest accepted figure: `count` knots on a wave, full precision (or `digits` decimals). */
function bigState(count = MAX_KNOTS, digits?: number): AppState {
  const knots = new Float64Array(2 * count);
  const round = (v: number) => (digits === undefined ? v : Number(v.toFixed(digits)));
  for (let i = 0; i < count; i++) {
    knots[2 * i] = round(i * 0.7310585786300049);
    knots[2 * i + 1] = round(Math.sin(i / 40) * 12.345678901234567);
  }
  return { curve: 'open', knots, k: count >> 1, d: [0.123456789012345, 4.56789012345678] };
}

/** What the init script gives every frame: its long tasks, and bigState's wave made in the page. */
interface Helpers {
  /** Every task over 50 ms: [startTime, duration], in ms of this frame's clock. */
  __longTasks: [number, number][];
  /** performance.now() when the baseline was quiet (`baseline`); unset in a document opened after. */
  __since?: number;
  /** `count` knots of the wave as `x,y;x,y;…` (full precision, as formatLink writes them). */
  __waveKnots(count: number): string;
  /** The wave as a state given as data (el.state, postMessage). */
  __wave(count: number): { curve: 'open'; knots: [number, number][]; k: number; d: number[] };
  /** The wave as a state file's JSON (what local storage holds). */
  __waveJson(count: number): string;
}

/**
 * Every task over 50 ms of each frame, from its start (buffered), into window.__longTasks; and
 * the helpers that make the big inputs inside the page.
 */
async function observeLongTasks(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const w = window as unknown as Helpers;
    w.__longTasks = [];
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) w.__longTasks.push([e.startTime, Math.round(e.duration)]);
    }).observe({ type: 'longtask', buffered: true });
    const x = (i: number) => i * 0.7310585786300049;
    const y = (i: number) => Math.sin(i / 40) * 12.345678901234567;
    w.__waveKnots = (count) => {
      const parts: string[] = [];
      for (let i = 0; i < count; i++) parts.push(`${x(i)},${y(i)}`);
      return parts.join(';');
    };
    w.__wave = (count) => {
      const knots: [number, number][] = [];
      for (let i = 0; i < count; i++) knots.push([x(i), y(i)]);
      return { curve: 'open', knots, k: count >> 1, d: [0.123456789012345, 4.56789012345678] };
    };
    w.__waveJson = (count) =>
      JSON.stringify({ format: 'knotshift-state', version: 1, ...w.__wave(count) });
  });
}

/**
 * The long tasks of the page and all its frames so far, longest first: those the input caused
 * (started at or after the frame's mark, all of them in a frame without one), and those before.
 */
async function longTasks(page: Page): Promise<{ input: number[]; before: number[] }> {
  const input: number[] = [];
  const before: number[] = [];
  for (const frame of page.frames()) {
    const tasks = await frame
      .evaluate(() => {
        const w = window as unknown as Partial<Helpers>;
        const since = w.__since ?? Number.NEGATIVE_INFINITY;
        return (w.__longTasks ?? []).map(([start, ms]) => [start >= since ? 1 : 0, ms]);
      })
      .catch(() => [] as number[][]);
    for (const [counted, ms] of tasks) (counted ? input : before).push(ms!);
  }
  const longestFirst = (a: number, b: number) => b - a;
  return { input: input.sort(longestFirst), before: before.sort(longestFirst) };
}

/**
 * The baseline is drawn: waits until no frame has had a long task for QUIET ms (its saves, label
 * passes and other idle work are done), then marks the time in every frame and starts the trace
 * (startInput); only tasks that start later count. Call it once the baseline's figure is
 * visible, right before the input.
 */
async function baseline(page: Page): Promise<void> {
  /** Ms since the last long task ended, the least over the frames. */
  const quietFor = async () => {
    let least = Number.POSITIVE_INFINITY;
    for (const frame of page.frames()) {
      const ms = await frame
        .evaluate(() => {
          const tasks = (window as unknown as Partial<Helpers>).__longTasks ?? [];
          return performance.now() - Math.max(0, ...tasks.map(([s, d]) => s + d));
        })
        .catch(() => Number.POSITIVE_INFINITY);
      least = Math.min(least, ms);
    }
    return least;
  };
  const end = Date.now() + QUIET_WITHIN;
  for (let q = await quietFor(); q < QUIET && Date.now() < end; q = await quietFor())
    await page.waitForTimeout(Math.min(QUIET - q + 50, 500));
  for (const frame of page.frames())
    await frame
      .evaluate(() => {
        (window as unknown as Helpers).__since = performance.now();
      })
      .catch(() => {});
  await startInput(page);
}

/** The browser tracing the input, between startInput and inputTasks (or the test's end). */
let tracing: Browser | null = null;

/** Starts the record of the input's tasks: a trace of every task of the browser's threads. */
async function startInput(page: Page): Promise<void> {
  const browser = page.context().browser()!;
  await browser.startTracing(undefined, { categories: ['toplevel'] });
  tracing = browser;
}

interface TraceEvent {
  name: string;
  ph: string;
  pid: number;
  tid: number;
  /** Wall time and thread (CPU) time, in µs. */
  dur?: number;
  tdur?: number;
  args?: { name?: string };
}

/**
 * Ends the record: every task of a page's main thread (the page and its frames, whatever their
 * process) over 50 ms of CPU since startInput, as CPU ms, longest first; and whether the trace had
 * thread times (if not, wall times stand in).
 */
async function inputTasks(): Promise<{ cpu: number[]; threadTime: boolean }> {
  const browser = tracing!;
  tracing = null;
  const { traceEvents } = JSON.parse((await browser.stopTracing()).toString()) as {
    traceEvents: TraceEvent[];
  };
  const main = new Set(
    traceEvents
      .filter((e) => e.ph === 'M' && e.name === 'thread_name' && e.args?.name === 'CrRendererMain')
      .map((e) => `${e.pid}:${e.tid}`),
  );
  // A promise's continuation after a file read runs in a microtask checkpoint of its own, not
  // under RunTask: counted too (a 3.5 s JSON.parse there was invisible to RunTask alone).
  const tasks = traceEvents.filter(
    (e) =>
      e.ph === 'X' &&
      (e.name === 'ThreadControllerImpl::RunTask' ||
        e.name === 'BlinkScheduler_PerformMicrotaskCheckpoint') &&
      main.has(`${e.pid}:${e.tid}`),
  );
  const threadTime = tasks.some((e) => e.tdur !== undefined);
  const cpu = tasks
    .map((e) => Math.round((threadTime ? (e.tdur ?? 0) : (e.dur ?? 0)) / 1000))
    .filter((ms) => ms > 50)
    .sort((a, b) => b - a);
  return { cpu, threadTime };
}

/** Waits until the widget in `scope` shows `knots` knots, then for the tasks queued after it. */
async function drawn(page: Page, scope: Page | Locator | Frame, knots: number): Promise<void> {
  await expect(scope.getByTestId('count-knots')).toHaveValue(String(knots), {
    timeout: DRAWN_WITHIN,
  });
  // The saves and the address bar of a big figure come in a later task.
  await page.waitForTimeout(500);
}

/** The knotshift:parse / solve / draw measures of the page and its frames, in ms. */
async function phases(page: Page): Promise<string> {
  const all: string[] = [];
  for (const frame of page.frames()) {
    const m = await frame
      .evaluate(() =>
        performance
          .getEntriesByType('measure')
          .filter((e) => e.name.startsWith('knotshift:'))
          .map((e) => `${e.name.slice(10)} ${Math.round(e.duration)}`),
      )
      .catch(() => [] as string[]);
    all.push(...m);
  }
  return all.join(', ');
}

/**
 * No task the input caused took more than `longest` ms of CPU; the failure names them, the wall
 * times of the long tasks (the baseline's own shown apart) and the page's phases.
 */
async function expectNoLongTask(page: Page, longest = LONGEST): Promise<void> {
  const { cpu, threadTime } = await inputTasks();
  const { input, before } = await longTasks(page);
  const why = `tasks of the input over 50 ms, ${threadTime ? 'CPU' : 'wall (no thread times in the trace)'} (ms): ${cpu.join(', ') || 'none'}; their long tasks, wall (ms): ${input.join(', ') || 'none'}; before the input, not counted: ${before.join(', ') || 'none'}; phases (ms): ${await phases(page)}`;
  console.log(`${test.info().title}: ${why}`);
  expect(cpu[0] ?? 0, why).toBeLessThanOrEqual(longest);
}

// One at a time, in order: two 100,000-knot loads side by side on a 2-core machine would measure
// each other (and one trace at a time per browser). Not 'serial': a failure does not skip the rest.
test.describe.configure({ mode: 'default', timeout: DRAWN_WITHIN + 30_000 });

test.beforeEach(async ({ page }) => observeLongTasks(page));
// A test that failed before reading its trace leaves the browser tracing.
test.afterEach(async () => {
  if (tracing) await tracing.stopTracing().catch(() => {});
  tracing = null;
});

test('link: a 100,000-knot link opens with no long task, measured as parse, solve and draw', async ({
  page,
}) => {
  const link = formatLink(bigState(MAX_KNOTS, 3));
  expect(link.length).toBeLessThan(2 * 1024 * 1024 - 100); // Chromium opens up to 2 MiB
  await startInput(page);
  await page.goto(`/#${link}`);
  await drawn(page, page, MAX_KNOTS);
  await expectNoLongTask(page);
  const phases = await page.evaluate(() =>
    ['parse', 'solve', 'draw'].map(
      (p) => performance.getEntriesByName(`knotshift:${p}`, 'measure').length,
    ),
  );
  expect(
    phases.every((n) => n >= 1),
    `knotshift:parse, solve, draw: ${phases}`,
  ).toBe(true);
});

test('link: a 3.7 M-character link through hashchange keeps the figure until it is drawn', async ({
  page,
}) => {
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('knot-6')).toBeVisible();
  await baseline(page);
  const length = await page.evaluate((count) => {
    const link = `curve=open&knots=${(window as unknown as Helpers).__waveKnots(count)}&k=7`;
    location.hash = link;
    return link.length;
  }, MAX_KNOTS);
  expect(length).toBeGreaterThan(3_600_000);
  await drawn(page, page, MAX_KNOTS);
  await expectNoLongTask(page);
});

/** A state file on disk: a path makes setInputFiles hand the file over without page script. */
function stateFile(name: string, s: AppState): string {
  const path = test.info().outputPath(name);
  writeFileSync(path, stateToJson(s));
  return path;
}

test('state file: Load state… with 100,000 knots (4.5 MB)', async ({ page }) => {
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('knot-6')).toBeVisible();
  await baseline(page);
  await page.getByTestId('import-json-file').setInputFiles(stateFile('big.json', bigState()));
  await drawn(page, page, MAX_KNOTS);
  await expectNoLongTask(page);
});

test('state file: a refused file of 100,001 knots is refused at once, the figure kept', async ({
  page,
}) => {
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('knot-6')).toBeVisible();
  await baseline(page);
  await page
    .getByTestId('import-json-file')
    .setInputFiles(stateFile('too-big.json', bigState(MAX_KNOTS + 1)));
  await expect(page.getByTestId('alert')).toContainText('Too many knots: 100001');
  await expect(page.getByTestId('count-knots')).toHaveValue('11');
  // A file chosen in Load state: the browser's handover of its 4.5 MB is in the input's tasks
  // (159–221 ms of CPU here with no long task of the page's own), as for the 10 MB files below.
  await expectNoLongTask(page, REFUSED_FILE);
});

test('element: attributes of 100,000 knots at connect, then changed', async ({ page }) => {
  await page.goto('/course.html');
  await expect(page.locator('#demo-en').getByTestId('knot-6')).toBeVisible();
  await baseline(page);
  await page.evaluate((count) => {
    const el = document.createElement('knot-shift-demo');
    el.id = 'big';
    el.setAttribute('curve', 'open');
    el.setAttribute('knots', (window as unknown as Helpers).__waveKnots(count));
    el.setAttribute('k', String(count >> 1));
    document.body.append(el);
  }, MAX_KNOTS);
  const el = page.locator('#big');
  await drawn(page, el, MAX_KNOTS);
  // Changing them again: the host sets three attributes in one task; they are read once.
  await page.evaluate((count) => {
    const big = document.getElementById('big')!;
    big.setAttribute('knots', (window as unknown as Helpers).__waveKnots(count));
    big.setAttribute('k', '7');
    big.setAttribute('d', '1,2');
  }, MAX_KNOTS - 1);
  await drawn(page, el, MAX_KNOTS - 1);
  await expectNoLongTask(page);
});

test('element: el.state with 100,000 knots', async ({ page }) => {
  await page.goto('/course.html');
  const el = page.locator('#demo-en');
  await expect(el.getByTestId('knot-6')).toBeVisible();
  await baseline(page);
  await page.evaluate((count) => {
    const el = document.getElementById('demo-en') as HTMLElement & { state: unknown };
    el.state = (window as unknown as Helpers).__wave(count);
  }, MAX_KNOTS);
  // The getter says the new state at once, while it is drawn in a later task.
  expect(
    await page.evaluate(
      () =>
        (document.getElementById('demo-en') as HTMLElement & { state: { knots: unknown[] } }).state
          .knots.length,
    ),
  ).toBe(MAX_KNOTS);
  await drawn(page, el, MAX_KNOTS);
  await expectNoLongTask(page);
});

test('postMessage: knotshift:set with 100,000 knots to the sandboxed embed.html', async ({
  page,
}) => {
  await page.goto('/course.html');
  const frame = page.frameLocator('#demo-frame');
  await expect(frame.getByTestId('knot-6')).toBeVisible();
  await baseline(page);
  const replies = page.evaluate(
    () =>
      new Promise<string[]>((resolve) => {
        const seen: string[] = [];
        addEventListener('message', (e) => {
          const type = (e.data as { type?: string })?.type ?? '';
          if (type === 'knotshift:changed' || type === 'knotshift:error') {
            seen.push(type);
            resolve(seen);
          }
        });
      }),
  );
  await page.evaluate((count) => {
    const f = document.getElementById('demo-frame') as HTMLIFrameElement;
    const state = (window as unknown as Helpers).__wave(count);
    f.contentWindow!.postMessage({ type: 'knotshift:set', state }, '*');
  }, MAX_KNOTS);
  expect(await replies).toEqual(['knotshift:changed']);
  const inner = page.frames().find((f) => f.url().includes('embed.html'))!;
  await drawn(page, inner, MAX_KNOTS);
  await expectNoLongTask(page);
});

/** Puts a 100,000-knot figure (and `extra` items) into the teaching page's storage. */
async function store(page: Page, extra: Record<string, string>): Promise<void> {
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('knot-6')).toBeVisible();
  await page.evaluate(
    ([count, more]) => {
      localStorage.setItem('knotshift:state', (window as unknown as Helpers).__waveJson(count));
      for (const [k, v] of Object.entries(more)) localStorage.setItem(k, v);
    },
    [MAX_KNOTS, extra] as const,
  );
  // Every visit after this is the input.
  await baseline(page);
}

/** Opens the page without a link, so it restores from storage. */
async function revisit(page: Page): Promise<void> {
  await page.goto('about:blank');
  await page.goto('/');
}

for (const [name, extra, says] of [
  [
    'drew slowly last time',
    { 'knotshift:drawn': '{"knots": 100000, "ms": 12500}' },
    /100,000 knots; drawing it would take about 12\.5 s/,
  ],
  [
    'did not finish drawing last time',
    { 'knotshift:drawn': '{"knots": 100000, "ms": 300}', 'knotshift:opening': '100000' },
    /did not finish drawing last time/,
  ],
  ['was never timed', {}, /100,000 knots, too many to open without asking/],
] as const) {
  test(`storage: a stored 100,000-knot figure that ${name} is not drawn unasked; start over`, async ({
    page,
  }) => {
    await store(page, extra);
    for (let visit = 0; visit < 2; visit++) {
      // Every visit asks (no visit locks the page), until the person decides.
      await revisit(page);
      await expect(page.getByTestId('restore')).toContainText(says);
      await expect(page.getByTestId('restore-open')).toBeFocused();
    }
    await page.getByTestId('restore-start-over').click();
    await expect(page.getByTestId('knot-6')).toBeVisible();
    await expect(page.getByTestId('count-knots')).toHaveValue('11');
    await expectNoLongTask(page);
  });
}

test('storage: "Open it anyway" opens the stored figure in steps, with no long task', async ({
  page,
}) => {
  await store(page, { 'knotshift:drawn': '{"knots": 100000, "ms": 12500}' });
  await revisit(page);
  await page.getByTestId('restore-open').click();
  // ("Loading 100,000 knots…" shows for one frame, while the main thread is free: too short to
  // poll for here; tests/app/mount.test.ts checks it.)
  await drawn(page, page, MAX_KNOTS);
  await expect(page.getByTestId('restore')).toHaveCount(0);
  await expectNoLongTask(page);
  // Drawn: the mark of an opening in progress is gone, and the draw time is kept.
  const kept = await page.evaluate(() => [
    localStorage.getItem('knotshift:opening'),
    JSON.parse(localStorage.getItem('knotshift:drawn') ?? 'null')?.knots,
  ]);
  expect(kept).toEqual([null, MAX_KNOTS]);
});

test('storage: a stored 100,000-knot figure that drew in time opens unasked, in steps', async ({
  page,
}) => {
  await store(page, { 'knotshift:drawn': '{"knots": 100000, "ms": 300}' });
  await revisit(page);
  await drawn(page, page, MAX_KNOTS);
  await expectNoLongTask(page);
});

/**
 * A state file of `count` distinct unknown top-level keys after its format and version, each
 * `"q000000":0` (issue 25, item 21: 800,000 of them are 9.6 MB, under the 10 MB limit).
 */
function manyKeys(count: number): string {
  const parts = ['{"format": "knotshift-state", "version": 2'];
  for (let i = 0; i < count; i++) parts.push(`"q${String(i).padStart(6, '0')}":0`);
  return `${parts.join(',')}}`;
}

const UNKNOWN_KEY = 'Unknown key "q000000" in the file';

test('state file: a file of 800,000 distinct keys (9.6 MB) is refused at once, the figure kept', async ({
  page,
}) => {
  // It blocked the page for 1.7–1.8 s before "Unknown key" (issue 25, item 21).
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('knot-6')).toBeVisible();
  const path = test.info().outputPath('many-keys.json');
  writeFileSync(path, manyKeys(800_000));
  await baseline(page);
  await page.getByTestId('import-json-file').setInputFiles(path);
  // The file is read 1 MB a task, on a busy machine in seconds of wall time.
  await expect(page.getByTestId('alert')).toContainText(UNKNOWN_KEY, { timeout: 20_000 });
  await expect(page.getByTestId('count-knots')).toHaveValue('11');
  await expectNoLongTask(page, REFUSED_FILE);
});

test('state file: a 10 MB file of 1,400,000 short knots is refused at once, the figure kept', async ({
  page,
}) => {
  // The most knots a file under the size limit holds: each [0,0] in 6 characters.
  const path = test.info().outputPath('many-knots.json');
  const head = '{"format": "knotshift-state", "version": 2, "curve": "open", "knots": [';
  writeFileSync(path, `${head}${Array(1_400_000).fill('[0,0]').join(',')}]}`);
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('knot-6')).toBeVisible();
  await baseline(page);
  await page.getByTestId('import-json-file').setInputFiles(path);
  await expect(page.getByTestId('alert')).toContainText('Too many knots: 1400000', {
    timeout: 20_000,
  });
  await expect(page.getByTestId('count-knots')).toHaveValue('11');
  await expectNoLongTask(page, REFUSED_FILE);
});

test('storage: a stored file of 390,000 distinct keys (4.7 MB) is passed over on every visit', async ({
  page,
}) => {
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('knot-6')).toBeVisible();
  // Made in the page: a 4.7 MB argument would itself be deserialised in one long task.
  const length = await page.evaluate((count) => {
    const parts = ['{"format": "knotshift-state", "version": 2'];
    for (let i = 0; i < count; i++) parts.push(`"q${String(i).padStart(6, '0')}":0`);
    const text = `${parts.join(',')}}`;
    localStorage.setItem('knotshift:state', text);
    return text.length;
  }, 390_000);
  expect(length).toBeGreaterThan(4_500_000);
  await baseline(page);
  for (let visit = 0; visit < 2; visit++) {
    // Every visit opens Fig. 2 as if nothing were stored; what is stored is left as it was.
    await revisit(page);
    await expect(page.getByTestId('knot-6')).toBeVisible();
    await expect(page.getByTestId('count-knots')).toHaveValue('11');
  }
  expect(await page.evaluate(() => localStorage.getItem('knotshift:state')?.length)).toBe(length);
  await expectNoLongTask(page, REFUSED);
});
