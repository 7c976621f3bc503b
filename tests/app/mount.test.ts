// @vitest-environment happy-dom
import { beforeAll, describe, expect, it } from 'vitest';
import { mountApp } from '../../src/app/mount.ts';
import { provideAllLangs } from '../../src/i18n/all.ts';
import { STEP_KNOTS } from '../../src/model/limits.ts';
import { presetState } from '../../src/model/presets.ts';
import { type AppState, sameState } from '../../src/model/state.ts';
import { preloadParts } from '../../src/parts/registry.ts';

// Both languages here, and every part's chunk loaded, so a mounting builds its parts at once.
beforeAll(async () => {
  provideAllLangs();
  await preloadParts('en');
  await preloadParts('ja');
});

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
        const app = mountApp(root, presetState('fig2')!, { page: true });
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

describe('mountApp words (issue 10, defect 4: nothing stale)', () => {
  const mount = (preset = 'fig2') => {
    const root = document.createElement('div');
    document.body.append(root);
    const app = mountApp(root, presetState(preset)!, { preset });
    const q = (id: string) => root.querySelector<HTMLElement>(`[data-testid="${id}"]`)!;
    const menu = () => (q('preset') as unknown as HTMLSelectElement).value;
    return { root, app, q, menu };
  };

  it('says a knot is moving during a drag, and what the move did after it', () => {
    const { app, q } = mount();
    app.controller.beginShift(3);
    expect(q('announce').textContent).toBe('Moving knot 3… let go to see what the move did.');
    app.controller.shiftBy(0, 5);
    expect(q('announce').textContent).not.toMatch(/has not moved/);
    app.controller.endShift();
    expect(q('announce').textContent).toMatch(/^Knot 3 moved 5\.00 units/);
    app.destroy();
  });

  it('shows the status of the last action only', () => {
    const { app, q } = mount();
    app.controller.commit();
    app.controller.selected = 7;
    app.controller.removeSelected();
    expect(q('status').textContent).toBe('Removed knot 7.');
    for (const count of [5, 3, 2]) {
      app.controller.setKnotCount(count);
      expect(q('status').textContent).toBe(`Resampled the curve with ${count} knots.`);
    }
    app.destroy();
  });

  it('keeps the Example’s name through a move and a Reset, drops it on a commit', () => {
    const { app, q, menu } = mount();
    expect(menu()).toBe('fig2');
    q('reset').click();
    expect(app.controller.state.d).toEqual([0, 0]);
    expect(menu()).toBe('fig2');
    app.controller.shiftOnce(4, 1, 1);
    expect(menu()).toBe('fig2');
    q('commit').click();
    expect(menu()).toBe('');
    app.controller.undo();
    expect(menu()).toBe('fig2');
    app.destroy();
  });

  it('names the preset of a link loaded after another preset', () => {
    const { app, menu } = mount('circle');
    expect(menu()).toBe('circle');
    app.load(presetState('fig2')!, 'fig2');
    expect(menu()).toBe('fig2');
    app.destroy();
  });
});

describe('a read-only widget (issue 10, defect 9)', () => {
  /** Every text and every attribute value of the widget (labels, help texts, aria). */
  const words = (root: Element) => {
    const out: string[] = [root.textContent ?? ''];
    for (const el of root.querySelectorAll('*'))
      for (const a of el.attributes) if (a.name !== 'd' && a.name !== 'class') out.push(a.value);
    return out.join('\n');
  };

  for (const lang of ['en', 'ja'] as const)
    for (const moved of [true, false])
      it(`never invites a drag (${lang}, ${moved ? 'with' : 'without'} a move)`, () => {
        const root = document.createElement('div');
        document.body.append(root);
        const s = presetState('fig2')!;
        const app = mountApp(root, moved ? s : { ...s, k: null, d: [0, 0] }, {
          readonly: true,
          lang,
        });
        const text = words(root);
        expect(text).toContain(lang === 'en' ? 'knot' : '節点');
        // The offending sentences, not the whole widget, when this fails.
        expect(
          text.match(/[^.。\n]*(drag|arrow key|Tab to|ドラッグ|矢印)[^.。\n]*/gi) ?? [],
        ).toEqual([]);
        app.destroy();
      });

  it('the editable widget does invite one (the check above can fail)', () => {
    const root = document.createElement('div');
    document.body.append(root);
    const app = mountApp(root, presetState('fig2')!, {});
    expect(words(root)).toMatch(/knot: a point on the curve \(drag me\)/);
    app.destroy();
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
