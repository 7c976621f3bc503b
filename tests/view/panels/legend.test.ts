// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { en, ja } from '../../../src/i18n/all.ts';
import { buildModel } from '../../../src/model/model.ts';
import { presetState } from '../../../src/model/presets.ts';
import { exportSvg } from '../../../src/view/export/svg.ts';
import { Legend } from '../../../src/view/panels/legend.ts';
import { legendEntries } from '../../../src/view/panels/legendEntries.ts';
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
