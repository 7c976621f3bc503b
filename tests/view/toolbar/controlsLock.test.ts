// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { en } from '../../../src/i18n/index.ts';
import { enParts } from '../../../src/i18n/parts/en.ts';
import { createExportMenu } from '../../../src/view/export/menu.ts';
import { type ControlState, Controls, LOCKABLE } from '../../../src/view/toolbar/controls.ts';
import { addFullControls } from '../../../src/view/toolbar/fullControls.ts';

// Issue 25 §1: a held state (an exercise's question is open) turns off every control that would
// change the hidden move or carry it out, each with the reason as its title and description, and
// the reason in words at the toolbar's start; letting go gives each back as it was.

const noop = () => {};
const handlers = {
  preset: noop,
  curve: noop,
  knotCount: noop,
  addKnot: noop,
  removeKnot: noop,
  commit: noop,
  reset: noop,
  undo: noop,
  redo: noop,
  copyLink: noop,
  arrows: noop,
  fitView: noop,
  end: noop,
  compare: noop,
  mode: noop,
  degree: noop,
  spacing: noop,
  layer: noop,
};
const state = (locked: string | null): ControlState => ({
  curve: 'open',
  knotCount: 11,
  minKnots: 2,
  maxKnots: 100000,
  hasMove: true,
  canUndo: true,
  canRedo: false,
  selected: 6,
  locked,
});

function toolbar() {
  const box = document.createElement('div');
  document.body.append(box);
  const controls = new Controls(box, handlers, en.controls);
  const files = addFullControls(controls.root, [{ id: 'fig2', label: 'Fig. 2' }], handlers, {
    ...en.controls,
    ...enParts.fullControls,
  });
  createExportMenu(files, {
    svg: () => '',
    png: async () => new Blob(),
    csv: () => '',
    json: () => '',
    load: () => true,
  });
  const get = (id: string) => box.querySelector<HTMLInputElement>(`[data-testid="${id}"]`)!;
  return { box, controls, get };
}

describe('the toolbar’s lock', () => {
  it('turns every lockable control off with the reason, and gives each back as it was', () => {
    const { controls, get } = toolbar();
    controls.update(state(null), 'fig2');
    const titles = new Map(LOCKABLE.map((id) => [id, get(id).getAttribute('title')]));
    controls.update(state('Reveal first.'), 'fig2');
    const note = get('toolbar-locked');
    expect(note.hidden).toBe(false);
    expect(note.textContent).toBe('Reveal first.');
    for (const id of LOCKABLE) {
      const e = get(id);
      expect(e, id).not.toBeNull();
      expect(e.disabled, id).toBe(true);
      expect(e.getAttribute('title'), id).toBe('Reveal first.');
      expect(e.getAttribute('aria-describedby'), id).toBe(note.id);
    }
    // What a held state leaves on: looking (arrows, layers, the comparison, Fit view).
    for (const id of ['show-arrows', 'compare', 'fit-view'])
      expect(get(id).disabled, id).toBe(false);
    controls.update(state(null), 'fig2');
    expect(note.hidden).toBe(true);
    for (const id of LOCKABLE) {
      const e = get(id);
      expect(e.getAttribute('title'), id).toBe(titles.get(id) ?? null);
      expect(e.hasAttribute('aria-describedby'), id).toBe(false);
    }
    // Redo had nothing to redo before the lock: it stays off; the rest are on again.
    expect(get('redo').disabled).toBe(true);
    expect(get('undo').disabled).toBe(false);
    expect(get('commit').disabled).toBe(false);
    expect(get('export-svg').disabled).toBe(false);
    expect(get('curve-closed').disabled).toBe(false);
  });
});
