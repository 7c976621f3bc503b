// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { en, ja } from '../../../src/i18n/all.ts';
import { doubledEnds } from '../../../src/model/doubledEnds.ts';
import { buildModel } from '../../../src/model/model.ts';
import { presetState } from '../../../src/model/presets.ts';
import { TOKENS } from '../../../src/view/export/figureStyle.ts';
import { exportSvg } from '../../../src/view/export/svg.ts';
import { Legend } from '../../../src/view/panels/legend.ts';
import { LEGEND_INK, legendEntries } from '../../../src/view/panels/legendEntries.ts';
import { mountFigure } from '../figure/mount.ts';

describe('the Catmull–Rom entries of the key', () => {
  it('are in the panel only while the comparison is on, right after the B-spline’s two', () => {
    const box = document.createElement('div');
    const legend = new Legend(box, ja.legend);
    const ids = () => [...box.querySelectorAll('li')].map((li) => li.getAttribute('data-testid'));
    const plain = ids();
    expect(plain).not.toContain('legend-cr-before');
    legend.setCompare('catmull-rom');
    expect(ids().slice(0, 4)).toEqual([
      'legend-item-0',
      'legend-item-1',
      'legend-cr-before',
      'legend-cr-after',
    ]);
    const li = box.querySelector('[data-testid="legend-cr-after"]')!;
    expect(li.textContent).toBe(ja.legend.crAfter);
    expect(li.querySelector('path')!.getAttribute('class')).toBe('ks-cr ks-cr-after');
    legend.setCompare('catmull-rom');
    expect(box.querySelectorAll('[data-testid^="legend-cr-"]')).toHaveLength(2);
    legend.setCompare('none');
    expect(ids()).toEqual(plain);
  });

  it('go into the exported key with the figure’s own colour and dashes when on', () => {
    const { figure } = mountFigure();
    const state = presetState('fig2')!;
    figure.render(buildModel(state), state.k, {
      arrows: false,
      labels: true,
      compare: 'catmull-rom',
    });
    const plain = legendEntries(en.legend);
    const on = legendEntries(en.legend, 'catmull-rom');
    expect(on.swatches.length).toBe(plain.swatches.length + 2);
    const text = exportSvg(figure.element, state, { legend: on });
    const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
    const key = doc.querySelector('#ks-export-legend')!;
    const words = [...key.querySelectorAll('text')].map((t) => t.textContent);
    expect(words).toContain(en.legend.crBefore);
    expect(words).toContain(en.legend.crAfter);
    const dashes = [...key.querySelectorAll('path')]
      .filter((p) => p.getAttribute('stroke') === '#a3457f')
      .map((p) => p.getAttribute('stroke-dasharray'));
    expect(dashes).toEqual(['10 3 2 3', '1 4']);
    const off = exportSvg(figure.element, state, { legend: plain });
    expect(off).not.toContain(en.legend.crBefore);
  });
});

describe('the Qᵢ entry of the key (issue 25 §13)', () => {
  /** The words of the Qᵢ entry (its swatch is an SVG text "Qᵢ" of its own). */
  const qText = (box: HTMLElement) =>
    [...box.querySelectorAll('li > span')].find((span) =>
      span.textContent!.startsWith('control point Qᵢ'),
    )!.textContent!;

  it('says "Q₀ = Q₁: two in one place" only where the control points are one: the paper’s open ends', () => {
    for (const [over, said] of [
      [{}, true],
      [{ end: 'natural' as const }, false],
      [{ end: 'not-a-knot' as const }, false],
      [{ preset: 'fig3' }, false],
    ] as const) {
      const { preset = 'fig2', ...rest } = over as { preset?: string };
      const model = buildModel({ ...presetState(preset)!, ...rest });
      const pairs = doubledEnds(model);
      // The oracle: the control points themselves, before and after.
      const at = (c: Float64Array, i: number) => `${c[2 * i]},${c[2 * i + 1]}`;
      const same = (a: number, b: number) =>
        at(model.controlBefore, a) === at(model.controlBefore, b) &&
        at(model.controlAfter, a) === at(model.controlAfter, b);
      expect(same(0, 1), `${preset} ${JSON.stringify(rest)}`).toBe(said);
      expect(pairs.length > 0).toBe(said);
      const box = document.createElement('div');
      const legend = new Legend(box, en.legend);
      legend.setSame(pairs);
      expect(qText(box).includes('two in one place'), preset).toBe(said);
      expect(qText(box).includes('Q₀ = Q₁'), preset).toBe(said);
      if (said) expect(qText(box)).toContain('(Q₀ = Q₁, Q₁₂ = Q₁₁: two in one place)');
      // The saved figure's key says the same.
      const entry = legendEntries(en.legend, 'none', pairs).swatches.find(
        (s) => s.id === 'q-label',
      )!;
      expect(entry.label).toBe(qText(box));
      // And back: a switch to natural ends takes the words away.
      legend.setSame([]);
      expect(qText(box)).toBe('control point Qᵢ, row i of Table 1');
    }
    const box = document.createElement('div');
    new Legend(box, ja.legend).setSame([[0, 1]]);
    expect(box.textContent).toContain('（Q₀ = Q₁：同じ位置の2点）');
  });
});

describe('the legend’s ink', () => {
  it('is tokens.css’s paper and muted default, as the generated TOKENS has them', () => {
    expect(LEGEND_INK).toEqual({ paper: TOKENS['--ks-paper'], muted: TOKENS['--ks-muted'] });
  });
});
