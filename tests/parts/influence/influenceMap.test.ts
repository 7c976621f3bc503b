// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { TEACH_CATALOGUES } from '../../../src/i18n/all.ts';
import { en } from '../../../src/i18n/en.ts';
import { ja } from '../../../src/i18n/ja.ts';
import { buildModel, type Model } from '../../../src/model/model.ts';
import { presetState } from '../../../src/model/presets.ts';
import type { AppState } from '../../../src/model/state.ts';
import { createInfluencePart } from '../../../src/parts/influence/influenceMap.ts';
import { influenceCellColour } from '../../../src/parts/influence/influenceScale.ts';
import type { Part, PartHost } from '../../../src/parts/part.ts';
import { shiftMultipliers } from '../../../src/spline/index.ts';
import { readable } from '../../../src/view/format.ts';
import { denseMatrix, denseSolve } from '../../helpers.ts';
import { denseAllMultipliers } from '../../spline/dense.ts';

/** The part in a fresh section, on a host whose select() redraws it as the widget does. */
function mount(state: AppState, lang: 'en' | 'ja' = 'en') {
  const slot = document.createElement('section');
  document.body.append(slot);
  const selected: number[] = [];
  const host = {
    controller: { model: buildModel(state) as Model, selected: state.k, state },
    strings: lang === 'en' ? en : ja,
    select(k: number) {
      selected.push(k);
      host.controller.selected = k;
      part.render();
    },
  };
  // A test host: the map reads the model, the selection and (for its cubic-only line) the
  // state's degree and spacing, and selects through it.
  const part = createInfluencePart(
    host as unknown as PartHost,
    new Map([['influence', slot]]),
    TEACH_CATALOGUES[lang].influence,
  ) as Required<Pick<Part, 'render'>> & Part;
  part.render();
  return {
    slot,
    host,
    part,
    selected,
    map: slot.querySelector<SVGSVGElement>('[data-testid="influence-map"]')!,
  };
}

const key = (el: Element, k: string) =>
  el.dispatchEvent(new KeyboardEvent('keydown', { key: k, bubbles: true, cancelable: true }));

describe('the influence map', () => {
  it('says in one line, before its slot, that it is about the uniform cubic when the state is not', () => {
    const fig2 = presetState('fig2')!;
    for (const [state, shown] of [
      [fig2, false],
      [{ ...fig2, degree: 4 as const }, true],
      [{ ...fig2, spacing: 'centripetal' as const }, true],
    ] as const) {
      const { slot, part } = mount(state);
      part.render();
      const line = slot.previousElementSibling as HTMLElement;
      expect(line.dataset.testid).toBe('cubic-only-part');
      expect(line.hidden).toBe(!shown);
      if (shown)
        expect(line.textContent).toMatch(
          /^This section is about the paper's uniform cubic; the figure shows degree [34] with /,
        );
      part.destroy();
      expect(line.isConnected).toBe(false);
    }
  });

  it('draws every cell of Fig. 2 with the exact m_i as data-value, checked against a dense inverse', () => {
    const { slot } = mount(presetState('fig2')!);
    const cells = slot.querySelectorAll('[data-testid^="influence-"][data-value]');
    expect(cells.length).toBe(11 * 13);
    const dense = denseAllMultipliers(12, 'paper')!;
    for (let k = 1; k <= 11; k++) {
      const exact = shiftMultipliers(12, k, 'open');
      for (let i = 0; i <= 12; i++) {
        const cell = slot.querySelector(`[data-testid="influence-${k}-${i}"]`)!;
        const v = Number(cell.getAttribute('data-value'));
        expect(cell.getAttribute('data-value')).toBe(String(exact[i]));
        expect(Math.abs(v - dense[i * 11 + k - 1]!)).toBeLessThan(1e-12);
        expect(cell.getAttribute('fill')).toBe(influenceCellColour(v));
      }
    }
    // The caption is computed from the cells: the band's ratio on row 6, the ends' m_1.
    const caption = slot.querySelector('[data-testid="influence-caption"]')!.textContent!;
    expect(caption).toContain('None of the 143 cells is zero');
    expect(caption).toContain(`by −${(0.464098 / 1.732049).toFixed(4)}`);
    expect(caption).toContain('P₁ moves its Q₁ by 1.268');
    expect(slot.querySelector<HTMLElement>('[data-testid="influence-window"]')!.hidden).toBe(true);
  });

  it('colours up to the largest |m| and says it in the legend: 1.73 for Fig. 2, 5.43 not-a-knot', () => {
    const legend = (slot: HTMLElement) =>
      slot.querySelector('.ks-influence-bar-title')!.textContent!;
    const fig2 = mount(presetState('fig2')!).slot;
    expect(legend(fig2)).toContain('10⁻⁴ … 1.73,');
    // The bar's outer ticks are the top, labelled with it: not ±1.
    const ticks = (slot: HTMLElement) =>
      [...slot.querySelectorAll('[data-testid="influence-legend"] .tick text')]
        .map((t) => t.textContent)
        .filter(Boolean);
    expect(ticks(fig2).at(-1)).toBe('1.73');
    expect(ticks(fig2)[0]).toBe('−1.73');
    expect(ticks(fig2)).not.toContain('1');
    const { slot } = mount({ ...presetState('fig2')!, end: 'not-a-knot' });
    // The oracle: the dense inverse of not-a-knot's A; its largest |m| is m₀ of row P₂, −5.43.
    const dense = denseAllMultipliers(12, 'not-a-knot')!;
    const m0 = dense[0 * 11 + 2 - 1]!;
    expect(Math.max(...[...dense].map(Math.abs))).toBe(Math.abs(m0));
    expect(m0).toBeCloseTo(-5.4291, 4);
    expect(legend(slot)).toContain('10⁻⁴ … 5.43,');
    expect(ticks(slot).at(-1)).toBe('5.43');
    expect(slot.querySelector('[data-testid="influence-legend"]')!.getAttribute('aria-label')).toBe(
      legend(slot),
    );
    // m₀ is the deepest red, at the top of the scale; √3 on the diagonal is not.
    const fill = (k: number, i: number) =>
      slot.querySelector(`[data-testid="influence-${k}-${i}"]`)!.getAttribute('fill');
    expect(fill(2, 0)).toBe(influenceCellColour(-1, 1));
    const interior = dense[6 * 11 + 6 - 1]!;
    expect(interior).toBeCloseTo(Math.sqrt(3), 3);
    expect(fill(6, 6)).not.toBe(influenceCellColour(1, 1));
    expect(fill(6, 6)).toBe(influenceCellColour(interior, Math.abs(m0)));
  });

  it('reads a cell’s value under the map: pointed at, tapped, or by ← and → on the focused map', () => {
    const { slot, map, selected } = mount(presetState('fig2')!);
    const readout = slot.querySelector<HTMLElement>('[data-testid="cell-readout"]')!;
    expect(readout.getAttribute('aria-live')).toBe('polite');
    expect(map.getAttribute('aria-describedby')).toContain(readout.id);
    // The selected row's diagonal to start with: m₆ of P₆.
    expect(readout.textContent).toBe('Cell P₆, Q₆: m₆ = 1.732, so ΔQ₆ = 1.732 ΔP₆.');
    expect(readout.dataset.value).toBe(String(shiftMultipliers(12, 6, 'open')[6]));
    // ← → along the row, and the readout follows, through format.ts (U+2212).
    expect(key(map, 'ArrowRight')).toBe(false);
    expect(readout.textContent).toBe('Cell P₆, Q₇: m₇ = −0.4641, so ΔQ₇ = −0.4641 ΔP₆.');
    key(map, 'ArrowRight');
    key(map, 'ArrowRight');
    expect(readout.dataset.i).toBe('9');
    expect(Number(readout.dataset.value)).toBe(shiftMultipliers(12, 6, 'open')[9]);
    expect(selected).toEqual([]); // reading is not selecting
    for (let j = 0; j < 20; j++) key(map, 'ArrowLeft');
    expect(readout.dataset.i).toBe('0'); // stops at the first column
    // A mouse pointing at a cell reads it, without selecting; leaving goes back to the keys' cell.
    const cell = slot.querySelector('[data-testid="influence-2-5"]')!;
    cell.dispatchEvent(new PointerEvent('pointermove', { bubbles: true, pointerType: 'mouse' }));
    expect(readout.dataset.k).toBe('2');
    expect(readout.dataset.i).toBe('5');
    expect(Number(readout.dataset.value)).toBe(shiftMultipliers(12, 2, 'open')[5]);
    expect(selected).toEqual([]);
    map.dispatchEvent(new PointerEvent('pointerleave', { pointerType: 'mouse' }));
    expect(readout.dataset.k).toBe('6');
    expect(readout.dataset.i).toBe('0');
    // A tap (a click) selects the row and reads the cell tapped.
    slot
      .querySelector('[data-testid="influence-3-8"]')!
      .dispatchEvent(new MouseEvent('click', { bubbles: true }));
    expect(selected).toEqual([3]);
    expect(readout.textContent).toBe(
      `Cell P₃, Q₈: m₈ = ${readable(shiftMultipliers(12, 3, 'open')[8]!, 4)}, so ΔQ₈ = ${readable(shiftMultipliers(12, 3, 'open')[8]!, 4)} ΔP₃.`,
    );
    // Another row by ↓: its own diagonal.
    key(map, 'ArrowDown');
    expect(readout.dataset.k).toBe('4');
    expect(readout.dataset.i).toBe('4');
  });

  it('says why a cell is 0 in the readout: natural ends pin Q₁ = P₁', () => {
    const { slot, map } = mount({ ...presetState('fig2')!, end: 'natural', k: 2 });
    const readout = slot.querySelector<HTMLElement>('[data-testid="cell-readout"]')!;
    key(map, 'ArrowLeft'); // Q₁ of row P₂
    expect(readout.dataset.value).toBe('0');
    expect(readout.textContent).toBe(
      'Cell P₂, Q₁: m₁ = 0 exactly, by the end condition: P₂ does not move Q₁.',
    );
  });

  it('draws the selected row as a plot: |mᵢ| on a log axis, ▲ positive, ▼ negative, the read cell ringed', () => {
    const { slot, map, host, part } = mount(presetState('fig2')!);
    const plot = slot.querySelector<SVGSVGElement>('[data-testid="influence-profile"]')!;
    expect(plot.getAttribute('data-k')).toBe('6');
    const m = shiftMultipliers(12, 6, 'open');
    const marks = [...plot.querySelectorAll('[data-testid^="profile-"]')];
    expect(marks).toHaveLength(13);
    for (const mark of marks) {
      const i = Number(mark.getAttribute('data-testid')!.slice(8));
      expect(Number(mark.getAttribute('data-value'))).toBe(m[i]);
      expect(mark.getAttribute('class')).toBe(m[i]! > 0 ? 'ks-profile-plus' : 'ks-profile-minus');
    }
    // Log axis: the marks' heights fall by the same step for each factor of 10 in |m|.
    const yOf = (i: number) =>
      Number(
        /translate\([^,]+,([^)]+)\)/.exec(
          plot.querySelector(`[data-testid="profile-${i}"]`)!.getAttribute('transform')!,
        )![1],
      );
    const perDecade = (i: number, j: number) =>
      (yOf(i) - yOf(j)) / (Math.log10(Math.abs(m[j]!)) - Math.log10(Math.abs(m[i]!)));
    expect(perDecade(7, 6)).toBeCloseTo(perDecade(10, 8), 6);
    expect(perDecade(7, 6)).toBeGreaterThan(0);
    // Its ticks are powers of ten, in the view's words.
    const ticks = [...plot.querySelectorAll('.tick text')].map((t) => t.textContent);
    expect(ticks).toContain('10⁰');
    // Another row: the plot follows the selection.
    host.controller.selected = 2;
    part.render();
    expect(plot.getAttribute('data-k')).toBe('2');
    key(map, 'ArrowUp');
    expect(plot.getAttribute('data-k')).toBe('1');
  });

  it('marks the moved knot’s row, names it, and reads its values in the live line', () => {
    const { slot, map } = mount(presetState('fig2')!);
    const row6 = slot.querySelector('g.ks-influence-row[data-k="6"]')!;
    expect(row6.getAttribute('aria-selected')).toBe('true');
    expect(row6.getAttribute('aria-label')).toBe('Row P₆, the moved knot, selected');
    expect(map.getAttribute('aria-activedescendant')).toBe(row6.id);
    expect(map.getAttribute('role')).toBe('listbox');
    expect(map.getAttribute('tabindex')).toBe('0');
    expect(map.getAttribute('aria-label')).toContain('open curve with 11 knots');
    const live = slot.querySelector('[data-testid="influence-live"]')!;
    expect(live.getAttribute('aria-live')).toBe('polite');
    expect(live.textContent).toContain('m₆ = 1.732');
    expect(live.textContent).toContain('m₅ = −0.4641');
  });

  it('selects a knot by the arrow keys, Home and End, and by a click on a row', () => {
    const { slot, map, selected, host } = mount(presetState('fig2')!);
    expect(key(map, 'ArrowDown')).toBe(false); // handled: default prevented
    key(map, 'ArrowDown');
    key(map, 'ArrowUp');
    key(map, 'Home');
    key(map, 'ArrowUp'); // already the first knot: nothing to select
    key(map, 'End');
    expect(key(map, 'a')).toBe(true); // not the map's key
    expect(selected).toEqual([7, 8, 7, 1, 11]);
    expect(host.controller.selected).toBe(11);
    expect(
      slot.querySelector('g.ks-influence-row[data-k="11"]')!.getAttribute('aria-selected'),
    ).toBe('true');
    // The moved knot stays outlined; the selected row is the live line's.
    expect(
      slot.querySelector('g.ks-influence-row[data-k="6"]')!.classList.contains('ks-moved'),
    ).toBe(true);
    expect(slot.querySelector('[data-testid="influence-live"]')!.textContent).toMatch(/^Row P₁₁/);
    slot
      .querySelector('[data-testid="influence-3-9"]')!
      .dispatchEvent(new MouseEvent('click', { bubbles: true }));
    expect(selected.at(-1)).toBe(3);
  });

  it('redraws its cells only when n, the curve, the end or the window change — not for moved knots', () => {
    const state = presetState('fig2')!;
    const { slot, host, part } = mount(state);
    const cell = slot.querySelector('[data-testid="influence-6-4"]')!;
    cell.setAttribute('data-value', 'stale');
    // A drag: other knots, the same n, curve and end: the cells are kept as they are.
    const moved = state.knots.map((v, j) => v + (j % 3) * 7);
    host.controller.model = buildModel({ ...state, knots: moved, d: [30, -20] });
    part.render();
    expect(cell.getAttribute('data-value')).toBe('stale');
    // Natural ends: another matrix, drawn again.
    host.controller.model = buildModel({ ...state, end: 'natural' });
    part.render();
    const natural = shiftMultipliers(12, 6, 'open', undefined, 'natural');
    expect(slot.querySelector('[data-testid="influence-6-4"]')!.getAttribute('data-value')).toBe(
      String(natural[4]),
    );
    expect(slot.querySelector('[data-testid="influence-caption"]')!.textContent).toContain(
      'P₁ moves its Q₁ by 1',
    );
  });

  it('shows the closed Fig. 3 whole, checked against the cyclic dense inverse, without ends', () => {
    const { slot } = mount(presetState('fig3')!);
    expect(slot.querySelectorAll('[data-testid^="influence-"][data-value]').length).toBe(12 * 12);
    for (const k of [0, 6, 11]) {
      const rhs = new Array<number>(12).fill(0);
      rhs[k] = 6;
      const m = denseSolve(denseMatrix(11, 'closed'), rhs);
      for (let i = 0; i <= 11; i++) {
        const v = Number(
          slot.querySelector(`[data-testid="influence-${k}-${i}"]`)!.getAttribute('data-value'),
        );
        expect(Math.abs(v - m[i]!)).toBeLessThan(1e-12);
      }
    }
    expect(slot.querySelector('[data-testid="influence-caption"]')!.textContent).toContain(
      'A closed curve has no ends',
    );
  });

  it('shows a window of 60 × 60 around the selected knot of a long curve and says which', () => {
    const { slot, selected, map } = mount(presetState('wave-1000')!);
    const cells = slot.querySelectorAll('[data-testid^="influence-"][data-value]');
    expect(cells.length).toBe(3600);
    expect(slot.querySelector('[data-testid="influence-470-470"]')).not.toBeNull();
    expect(slot.querySelector('[data-testid="influence-529-529"]')).not.toBeNull();
    expect(slot.querySelector('[data-testid="influence-469-470"]')).toBeNull();
    const note = slot.querySelector<HTMLElement>('[data-testid="influence-window"]')!;
    expect(note.hidden).toBe(false);
    expect(note.textContent).toContain('P₄₇₀ … P₅₂₉');
    expect(note.textContent).toContain('1000 knots');
    // ↓ keeps the window while the selected row stays 5 rows inside it (no cell redrawn) …
    const kept = slot.querySelector('[data-testid="influence-500-500"]')!;
    kept.setAttribute('data-value', 'kept');
    for (let j = 0; j < 24; j++) key(map, 'ArrowDown');
    expect(selected.at(-1)).toBe(524);
    expect(kept.getAttribute('data-value')).toBe('kept');
    expect(note.textContent).toContain('P₄₇₀ … P₅₂₉');
    // … and re-centres it on the row when it comes nearer the edge.
    key(map, 'ArrowDown');
    expect(note.textContent).toContain('P₄₉₅ … P₅₅₄');
    expect(
      slot.querySelector('[data-testid="influence-525-554"]')!.getAttribute('data-value'),
    ).toBe(String(shiftMultipliers(1001, 525, 'open')[554]));
    selected.length = 0;
    // End: the window follows to the last 60 rows.
    key(map, 'End');
    expect(selected).toEqual([1000]);
    expect(
      slot.querySelector('[data-testid="influence-1000-1001"]')!.getAttribute('data-value'),
    ).toBe(String(shiftMultipliers(1001, 1000, 'open')[1001]));
    expect(slot.querySelector('[data-testid="influence-window"]')!.textContent).toContain(
      'P₉₄₁ … P₁₀₀₀',
    );
  }, 30_000); // happy-dom takes seconds to draw the 3,600 cells of each of three windows

  it('scrolls a newly drawn window to the selected cell in the frame that lays it out, not in the task that draws it', async () => {
    // Issue 23: scrolling in the drawing task laid out the window's 3,600 fresh cells there
    // (38 ms of the 100-knot opening's longest task), with a box height read before them.
    const sized = (name: 'clientWidth' | 'clientHeight', px: number) => {
      let proto: object | null = HTMLElement.prototype;
      while (proto && !Object.getOwnPropertyDescriptor(proto, name))
        proto = Object.getPrototypeOf(proto);
      const own = Object.getOwnPropertyDescriptor(proto!, name)!;
      Object.defineProperty(proto!, name, {
        configurable: true,
        get(this: Element) {
          return this.classList.contains('ks-influence-box') ? px : own.get!.call(this);
        },
      });
      return () => Object.defineProperty(proto!, name, own);
    };
    const restore = [sized('clientWidth', 400), sized('clientHeight', 300)];
    try {
      const { slot } = mount(presetState('wave-1000')!);
      const box = slot.querySelector<HTMLElement>('.ks-influence-box')!;
      expect([box.scrollTop, box.scrollLeft]).toEqual([0, 0]);
      await new Promise((done) => requestAnimationFrame(done));
      // 24 px cells (a box under 640 px), rows and columns 470 … 529: cell (500, 500) has its
      // top at 30 + 30 · 24 = 750 and its left at 40 + 30 · 24 = 760; its centre goes to the box's.
      expect([box.scrollTop, box.scrollLeft]).toEqual([750 + 12 - 150, 760 + 12 - 200]);
    } finally {
      for (const r of restore) r();
    }
  }, 30_000);

  it('speaks Japanese with 、 and 。', () => {
    const { slot } = mount(presetState('fig2')!, 'ja');
    expect(slot.querySelector('h2')!.textContent).toBe('影響行列');
    const live = slot.querySelector('[data-testid="influence-live"]')!.textContent!;
    expect(live).toContain('m₅ = −0.4641、m₆ = 1.732');
    expect(slot.querySelector('[data-testid="influence-caption"]')!.textContent).toContain(
      '逆行列は密',
    );
  });
});
