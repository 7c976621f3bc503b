// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { en, ja } from '../../../src/i18n/all.ts';
import { buildModel } from '../../../src/model/model.ts';
import { presetState } from '../../../src/model/presets.ts';
import { textWidth, wrapText } from '../../../src/view/export/legendSvg.ts';
import { exportSvg } from '../../../src/view/export/svg.ts';
import { Figure } from '../../../src/view/figure/figure.ts';
import { PLUS } from '../../../src/view/marks.ts';
import { Legend } from '../../../src/view/panels/legend.ts';
import { legendEntries } from '../../../src/view/panels/legendEntries.ts';
import { NO_HANDLERS } from '../handlers.ts';

/** Fig. 2 drawn 720 px wide, exported with `options`, parsed back by DOMParser. */
function exported(options: Parameters<typeof exportSvg>[2] = {}) {
  const box = document.createElement('div');
  document.body.append(box);
  const figure = new Figure(box, NO_HANDLERS);
  figure.resize(720);
  const state = presetState('fig2')!;
  figure.render(buildModel(state), state.k, { arrows: false, labels: true });
  const text = exportSvg(figure.element, state, options);
  const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
  return { live: figure.element, text, doc, root: doc.documentElement };
}

const texts = (el: Element | null) =>
  [...(el?.querySelectorAll('text') ?? [])].map((t) => t.textContent);

describe('the exported key and caption', () => {
  it('carries every entry of the legend panel, its classes’ colours and widths, and grows by its height', () => {
    const plain = exported();
    const { live, doc, root } = exported({ legend: legendEntries(en.legend) });
    expect(doc.querySelector('parsererror')).toBeNull();
    expect(plain.root.querySelector('#ks-export-legend')).toBeNull();
    const key = root.querySelector('#ks-export-legend')!;
    expect(key).not.toBeNull();
    // The panel and the export read one source: the panel's words are the export's.
    const panelBox = document.createElement('div');
    new Legend(panelBox, en.legend);
    const panelWords = [...panelBox.querySelectorAll('li > span')].map((s) => s.textContent);
    const keyWords = texts(key).join(' ');
    // Eight swatches (lines, ×, +, × under +, Qᵢ, knot, old place) and the classes' meaning.
    expect(panelWords.length).toBe(9);
    for (const w of panelWords.slice(0, 8)) expect(texts(key)).toContain(w);
    expect(keyWords.replace(/\s+/g, ' ')).toContain(
      panelWords[8]!.split(' ').slice(0, 4).join(' '),
    );
    // The encoding's classes: the panel's bands and + marks in the export's colours and widths.
    const panelBands = [...panelBox.querySelectorAll('[data-testid^="legend-band-"]')].map((r) =>
      r.getAttribute('fill'),
    );
    const keyBands = [...key.querySelectorAll('rect')]
      .map((r) => r.getAttribute('fill'))
      .filter((f) => f !== '#ffffff');
    expect(panelBands.length).toBe(4);
    expect(keyBands).toEqual(panelBands);
    // Drawn, not zero-sized: the export keeps a rect's width and height.
    for (const r of key.querySelectorAll('rect')) {
      expect(Number(r.getAttribute('width'))).toBeGreaterThan(0);
      expect(Number(r.getAttribute('height'))).toBeGreaterThan(0);
    }
    const strokes = (el: Element, sel: string) =>
      [...el.querySelectorAll(sel)].map(
        (p) => `${p.getAttribute('stroke')} ${p.getAttribute('stroke-width')}`,
      );
    const panelMarks = strokes(panelBox, '[data-testid^="legend-mark-"]');
    expect(panelMarks.length).toBe(5);
    // The key's + marks (the export writes styles as attributes and drops classes): the two
    // swatches' (class 2), then one per class.
    expect(strokes(key, `path[d="${PLUS}"]`).slice(2)).toEqual(panelMarks);
    for (const w of ['< 10⁻³', '≥ 1', 'Qᵢ']) expect(texts(key)).toContain(w);
    // The swatches are styled as the figure's marks: the dashed after-curve is in both.
    const after = [...root.querySelectorAll('path[stroke-dasharray="7 5"]')];
    expect(after.length).toBe(2);
    expect(after[1]!.closest('#ks-export-legend')).not.toBeNull();
    expect(after[0]!.getAttribute('stroke')).toBe(after[1]!.getAttribute('stroke'));
    // The figure keeps its size; the document grows by the key, drawn below it.
    const h = Number(live.getAttribute('height'));
    const total = Number(root.getAttribute('height'));
    expect(total).toBeGreaterThan(h + 60);
    expect(key.getAttribute('transform')).toBe(`translate(0,${h})`);
    expect(root.getAttribute('viewBox')).toBe(`0 0 720 ${total}`);
    expect(root.querySelector('rect')!.getAttribute('height')).toBe(String(total));
    expect(Number(plain.root.getAttribute('height'))).toBe(h);
  });

  it('speaks the widget’s language (Japanese)', () => {
    const { root } = exported({ legend: legendEntries(ja.legend) });
    const words = texts(root.querySelector('#ks-export-legend'));
    expect(words).toContain(ja.legend.before);
    expect(words).toContain(ja.legend.ctrlAfter);
  });

  it('adds a caption, escaped, wrapped and line by line; none when empty', () => {
    const hostile = 'Figure 1: "a" <script>alert(1)</script> & <b>bold</b>';
    const long = 'word '.repeat(60).trim();
    const { text, doc, root } = exported({
      legend: legendEntries(),
      caption: `${hostile}\n${long}`,
    });
    expect(doc.querySelector('parsererror')).toBeNull();
    expect(text).not.toContain('<script');
    expect(text).not.toContain('<b>');
    expect(text).toContain('&lt;script&gt;');
    const caption = root.querySelector('#ks-export-caption')!;
    const lines = texts(caption);
    expect(lines[0]).toBe(hostile);
    expect(lines.length).toBeGreaterThanOrEqual(3); // the long line wraps
    expect(lines.slice(1).join(' ')).toBe(long);
    expect(root.querySelectorAll('script')).toHaveLength(0);
    const empty = exported({ legend: legendEntries(), caption: '  \n ' });
    expect(empty.root.querySelector('#ks-export-caption')).toBeNull();
    const taller = Number(root.getAttribute('height')) - Number(empty.root.getAttribute('height'));
    expect(taller).toBe(8 + lines.length * 19);
  });
});

describe('wrapText', () => {
  it('keeps every line within the width, breaks at spaces and at newlines', () => {
    const lines = wrapText(
      'The moved knot’s control point moves about √3 times as far.\nNext',
      200,
      14,
    );
    expect(lines.at(-1)).toBe('Next');
    for (const l of lines) expect(textWidth(l, 14)).toBeLessThanOrEqual(200);
    expect(lines.slice(0, -1).join(' ')).toBe(
      'The moved knot’s control point moves about √3 times as far.',
    );
  });
  it('breaks Japanese between characters, never before 、 or 。', () => {
    const text = '節点を一つ動かすと、制御点はすべて動く。'.repeat(4);
    const lines = wrapText(text, 150, 14);
    expect(lines.join('')).toBe(text);
    expect(lines.length).toBeGreaterThan(3);
    for (const l of lines) expect(l).not.toMatch(/^[、。]/);
  });
  it('cuts a word longer than a line', () => {
    const lines = wrapText('x'.repeat(100), 100, 10);
    expect(lines.join('')).toBe('x'.repeat(100));
    for (const l of lines) expect(textWidth(l, 10)).toBeLessThanOrEqual(100);
  });
});
