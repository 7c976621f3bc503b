// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { en } from '../../../src/i18n/en.ts';
import { BEYOND_FRAME_LIMIT } from '../../../src/model/beyond.ts';
import { buildModel, setMovedKnot, shiftKnot } from '../../../src/model/model.ts';
import { presetState } from '../../../src/model/presets.ts';
import type { AppState } from '../../../src/model/state.ts';
import { BeyondLayer } from '../../../src/parts/figure/beyond.ts';
import { mountFigure } from '../../view/figure/mount.ts';

/** `count` knots on a wave, open. */
function wave(count: number): Float64Array {
  const knots = new Float64Array(2 * count);
  for (let j = 0; j < count; j++) {
    knots[2 * j] = (100 * j) / count;
    knots[2 * j + 1] = 50 + 18 * Math.sin(j * 0.6);
  }
  return knots;
}

/** The layer over a mounted figure of `state`, drawn once (a render). */
function mount(state: AppState) {
  const { box, figure } = mountFigure();
  const model = buildModel(state);
  figure.render(model, state.k, { arrows: false, labels: false });
  const layer = new BeyondLayer(box, figure, en.figure, null);
  expect(layer.render(state)).toBeNull();
  const q = (id: string) => box.querySelector(`[data-testid="${id}"]`)!;
  return { box, figure, layer, model, q };
}

describe('the figure’s beyond layer', () => {
  it('is on only beyond the cubic: the class that hides the cubic, the note, the curves', () => {
    const fig2 = presetState('fig2')!;
    const { box, layer, q } = mount({ ...fig2, degree: 4, spacing: 'chord' });
    expect(box.classList.contains('ks-beyond-on')).toBe(true);
    expect(box.nextElementSibling!.textContent).toBe(
      en.figure.beyondNote(4, 'chord', 'not-a-knot'),
    );
    expect(q('beyond-after').getAttribute('visibility')).toBe('visible');
    expect(q('beyond-before').getAttribute('d')).toMatch(/^M/);
    layer.render(null);
    expect(box.classList.contains('ks-beyond-on')).toBe(false);
    expect((box.nextElementSibling as HTMLElement).hidden).toBe(true);
  });

  it('a drag frame re-solves the after-curve up to the limit, and hides it above', () => {
    for (const [count, resolves] of [
      [200, true],
      [BEYOND_FRAME_LIMIT + 1, false],
    ] as const) {
      const state: AppState = { curve: 'open', knots: wave(count), k: 5, d: [0, 0], degree: 5 };
      const { layer, model, q } = mount(state);
      const after = q('beyond-after');
      const drawn = after.getAttribute('d');
      setMovedKnot(model, 5);
      shiftKnot(model, 0, 3);
      layer.frame(model);
      if (resolves) {
        expect(after.getAttribute('visibility')).toBe('visible');
        expect(after.getAttribute('d')).not.toBe(drawn);
      } else {
        expect(after.getAttribute('visibility')).toBe('hidden');
        expect(after.getAttribute('d')).toBe(drawn);
      }
    }
  });

  it('says the library’s sentence when the state cannot be solved, and draws no curve', () => {
    const { box, figure } = mountFigure();
    const knots = Float64Array.of(0, 0, 10, 5, 20, 0);
    const state: AppState = { curve: 'open', knots, k: null, d: [0, 0], degree: 5 };
    figure.render(buildModel(state), null, { arrows: false, labels: false });
    const layer = new BeyondLayer(box, figure, en.figure, null);
    expect(layer.render(state)).toMatch(/knots/);
    expect(layer.model).toBeNull();
  });
});
