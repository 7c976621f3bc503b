// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { enParts } from '../../../src/i18n/parts/en.ts';
import { jaParts } from '../../../src/i18n/parts/ja.ts';
import { endsCompared } from '../../../src/model/ends.ts';
import { buildModel } from '../../../src/model/model.ts';
import { presetState } from '../../../src/model/presets.ts';
import { ENDS, minKnots, openCentreLimit, shiftMultipliers } from '../../../src/spline/index.ts';
import { EndsView } from '../../../src/view/panels/endsView.ts';

describe('endsCompared: the three end conditions near k', () => {
  it('gives each condition’s own solve, in the window around k', () => {
    const n = 12;
    for (const k of [1, 2, 6, 11]) {
      const c = endsCompared(n, k);
      expect(c.m.map((r) => r.i)).toEqual(
        Array.from(
          { length: Math.min(n, k + 4) - Math.max(0, k - 4) + 1 },
          (_, j) => Math.max(0, k - 4) + j,
        ),
      );
      for (const end of ENDS) {
        const m = shiftMultipliers(n, k, 'open', undefined, end);
        for (const r of c.m) expect(r.values[end]).toBe(m[r.i]);
      }
      expect(c.D.every((r) => r.i >= 1 && r.i <= n - 2)).toBe(true);
    }
  });

  it('at k = 1: natural gives m₁ = 1 exactly, the paper’s end tends to 3 − √3', () => {
    const c = endsCompared(400, 1);
    const row = c.m.find((r) => r.i === 1)!;
    expect(row.values.natural).toBe(1);
    expect(row.values.paper).toBeCloseTo(3 - Math.sqrt(3), 12);
    expect(openCentreLimit(1)).toBeCloseTo(3 - Math.sqrt(3), 15);
  });

  it('a curve too short for not-a-knot gives null there, not a wrong number', () => {
    const few = minKnots('open', 'not-a-knot') - 1; // knots
    const c = endsCompared(few + 1, 1);
    expect(c.m.every((r) => r.values['not-a-knot'] === null)).toBe(true);
    expect(c.m.every((r) => typeof r.values.paper === 'number')).toBe(true);
  });
});

describe('EndsView', () => {
  const mount = (strings = enParts.ends) => {
    const el = document.createElement('section');
    const view = new EndsView(el, strings);
    return { el, view, details: el.querySelector('details')! };
  };

  it('computes nothing until opened; then a row per i with each condition’s value', () => {
    const { view, details } = mount();
    const model = buildModel(presetState('fig2')!);
    view.render(model);
    expect(details.hidden).toBe(false);
    expect(details.querySelector('table')).toBeNull();
    details.open = true;
    view.render(model);
    const k = model.k!;
    const row = details.querySelector<HTMLTableRowElement>(`[data-testid="ends-m-${k}"]`)!;
    for (const end of ENDS)
      expect(Number(row.querySelector(`[data-${end}]`)!.getAttribute(`data-${end}`))).toBe(
        shiftMultipliers(model.n, k, 'open', undefined, end)[k],
      );
    expect(details.querySelector('[data-testid="ends-note"]')!.textContent).toContain('knot P₆');
  });

  it('is hidden for a closed curve and with no move', () => {
    const { view, details } = mount(jaParts.ends);
    view.render(buildModel(presetState('fig3')!));
    expect(details.hidden).toBe(true);
    view.render(buildModel({ ...presetState('fig2')!, k: null, d: [0, 0] }));
    expect(details.hidden).toBe(true);
  });
});
