// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import {
  measuredDecimals,
  measuredDifferences,
  measuredMultipliers,
  measuredNoise,
} from '../../src/model/measured.ts';
import { buildModel } from '../../src/model/model.ts';
import { presetState } from '../../src/model/presets.ts';
import { segmentDifferences, shiftMultipliers } from '../../src/spline/index.ts';
import { Tables } from '../../src/view/panels/tables.ts';
import { shownNumber } from '../helpers.ts';

/** Open, n = 12 (11 knots) near (1000, 1000), knot 6 moved by |ΔP| = 1e−6. */
function tinyMove() {
  const knots = Float64Array.from({ length: 22 }, (_, i) =>
    i % 2 ? 1000 + 40 * Math.sin(i) : 1000 + 25 * (i >> 1),
  );
  return buildModel({ curve: 'open', knots, k: 6, d: [6e-7, 8e-7] });
}

/** The measured cells of both tables as drawn, with the exact value of each row. */
function drawn(model: ReturnType<typeof buildModel>) {
  const t1 = document.createElement('div');
  const t2 = document.createElement('div');
  new Tables(t1, t2).render(model);
  const rows = [
    ...t1.querySelectorAll('tr[data-testid]'),
    ...t2.querySelectorAll('tr[data-testid]'),
  ];
  return {
    t1,
    t2,
    cells: rows.map((tr) => ({
      id: tr.getAttribute('data-testid')!,
      exact: Number(tr.getAttribute('data-exact')),
      shown: (tr as HTMLTableRowElement).cells[(tr as HTMLTableRowElement).cells.length - 1]!
        .textContent!,
    })),
  };
}

describe('measured values under cancellation (|ΔP| = 1e−6, coordinates near 1e3)', () => {
  const model = tinyMove();
  const m = shiftMultipliers(12, 6, 'open');
  const D = segmentDifferences(12, 6, 'open');

  it('has real rounding noise in Q′ − Q, within the stated bound', () => {
    const mm = measuredMultipliers(model)!;
    const md = measuredDifferences(model)!;
    const errors = [
      ...mm.map((v, i) => Math.abs(v - m[i]!)),
      ...md.map((v, j) => Math.abs(v - D[j]!)),
    ];
    const worst = Math.max(...errors);
    expect(worst).toBeGreaterThan(1e-9); // what a 6-decimal column would have shown as digits
    expect(worst).toBeLessThanOrEqual(measuredNoise(model)!);
  });

  it('shows only the significant decimals, each agreeing with the exact value, and says so', () => {
    const decimals = measuredDecimals(model)!;
    expect(decimals).toBeGreaterThanOrEqual(4);
    expect(decimals).toBeLessThan(6);
    const { t1, t2, cells } = drawn(model);
    expect(cells.length).toBe(13 + 10);
    for (const c of cells) {
      expect(c.shown, c.id).toMatch(new RegExp(`^−?\\d+\\.\\d{${decimals}}$`));
      // To the digits shown: within one unit of the last one.
      expect(Math.abs(shownNumber(c.shown) - c.exact), c.id).toBeLessThanOrEqual(10 ** -decimals);
    }
    for (const el of [t1, t2]) {
      const note = el.querySelector('[data-testid="measured-precision"]')!;
      expect(note.textContent).toContain(`show ${decimals} decimals here`);
      expect(note.textContent).toContain('1.0e−6');
    }
  });

  it('keeps all six decimals and no note for an ordinary move (Fig. 2)', () => {
    const fig2 = buildModel(presetState('fig2')!);
    expect(measuredDecimals(fig2)).toBe(6);
    const { t1, cells } = drawn(fig2);
    for (const c of cells) {
      expect(c.shown).toMatch(/^−?\d+\.\d{6}$/);
      expect(Math.abs(shownNumber(c.shown) - c.exact), c.id).toBeLessThanOrEqual(1e-6);
    }
    expect(t1.querySelector('[data-testid="measured-precision"]')).toBeNull();
  });

  it('shows no digits at all when the move is below the coordinates’ rounding', () => {
    const knots = Float64Array.from({ length: 22 }, (_, i) => 1e3 + i);
    const lost = buildModel({ curve: 'open', knots, k: 6, d: [1e-14, 0] });
    expect(measuredDecimals(lost)).toBe(-1);
    const { cells } = drawn(lost);
    for (const c of cells) expect(c.shown).toBe('—');
  });
});
