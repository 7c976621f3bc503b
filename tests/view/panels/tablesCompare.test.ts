// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { enParts, jaParts } from '../../../src/i18n/all.ts';
import { buildModel } from '../../../src/model/model.ts';
import { presetState } from '../../../src/model/presets.ts';
import { catmullRomDifferences } from '../../../src/spline/index.ts';
import { PAPER_COLUMN, Tables } from '../../../src/view/panels/tables.ts';

/** Table 2 of a preset with the comparison given, in a detached element. */
function table2(id: string, compare?: 'none' | 'catmull-rom', strings = enParts.tables) {
  const el = document.createElement('div');
  const tables = new Tables(null, el, strings);
  const model = buildModel(presetState(id)!);
  if (compare) tables.setCompare(compare);
  tables.render(model);
  return { el, tables, model };
}

const rows = (el: Element) => [
  ...el.querySelectorAll<HTMLTableRowElement>('tr[data-testid^="D-"]'),
];

describe('Table 2 with the Catmull–Rom comparison', () => {
  it('has no such column, hook or paragraph unless it is on', () => {
    const { el } = table2('fig2');
    expect(rows(el).some((tr) => tr.hasAttribute('data-catmull-rom'))).toBe(false);
    expect(el.textContent).not.toContain(enParts.tables.crHead);
    expect(el.querySelector('[data-testid="compare-note"]')).toBeNull();
  });

  for (const id of ['fig2', 'fig3', 'zigzag', 'letter-d']) {
    it(`${id}: a "Catmull–Rom Dᵢ" column beside the exact D, data-catmull-rom in full precision on every row`, () => {
      const { el, model } = table2(id, 'catmull-rom');
      const heads = [...el.querySelectorAll('thead th')];
      expect(heads[1]!.textContent).toBe(enParts.tables.head2[1]);
      expect(heads[2]!.textContent).toBe(enParts.tables.crHead);
      // The paper's columns keep their class, one place further right; measured stays last.
      expect(heads.map((h) => h.classList.contains(PAPER_COLUMN))).toEqual([
        false,
        false,
        false,
        true,
        true,
        true,
        false,
      ]);
      const oracle = catmullRomDifferences(model.knotsBefore.length / 2, model.k!, model.curve);
      const shown = rows(el);
      expect(shown.length).toBeGreaterThan(0);
      for (const tr of shown) {
        const j = Number(tr.dataset.testid!.slice(2)) - model.first;
        expect(Number(tr.dataset.catmullRom)).toBe(oracle[j]);
        expect(tr.cells[2]!.textContent).toBe(oracle[j]!.toFixed(6));
        expect(tr.cells.length).toBe(heads.length);
      }
    });
  }

  it('says the trade-off with this move’s numbers, in English and Japanese', () => {
    const { el } = table2('fig2', 'catmull-rom');
    const note = el.querySelector<HTMLElement>('[data-testid="compare-note"]')!;
    const text = note.textContent!;
    expect(text).toContain('Catmull–Rom changes 4 segments (1, 1, 7.4 %, 7.4 %)');
    // Exact Table 2(a): D_3 = D_8 = 0.036640.
    expect(text).toContain('the B-spline changes all 10, the third away by 3.7 %');
    const jump = Number(note.dataset.crJump);
    expect(jump).toBeGreaterThan(0);
    expect(text).toContain(`largest jump here: ${jump.toPrecision(3)}, at P`);
    expect(Number(note.dataset.bJump)).toBeLessThan(1e-9 * jump);
    const { el: jel } = table2('fig2', 'catmull-rom', jaParts.tables);
    const jtext = jel.querySelector('[data-testid="compare-note"]')!.textContent!;
    expect(jtext).toContain('4 セグメント（1、1、7.4 %、7.4 %）');
    expect(jtext).toContain('全 10 セグメント');
    expect(jtext).toMatch(/。$/);
  });

  it('setCompare turns it on and off again, redrawing the tables', () => {
    const { el, tables } = table2('fig3');
    tables.setCompare('catmull-rom');
    expect(rows(el).every((tr) => tr.hasAttribute('data-catmull-rom'))).toBe(true);
    expect(el.querySelector('[data-testid="compare-note"]')).not.toBeNull();
    tables.setCompare('none');
    expect(rows(el).some((tr) => tr.hasAttribute('data-catmull-rom'))).toBe(false);
    expect(el.querySelector('[data-testid="compare-note"]')).toBeNull();
  });
});
