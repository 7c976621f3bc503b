// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { mountApp } from '../../src/app/mount.ts';
import { STEP_KNOTS } from '../../src/model/limits.ts';
import { presetState } from '../../src/model/presets.ts';
import { type AppState, sameState } from '../../src/model/state.ts';

/** Counts listeners added to and removed from `target` while `fn` runs. */
function tally(target: EventTarget, fn: () => void): { added: string[]; removed: string[] } {
  const added: string[] = [];
  const removed: string[] = [];
  const add = target.addEventListener.bind(target);
  const remove = target.removeEventListener.bind(target);
  target.addEventListener = (type: string, ...rest: [never, never]) => {
    added.push(type);
    add(type, ...rest);
  };
  target.removeEventListener = (type: string, ...rest: [never, never]) => {
    removed.push(type);
    remove(type, ...rest);
  };
  try {
    fn();
  } finally {
    target.addEventListener = add;
    target.removeEventListener = remove;
  }
  return { added, removed };
}

describe('mountApp', () => {
  it('builds every panel, and destroy leaves no listener on the window or the document', () => {
    const root = document.createElement('div');
    document.body.append(root);
    let destroy = () => {};
    const onWindow = tally(window, () => {
      const onDocument = tally(document, () => {
        const app = mountApp(root, presetState('fig2')!, { pageShortcuts: true });
        for (const id of [
          'figure',
          'findings-panel',
          'errata-panel',
          'decay-plot',
          'differences-plot',
        ])
          expect(root.querySelector(`[data-testid="${id}"]`), id).not.toBeNull();
        app.controller.shiftOnce(6, 1, 0);
        destroy = app.destroy;
        destroy();
      });
      expect(onDocument.removed.sort()).toEqual(onDocument.added.sort());
    });
    expect(onWindow.added.length).toBeGreaterThan(0); // blur ends a shift; beforeprint runs the checks
    expect(onWindow.removed.sort()).toEqual(onWindow.added.sort());
    expect(root.childNodes).toHaveLength(0);
  });
});

describe('Mounted.load', () => {
  const wave = (count: number): AppState => {
    const knots = new Float64Array(2 * count);
    for (let i = 0; i < count; i++) {
      knots[2 * i] = i;
      knots[2 * i + 1] = Math.sin(i / 10);
    }
    return { curve: 'open', knots, k: null, d: [0, 0] };
  };
  const tick = () => new Promise((r) => setTimeout(r, 200));

  it('sets a small state at once, and a big one in a later task after saying it is loading', async () => {
    const root = document.createElement('div');
    document.body.append(root);
    const app = mountApp(root, presetState('fig2')!, { panels: new Set(['table1']) });
    const fig3 = presetState('fig3')!;
    app.load(fig3);
    expect(app.loading).toBeNull();
    expect(sameState(app.controller.state, fig3)).toBe(true);

    const big = wave(STEP_KNOTS);
    app.load(big);
    // Not yet: the task that read the input does not also solve and draw it.
    expect(app.loading).toBe(big);
    expect(sameState(app.controller.state, fig3)).toBe(true);
    expect(root.querySelector('[data-testid="status"]')?.textContent).toBe(
      `Loading ${STEP_KNOTS.toLocaleString('en')} knots…`,
    );
    // A newer load replaces the one still waiting.
    const bigger = wave(STEP_KNOTS + 1);
    app.load(bigger);
    await tick();
    expect(app.loading).toBeNull();
    expect(sameState(app.controller.state, bigger)).toBe(true);
    expect(root.querySelector('[data-testid="status"]')?.textContent).toBe('');

    // Taken off the page before its task: nothing happens later.
    app.load(big);
    app.destroy();
    await tick();
    expect(sameState(app.controller.state, bigger)).toBe(true);
  });
});
