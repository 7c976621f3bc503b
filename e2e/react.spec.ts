// The element in a React app (issue 15, real hosts): attributes and the `state` property set by
// React, knotshift-change received by React, moved between positions, and mounted and unmounted
// 200 times by React without leaving listeners or nodes behind.
import { type CDPSession, expect, type Page, test } from '@playwright/test';
import type { PlainState } from '../src/embed/index.ts';
import { readyHost } from './helpers.ts';
import type { HostProps } from './hosts/react.ts';

const render = (page: Page, props: HostProps) =>
  page.evaluate(
    (p) => (window as unknown as { host: { render(p: HostProps): void } }).host.render(p),
    props,
  );

const stateOf = (page: Page, id: string) =>
  page.evaluate(
    (id) => (document.getElementById(id) as unknown as { state: PlainState }).state,
    id,
  );

async function open(page: Page): Promise<void> {
  await page.goto('/e2e/hosts/react.html');
  await readyHost(page);
}

/** Five knots, knot 3 moved up by 5: a state no preset has. */
const MINE: PlainState = {
  curve: 'open',
  knots: [
    [0, 0],
    [10, 10],
    [20, 0],
    [30, 10],
    [40, 0],
  ],
  k: 3,
  d: [0, 5],
};

test('React sets the attributes and the state, receives knotshift-change, and moves the element', async ({
  page,
}) => {
  await open(page);
  await render(page, { ids: ['a', 'b'], preset: 'fig3' });
  for (const id of ['a', 'b']) {
    await expect(page.locator(`#${id}`).locator('g.ks-knot')).toHaveCount(12); // Fig. 3: closed, n = 11, knots 0…11
    expect((await stateOf(page, id)).curve).toBe('closed');
  }
  // A state object as a property, not an attribute.
  await render(page, { ids: ['a', 'b'], preset: 'fig3', state: MINE });
  expect(await stateOf(page, 'a')).toEqual(MINE);
  await expect(page.locator('#a').locator('g.ks-knot')).toHaveCount(5);
  expect(await page.locator('#a').getAttribute('state')).toBeNull();
  // React hears its own change too (the element reports every completed change, on its next frame).
  await expect(page.getByTestId('react-last')).toHaveText('a: k=3 d=0,5');
  await expect(page.getByTestId('react-count')).toHaveText('1');
  // A key on a knot: React hears the change and re-renders, and the re-render (same state object)
  // does not put the old state back.
  await page.locator('#a').getByTestId('knot-3').focus();
  await page.keyboard.press('ArrowUp');
  await expect(page.getByTestId('react-last')).toHaveText('a: k=3 d=0,6');
  await expect(page.getByTestId('react-count')).toHaveText('2');
  expect((await stateOf(page, 'a')).d).toEqual([0, 6]);
  // A changed attribute re-renders the element (B shows Fig. 2: open, 13 control points).
  await render(page, { ids: ['a', 'b'], preset: 'fig2', state: MINE });
  await expect(page.locator('#b').locator('[data-testid^="ctrl-after-"]')).toHaveCount(13);
  // Reordered: React moves A (disconnected and connected again); it keeps its state and draws once.
  const a = (await stateOf(page, 'a')).knots;
  await render(page, { ids: ['b', 'a'], preset: 'fig2', state: MINE });
  expect(
    await page.evaluate(() => [...document.querySelectorAll('knot-shift-demo')].map((e) => e.id)),
  ).toEqual(['b', 'a']);
  expect((await stateOf(page, 'a')).knots).toEqual(a);
  expect(await page.locator('#a').evaluate((el) => el.shadowRoot!.children.length)).toBe(1);
  await expect(page.locator('#a').getByTestId('curve-after')).toHaveCount(1);
});

/** Window and document listeners, DOM nodes and JS listeners after a forced GC (CDP, as in leaks.spec.ts). */
async function counts(cdp: CDPSession) {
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

/** React mounts the elements and unmounts them `times` times; every 25th mount is also used. */
function cycle(page: Page, times: number) {
  return page.evaluate(async (times) => {
    const host = (window as unknown as { host: { render(p: HostProps): void } }).host;
    const frame = () => new Promise((r) => requestAnimationFrame(() => r(null)));
    for (let i = 0; i < times; i++) {
      host.render({ ids: ['a', 'b'], preset: i % 2 ? 'fig3' : 'fig2' });
      if (i % 25 === 0) {
        await frame();
        (
          document.getElementById('a') as unknown as {
            moveKnot(k: number, dx: number, dy: number): void;
          }
        ).moveKnot(6, 1, 0);
        await frame();
      }
      host.render({ ids: [], preset: 'fig2' });
    }
    await frame();
  }, times);
}

test('React mounting and unmounting the element 200 times leaves no listener and no node behind', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await open(page);
  const cdp = await page.context().newCDPSession(page);
  await cycle(page, 10); // warm up: the first mount's caches and stylesheets
  const before = await counts(cdp);
  await cycle(page, 200);
  const after = await counts(cdp);
  console.log(
    `before: ${JSON.stringify(before)}; after 200 React mounts: ${JSON.stringify(after)}`,
  );
  // React heard every change of the used mounts (8 of 200, one moveKnot each, after the warm-up's 1).
  await expect(page.getByTestId('react-count')).toHaveText('9');
  expect(after.window).toBe(before.window);
  expect(after.document).toBe(before.document);
  expect(after.nodes).toBeLessThan(before.nodes + 200);
  expect(after.jsEventListeners).toBeLessThan(before.jsEventListeners + 20);
});
