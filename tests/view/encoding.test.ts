// @vitest-environment happy-dom
import { lab, rgb } from 'd3-color';
import { interpolateCividis } from 'd3-scale-chromatic';
import { describe, expect, it } from 'vitest';
import { buildModel } from '../../src/model/model.ts';
import { presetState, presets } from '../../src/model/presets.ts';
import { CLASS_T, CLASSES, classNameOf, classOf } from '../../src/view/encoding.ts';
import { tableStyles } from '../../src/view/export/svg.ts';
import { Legend } from '../../src/view/panels/legend.ts';
import { createDecayPlot } from '../../src/view/plots/decayPlot.ts';
import { createDifferencesPlot } from '../../src/view/plots/differencesPlot.ts';
import { mountFigure } from './figure/mount.ts';

/** The style an element gets from the figure's cascade (FIGURE_STYLE over attributes), from the root down. */
function resolved(el: Element): Record<string, string> {
  const chain: Element[] = [];
  for (let e: Element | null = el; e; e = e.parentElement) chain.unshift(e);
  let style: Record<string, string> = { ...tableStyles(chain[0]!, {}) };
  for (const e of chain.slice(1)) style = { ...tableStyles(e, style) };
  return style;
}

describe('the encoding', () => {
  it('is cividis, sampled where it says, lightness falling by at least 8 L* per class', () => {
    CLASSES.forEach((c, j) => {
      expect(c.index).toBe(j);
      expect(c.colour).toBe(rgb(interpolateCividis(CLASS_T[j]!)).formatHex());
    });
    for (let j = 1; j < CLASSES.length; j++) {
      const [a, b] = [lab(CLASSES[j - 1]!.colour).l, lab(CLASSES[j]!.colour).l];
      expect(a - b, `L* of class ${j - 1} vs ${j}`).toBeGreaterThanOrEqual(8);
      // The redundant cue for black-and-white print: wider with every class.
      expect(CLASSES[j]!.mark).toBeGreaterThan(CLASSES[j - 1]!.mark);
      expect(CLASSES[j]!.band).toBeGreaterThan(CLASSES[j - 1]!.band);
    }
  });

  it('puts a value in its decade, sign ignored; 0.003 and 0.04 apart', () => {
    const of = (v: number) => classOf(v).index;
    const values = [0, 1e-4, 9.9e-4, 1e-3, 0.003, 0.0099, 0.01, 0.04, 0.1, 0.46, 1, 1.73];
    expect(values.map(of)).toEqual([0, 0, 0, 1, 1, 1, 2, 2, 3, 3, 4, 4]);
    expect(of(-0.5)).toBe(3);
    expect(of(Number.NaN)).toBe(0);
    expect(of(1 - 1e-15)).toBe(4); // a D of 1 solved a hair under it
    expect(of(0.003)).not.toBe(of(0.04));
  });
});

describe('figure, legend and plots draw the same encoding', () => {
  for (const p of presets.filter((p) => !p.stress)) {
    it(`${p.id}: every + and band has its class, and the legend swatch's colour and width`, () => {
      const state = presetState(p.id)!;
      const model = buildModel(state);
      const { box, figure } = mountFigure();
      figure.render(model, state.k, { arrows: false, labels: true });
      const legendBox = document.createElement('div');
      document.body.append(legendBox);
      const legend = new Legend(legendBox);
      const swatch = (kind: string, c: number) =>
        legendBox.querySelector(`[data-testid="legend-${kind}-${c}"]`)!;
      const m = model.exact!.m;
      for (let i = 0; i <= model.n; i++) {
        const mark = box.querySelector(`[data-testid="ctrl-after-${i}"]`)!;
        const c = classOf(m[i]!);
        expect(mark.classList.contains(classNameOf(c)), `ctrl-after-${i}`).toBe(true);
        const [drawn, key] = [resolved(mark), resolved(swatch('mark', c.index))];
        expect(drawn.stroke, `ctrl-after-${i}`).toBe(c.colour);
        expect(drawn.stroke).toBe(key.stroke);
        expect(drawn['stroke-width']).toBe(key['stroke-width']);
      }
      const bands = [...box.querySelectorAll('path.ks-band')];
      const D = model.exact!.D;
      expect(bands).toHaveLength(Array.from(D).filter((v) => v > 2e-3).length);
      for (const band of bands) {
        const c = classOf(Number(band.getAttribute('data-value')));
        const style = resolved(band);
        const key = swatch('band', c.index);
        expect(style.stroke).toBe(key.getAttribute('fill'));
        expect(style['stroke-width']).toBe(key.getAttribute('height'));
        expect(style.opacity).toBe('1'); // issue 10: 0.4 made the band paler than its swatch
        expect(band.closest('[opacity]')).toBeNull();
      }
      legend.destroy();
      figure.destroy();
    });
  }

  it('fig2: the bars and the decay plot’s marks are filled in the same classes', () => {
    const state = presetState('fig2')!;
    const model = buildModel(state);
    const base = { curve: model.curve, n: model.n, k: model.k! };
    const div = document.createElement('div');
    document.body.append(div);
    const bars = createDifferencesPlot(div);
    bars.update({ ...base, first: model.first, exact: model.exact!.D, measured: null });
    const decay = createDecayPlot(div);
    decay.update({ ...base, exact: model.exact!.m, paper: null, measured: null });
    const check = (id: string, v: number) => {
      const el = div.querySelector(`[data-testid="${id}"]`)!;
      expect(el.getAttribute('fill'), id).toBe(classOf(v).colour);
      expect(el.classList.contains(classNameOf(classOf(v))), id).toBe(true);
    };
    model.exact!.D.forEach((v, j) => {
      check(`D-bar-${j + model.first}`, v);
    });
    model.exact!.m.forEach((v, i) => {
      check(`decay-point-${i}`, v);
    });
  });
});
