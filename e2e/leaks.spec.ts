import { type CDPSession, expect, type Page, test } from '@playwright/test';
import { PREVIEW_PORT } from '../playwright.config.ts';

/** What a widget could leave behind: window and document listeners, DOM nodes, JS listeners. */
interface Counts {
  window: number;
  document: number;
  nodes: number;
  jsEventListeners: number;
}

/** Counts after a forced GC, through the DevTools protocol (Chromium only). */
async function counts(cdp: CDPSession): Promise<Counts> {
  await cdp.send('HeapProfiler.collectGarbage');
  const listeners = async (expression: string) => {
    const { result } = await cdp.send('Runtime.evaluate', { expression });
    const { listeners } = await cdp.send('DOMDebugger.getEventListeners', {
      objectId: result.objectId!,
    });
    await cdp.send('Runtime.releaseObject', { objectId: result.objectId! });
    return listeners.length;
  };
  const dom = await cdp.send('Memory.getDOMCounters');
  return {
    window: await listeners('window'),
    document: await listeners('document'),
    nodes: dom.nodes,
    jsEventListeners: dom.jsEventListeners,
  };
}

/** The panel sets mounted in turn: each panel alone (cheap, so 500 mounts stay fast), then all. */
const PANELS = [
  'figure',
  'table1',
  'table2',
  'decay',
  'differences',
  'findings',
  'errata',
  'why',
  'influence',
  'magnify',
];
const PANEL_SETS = [...PANELS, PANELS.join(',')];

/**
 * Mounts `times` elements and removes each again, in the page; every 25th waits a frame so that
 * observers and scheduled redraws run too (what a framework's mount and unmount would do).
 */
async function cycle(page: Page, times: number): Promise<void> {
  await page.evaluate(
    async ({ times, sets }) => {
      const frame = () => new Promise((r) => requestAnimationFrame(() => r(null)));
      for (let i = 0; i < times; i++) {
        const el = document.createElement('knot-shift-demo');
        el.setAttribute('preset', i % 2 ? 'fig3' : 'fig2');
        el.setAttribute('panels', sets[i % sets.length]!);
        document.body.append(el);
        if (i % 25 === 0) {
          await frame();
          (el as HTMLElement & { moveKnot(k: number, dx: number, dy: number): void }).moveKnot(
            6,
            1,
            0,
          );
          await frame();
        }
        el.remove();
      }
      await frame();
    },
    { times, sets: PANEL_SETS },
  );
}

test('mounting and removing <knot-shift-demo> 500 times leaves no listener and no node behind', async ({
  page,
}) => {
  // The built element on the course page, as a teacher hosts it; its three demos stay mounted.
  await page.goto(`http://127.0.0.1:${PREVIEW_PORT}/course.html`);
  await expect(page.locator('#demo-en').getByTestId('knot-6')).toBeVisible();
  const cdp = await page.context().newCDPSession(page);
  await cycle(page, PANEL_SETS.length * 2); // warm up: the first mount's caches and stylesheets
  // The parts' chunks load after a mount, so the loop above removes its widgets before they come:
  // one widget with every part, left until they have drawn, fills their caches (the formulas'
  // parsed MathML) before the count.
  await page.evaluate((panels) => {
    const el = document.createElement('knot-shift-demo');
    el.id = 'warm';
    el.setAttribute('panels', panels);
    document.body.append(el);
  }, PANELS.join(','));
  const warm = page.locator('#warm');
  for (const id of ['errata-panel', 'findings-panel', 'influence-6-6', 'why'])
    await expect(warm.getByTestId(id).first()).toBeVisible();
  await page.evaluate(() => document.getElementById('warm')?.remove());
  const before = await counts(cdp);
  const timings = () =>
    page.evaluate(() => ({
      marks: performance.getEntriesByType('mark').length,
      measures: performance.getEntriesByType('measure').length,
    }));
  const timedBefore = await timings();
  await cycle(page, 500);
  const after = await counts(cdp);
  // Issue 25, item 24: each mount added three measures, never cleared (1,500 more here).
  const timedAfter = await timings();
  console.log(
    `performance entries before: ${JSON.stringify(timedBefore)}; after: ${JSON.stringify(timedAfter)}`,
  );
  expect(timedAfter.marks).toBeLessThanOrEqual(timedBefore.marks);
  expect(timedAfter.measures).toBeLessThanOrEqual(timedBefore.measures);
  console.log(`before: ${JSON.stringify(before)}; after 500 mounts: ${JSON.stringify(after)}`);
  expect(after.window).toBe(before.window);
  expect(after.document).toBe(before.document);
  // One leaked widget holds hundreds of nodes; a little slack for the engine's own caches.
  expect(after.nodes).toBeLessThan(before.nodes + 200);
  expect(after.jsEventListeners).toBeLessThan(before.jsEventListeners + 20);
});
