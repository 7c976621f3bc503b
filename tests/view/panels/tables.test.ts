// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { jaParts } from '../../../src/i18n/all.ts';
import { buildModel } from '../../../src/model/model.ts';
import { presetState } from '../../../src/model/presets.ts';
import { CHECK_PAPER, PAPER_COLUMN, Tables } from '../../../src/view/panels/tables.ts';
import { exact, printed } from '../../spline/tables.ts';

/** Renders Table 2 of a preset into a detached element. */
function table2(id: string, strings?: typeof jaParts.tables): HTMLElement {
  const el = document.createElement('div');
  new Tables(null, el, strings).render(buildModel(presetState(id)!));
  return el;
}

const round4 = (v: number) => Math.round(v * 1e4) / 1e4;

describe('Table 2: printed, from the printed Table 1, exact', () => {
  for (const [id, t2, dExact, first] of [
    ['fig2', printed.t2a, exact.dOpen, 1],
    ['fig3', printed.t2b, exact.dClosed, 0],
  ] as const) {
    it(`${id}: every printed D_i is the rounding of its "from printed Table 1" neighbour`, () => {
      const el = table2(id);
      t2.forEach((p, j) => {
        const tr = el.querySelector<HTMLTableRowElement>(`tr[data-testid="D-${j + first}"]`)!;
        const fp = Number(tr.dataset.fromPrinted);
        expect(round4(fp), `D_${j + first}`).toBe(p);
        expect(Number(tr.dataset.printed)).toBe(p);
        expect(tr.cells[2]!.textContent).toBe(p.toFixed(4));
        expect(tr.cells[3]!.textContent).toBe(fp.toFixed(6));
        expect(Number(tr.dataset.exact)).toBeCloseTo(dExact[j]!, 6);
        // An explanation exactly where the exact value does not round to the print.
        const reason = tr.cells[2]!.dataset.reason;
        if (round4(dExact[j]!) === p) expect(reason, `D_${j + first}`).toBeUndefined();
        else expect(reason).toContain(`from the printed Table 1 ${fp.toFixed(6)}`);
      });
    });
  }

  it('names Table 1’s m_5 = −0.4643 where it moves D_4 (and only rounding for closed D_3)', () => {
    const open = table2('fig2');
    const d4 = open.querySelector('tr[data-testid="D-4"]')!.querySelector('[data-reason]')!;
    expect(d4.getAttribute('data-reason')).toContain('m₅ = −0.4643 (exact −0.4641)');
    expect(d4.getAttribute('data-reason')).toContain('m₄ = 0.1244 (exact 0.1243)');
    const d2 = open.querySelector('tr[data-testid="D-2"]')!.querySelector('[data-reason]')!;
    expect(d2.getAttribute('data-reason')).toContain('m₄ = 0.1244');
    expect(d2.getAttribute('data-reason')).not.toContain('m₅');
    const closed = table2('fig3');
    const d3 = closed.querySelector('tr[data-testid="D-3"]')!.querySelector('[data-reason]')!;
    expect(d3.getAttribute('data-reason')).toContain('rounding alone');
  });

  it('states the computed check: 16 of 16 from the printed Table 1, 12 of 16 exact', () => {
    const open = table2('fig2').querySelector<HTMLElement>('[data-testid="table2-provenance"]')!;
    expect(open.dataset.reproduced).toBe('16/16');
    expect(open.dataset.exactReproduced).toBe('12/16');
    expect(open.textContent).toContain('reproduces 10 of 10 printed values here (16 of 16');
    expect(open.textContent).toContain('the exact Dᵢ reproduce 7 of 10 (12 of 16)');
    const closed = table2('fig3').querySelector('[data-testid="table2-provenance"]')!;
    expect(closed.textContent).toContain('6 of 6');
    expect(closed.textContent).toContain('5 of 6');
    const jaNote = table2('fig2', jaParts.tables).querySelector(
      '[data-testid="table2-provenance"]',
    )!;
    expect(jaNote.textContent).toContain('16 個のうち 16 個');
  });

  it('shows neither the column’s numbers nor the check beyond the paper’s examples', () => {
    const el = table2('zigzag');
    expect(el.querySelector('[data-testid="table2-provenance"]')).toBeNull();
    const tr = el.querySelector<HTMLTableRowElement>('tr[data-testid^="D-"]')!;
    expect(tr.hasAttribute('data-from-printed')).toBe(false);
    expect(tr.cells[3]!.textContent).toBe('—');
    expect(tr.cells.length).toBe(6);
  });
});

describe('the column policy: exact and measured, the paper’s columns on “check the paper”', () => {
  /** Both tables in a section, as the widget lays them out. */
  function mount(options?: ConstructorParameters<typeof Tables>[3]) {
    const section = document.createElement('section');
    const [t1, t2] = [document.createElement('div'), document.createElement('div')];
    section.append(t1, t2);
    const tables = new Tables(t1, t2, undefined, options);
    tables.render(buildModel(presetState('fig2')!));
    return { section, t1, t2, tables };
  }
  /** The header cells of a table that CSS hides unless the box has CHECK_PAPER. */
  const paperHeads = (el: HTMLElement) =>
    [...el.querySelectorAll(`thead th.${PAPER_COLUMN}`)].map((th) => th.textContent);

  it('marks printed, from printed Table 1 and formula (cells, heads, the provenance note) as the paper’s', () => {
    const { t1, t2 } = mount();
    expect(paperHeads(t1)).toEqual(['printed', 'paper formula']);
    expect(paperHeads(t2)).toEqual(['printed', 'from printed Table 1', 'paper formula']);
    const row = t2.querySelector<HTMLTableRowElement>('tr[data-testid="D-4"]')!;
    expect([...row.cells].map((c) => c.classList.contains(PAPER_COLUMN))).toEqual([
      false,
      false,
      true,
      true,
      true,
      false,
    ]);
    expect(t2.querySelector('[data-testid="table2-provenance"]')!.classList).toContain(
      PAPER_COLUMN,
    );
    // The student's columns are never the paper's.
    const m6 = t1.querySelector<HTMLTableRowElement>('tr[data-testid="m-6"]')!;
    expect(m6.cells[1]!.classList.contains(PAPER_COLUMN)).toBe(false);
    expect(m6.cells[4]!.classList.contains(PAPER_COLUMN)).toBe(false);
  });

  it('starts off, puts its switch first in the section, and reports each change', () => {
    const changes: boolean[] = [];
    const { section, t1, t2 } = mount({ onCheckPaper: (on) => changes.push(on) });
    const input = section.querySelector<HTMLInputElement>('[data-testid="check-paper"]')!;
    expect(section.firstElementChild!.contains(input)).toBe(true);
    expect(input.checked).toBe(false);
    expect(t1.classList.contains(CHECK_PAPER) || t2.classList.contains(CHECK_PAPER)).toBe(false);
    input.checked = true;
    input.dispatchEvent(new Event('change'));
    expect(t1.classList.contains(CHECK_PAPER) && t2.classList.contains(CHECK_PAPER)).toBe(true);
    input.checked = false;
    input.dispatchEvent(new Event('change'));
    expect(t1.classList.contains(CHECK_PAPER)).toBe(false);
    expect(changes).toEqual([true, false]);
  });

  it('starts on when asked, and a re-render keeps it', () => {
    const { section, t1, tables } = mount({ checkPaper: true });
    expect(section.querySelector<HTMLInputElement>('[data-testid="check-paper"]')!.checked).toBe(
      true,
    );
    tables.render(buildModel(presetState('fig3')!));
    expect(t1.classList.contains(CHECK_PAPER)).toBe(true);
  });

  it('says under Table 1 why n is not the knot count, from the model', () => {
    const { t1, tables } = mount();
    expect(t1.querySelector('[data-testid="n-note"]')!.textContent).toBe(
      'n = 12 is the paper’s: control points Q₀ … Q₁₂ (Q₀ = Q₁, Q₁₂ = Q₁₁ by the end conditions), n − 1 knots P₁ … P₁₁.',
    );
    tables.render(buildModel(presetState('circle')!));
    expect(t1.querySelector('[data-testid="n-note"]')!.textContent).toBe(
      'n = 7 is the paper’s: control points Q₀ … Q₇, n + 1 knots P₀ … P₇.',
    );
  });
});

describe('control mode tables (issue 11)', () => {
  it('show ΔQ (1 at k) and D of moving Q_k, with the knot move of P_k beside it, headed as such', () => {
    const t1 = document.createElement('div');
    const t2 = document.createElement('div');
    const s = {
      ...presetState('fig2')!,
      k: 6,
      d: [0, 6] as [number, number],
      mode: 'control' as const,
    };
    const model = buildModel(s);
    new Tables(t1, t2).render(model);
    expect(t1.querySelector('caption')!.textContent).toMatch(/moving control point Qₖ/);
    expect([...t2.querySelectorAll('th[scope="col"]')].map((th) => th.textContent)).toEqual([
      'i',
      'Dᵢ ÷ |ΔQₖ|, moving Qₖ',
      'Dᵢ ÷ |ΔPₖ|, moving knot Pₖ instead',
      'printed',
      'from printed Table 1',
      'paper formula',
      'measured',
    ]);
    const m = (i: number) =>
      Number(t1.querySelector<HTMLElement>(`[data-testid="m-${i}"]`)!.dataset.exact);
    expect(Array.from({ length: 13 }, (_, i) => m(i))).toEqual([
      0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0,
    ]);
    const knotD = buildModel({ ...s, mode: undefined }).exact!.D;
    for (let i = 1; i <= 10; i++) {
      const tr = t2.querySelector<HTMLTableRowElement>(`[data-testid="D-${i}"]`)!;
      const want = { 4: 1 / 6, 5: 2 / 3, 6: 2 / 3, 7: 1 / 6 }[i] ?? 0;
      expect(Number(tr.dataset.exact)).toBeCloseTo(want, 15);
      if (want === 0) expect(Number(tr.dataset.exact)).toBe(0);
      expect(Number(tr.dataset.knotMove)).toBe(knotD[i - 1]);
      expect(tr.cells[2]!.textContent).toBe(knotD[i - 1]!.toFixed(6));
      // The paper's columns keep their class; printed is "—" (the paper has no control mode).
      expect(tr.cells[3]!.classList.contains(PAPER_COLUMN)).toBe(true);
      expect(tr.cells[3]!.textContent).toBe('—');
      expect(Number(tr.dataset.measured)).toBeCloseTo(want, 3);
    }
  });
});
