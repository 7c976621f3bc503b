// @vitest-environment happy-dom
// Issue 23: the task that opens a widget draws its first screen (the figure, its toolbar); every
// other part draws after it, one part to a task, top to bottom, so none is pushed down by a part
// arriving above it once drawn.
import { beforeAll, describe, expect, it } from 'vitest';
import { mountApp } from '../../src/app/mount.ts';
import { parseLink } from '../../src/formats/link.ts';
import { provideAllLangs } from '../../src/i18n/all.ts';
import { presetState } from '../../src/model/presets.ts';
import { PANEL_IDS, preloadParts } from '../../src/parts/registry.ts';

beforeAll(async () => {
  provideAllLangs();
  await preloadParts('en');
});

/**
 * What each part draws in its render (not in its build: the errata list their items when built),
 * top to bottom on the page.
 */
const MARKS = [
  ['figure', '[data-testid="knot-6"]'],
  ['tables', 'tr[data-testid^="m-"]'],
  ['findings', 'li[data-testid^="finding-"]'],
  ['influence', 'rect[data-testid^="influence-"]'],
] as const;

const mount = () => {
  const root = document.createElement('div');
  document.body.append(root);
  const app = mountApp(root, presetState('fig2')!, { page: true, panels: new Set(PANEL_IDS) });
  const has = (css: string) => root.querySelector(css) !== null;
  return { root, app, has };
};

describe('the opening (issue 23)', () => {
  it('draws the figure in the task that mounts it and every other part in the tasks after, in the page’s order', async () => {
    const root = document.createElement('div');
    document.body.append(root);
    // Which observer call (one per task that changed the DOM, or fewer) saw each mark first.
    const first = new Map<string, number>();
    let calls = 0;
    const seen = () => {
      calls++;
      for (const [name, css] of MARKS)
        if (!first.has(name) && root.querySelector(css)) first.set(name, calls);
    };
    const observer = new MutationObserver(seen);
    observer.observe(root, { childList: true, subtree: true });
    const app = mountApp(root, presetState('fig2')!, { page: true, panels: new Set(PANEL_IDS) });
    // In the mounting task: the figure, and none of the parts below it.
    expect(root.querySelector(MARKS[0][1])).not.toBeNull();
    for (const [name, css] of MARKS.slice(1)) expect(root.querySelector(css), name).toBeNull();
    await app.ready;
    seen();
    observer.disconnect();
    const order = MARKS.map(([name]) => first.get(name));
    for (const [i, at] of order.entries()) expect(at, MARKS[i]![0]).toBeGreaterThan(0);
    // Each part after the one above it, never in the same task.
    for (let i = 1; i < order.length; i++)
      expect(order[i]!, `${MARKS[i]![0]} after ${MARKS[i - 1]![0]}`).toBeGreaterThan(order[i - 1]!);
    app.destroy();
  });

  it('a move before the parts are drawn draws every part at once', () => {
    const { app, has } = mount();
    expect(has('tr[data-testid^="m-"]')).toBe(false);
    app.controller.shiftOnce(6, 1, 0);
    for (const [name, css] of MARKS) expect(has(css), name).toBe(true);
    app.destroy();
  });

  it('a long curve’s figure places its labels in a task after the one that draws it; Fig. 2’s in the same', async () => {
    // At a 100-knot link the label pass was a third of the opening's longest task.
    const knots = Array.from({ length: 100 }, (_, j) => `${j},${50 + 18 * Math.sin(j / 8)}`);
    const link = parseLink(`knots=${knots.join(';')}&k=50&d=0,4`);
    if (!link.ok) throw new Error(link.error);
    const labelled = (root: Element) =>
      [...root.querySelectorAll('[data-testid="figure"] :is(.ks-knot-label, .ks-q-label)')].filter(
        (t) => t.textContent,
      ).length;
    for (const [state, soon] of [
      [presetState('fig2')!, true],
      [link.state, false],
    ] as const) {
      const root = document.createElement('div');
      document.body.append(root);
      const app = mountApp(root, state, { page: true, panels: new Set(['figure']) });
      expect(root.querySelector('[data-testid="knot-6"]')).not.toBeNull();
      expect(labelled(root) > 0).toBe(soon);
      await app.ready;
      await new Promise((r) => setTimeout(r, 150));
      // All of Fig. 2's; the window's around k of the long curve (those that fit).
      expect(labelled(root)).toBeGreaterThan(soon ? 20 : 0);
      if (!soon)
        expect(root.querySelector('[data-testid="knot-50"] text')!.textContent).toBe('P50');
      app.destroy();
    }
  });

  it('a drag frame before a long curve’s labels are placed leaves them to its release', () => {
    const knots = Array.from({ length: 100 }, (_, j) => `${j},${(j * 7) % 5}`).join(';');
    const link = parseLink(`knots=${knots}&k=50&d=0,1`);
    if (!link.ok) throw new Error(link.error);
    const root = document.createElement('div');
    document.body.append(root);
    const app = mountApp(root, link.state, { page: true, panels: new Set(['figure']) });
    app.controller.shiftOnce(50, 1, 0);
    expect(root.querySelector('[data-testid="q-label-50"]')).not.toBeNull();
    app.destroy();
  });

  it('a widget destroyed before its parts drew leaves nothing waiting', async () => {
    const { root, app } = mount();
    app.destroy();
    await new Promise((r) => setTimeout(r, 150));
    expect(root.childNodes).toHaveLength(0);
  });
});
