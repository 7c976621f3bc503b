// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { mountApp } from '../../src/app/mount.ts';
import { presetState } from '../../src/model/presets.ts';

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
