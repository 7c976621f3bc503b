// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { en } from '../../../src/i18n/index.ts';
import { ja } from '../../../src/i18n/ja.ts';
import { enParts } from '../../../src/i18n/parts/en.ts';
import { jaParts } from '../../../src/i18n/parts/ja.ts';
import { endsFor, solvedEnd } from '../../../src/model/state.ts';
import type { Degree } from '../../../src/spline/degree.ts';
import type { End } from '../../../src/spline/index.ts';
import type { Spacing } from '../../../src/spline/spacing.ts';
import { type ControlState, Controls } from '../../../src/view/toolbar/controls.ts';
import { addFullControls } from '../../../src/view/toolbar/fullControls.ts';

// Issue 27: beyond the paper's uniform cubic the curve is solved with not-a-knot ends (natural
// at an odd degree when asked): the Ends menu shows the end in force, never the paper's Q₀ = Q₁
// it does not use, and turns off the ends this degree cannot have, saying why.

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

function menu(lang = en) {
  const box = document.createElement('div');
  document.body.append(box);
  const controls = new Controls(box, handlers, {
    ...lang.controls,
    ...(lang === ja ? jaParts : enParts).fullControls,
  });
  addFullControls(controls.root, [{ id: 'fig2', label: 'Fig. 2' }], handlers, {
    ...lang.controls,
    ...(lang === ja ? jaParts : enParts).fullControls,
  });
  const select = box.querySelector<HTMLSelectElement>('[data-testid="end"]')!;
  const show = (end: End, degree: Degree, spacing: Spacing) => {
    const s = { curve: 'open' as const, end, degree, spacing };
    const shown: ControlState = {
      curve: 'open',
      knotCount: 11,
      minKnots: 2,
      maxKnots: 100000,
      hasMove: false,
      canUndo: false,
      canRedo: false,
      selected: null,
      end: solvedEnd(s),
      ends: endsFor(s),
      degree,
      spacing,
    };
    controls.update(shown, 'fig2');
  };
  const off = () => [...select.options].filter((o) => o.disabled).map((o) => o.value);
  return { select, show, off };
}

describe('the Ends menu beyond the paper’s cubic', () => {
  it('offers all three ends for the paper’s uniform cubic and shows the state’s', () => {
    const { select, show, off } = menu();
    for (const end of ['paper', 'natural', 'not-a-knot'] as const) {
      show(end, 3, 'uniform');
      expect(select.value).toBe(end);
      expect(off()).toEqual([]);
    }
  });

  it('at another degree or spacing shows not-a-knot for the paper’s ends, with the paper’s off', () => {
    const { select, show, off } = menu();
    for (const [degree, spacing] of [
      [5, 'uniform'],
      [3, 'chord'],
      [3, 'centripetal'],
    ] as const) {
      show('paper', degree, spacing);
      expect(select.value, `${degree} ${spacing}`).toBe('not-a-knot');
      expect(off()).toEqual(['paper']);
      const paper = select.querySelector<HTMLOptionElement>('option[value="paper"]')!;
      expect(paper.title).toBe(en.controls.endUnavailable('paper'));
      show('natural', degree, spacing);
      expect(select.value).toBe('natural');
    }
  });

  it('at an even degree has no natural ends either', () => {
    const { select, show, off } = menu(ja);
    for (const degree of [2, 4] as const) {
      show('natural', degree, 'uniform');
      expect(select.value).toBe('not-a-knot');
      expect(off()).toEqual(['paper', 'natural']);
      const natural = select.querySelector<HTMLOptionElement>('option[value="natural"]')!;
      expect(natural.title).toBe(ja.controls.endUnavailable('natural'));
    }
  });

  it('gives the ends back, without their titles, when the paper’s cubic comes back', () => {
    const { select, show, off } = menu();
    show('paper', 2, 'uniform');
    show('paper', 3, 'uniform');
    expect(select.value).toBe('paper');
    expect(off()).toEqual([]);
    expect([...select.options].map((o) => o.title)).toEqual(['', '', '']);
  });
});

describe('endsFor and solvedEnd', () => {
  it('agree: the solved end is one the degree has, and the state’s own where it can be', () => {
    for (const curve of ['open', 'closed'] as const)
      for (const degree of [2, 3, 4, 5] as const)
        for (const spacing of ['uniform', 'chord', 'centripetal'] as const)
          for (const end of ['paper', 'natural', 'not-a-knot'] as const) {
            const s = { curve, degree, spacing, end };
            const ends = endsFor(s);
            const solved = solvedEnd(s);
            if (curve === 'closed') {
              expect(ends).toEqual([]);
              expect(solved).toBeUndefined();
              continue;
            }
            expect(ends).toContain(solved);
            expect(solved === end).toBe(ends.includes(end));
            expect(ends.includes('paper')).toBe(degree === 3 && spacing === 'uniform');
            expect(ends.includes('natural')).toBe(degree % 2 === 1);
          }
  });
});
