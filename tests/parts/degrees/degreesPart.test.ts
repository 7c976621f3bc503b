// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { TEACH_CATALOGUES } from '../../../src/i18n/all.ts';
import { buildModel, type Model } from '../../../src/model/model.ts';
import { presetState } from '../../../src/model/presets.ts';
import type { AppState } from '../../../src/model/state.ts';
import { createDegreesPart } from '../../../src/parts/degrees/degreesPart.ts';
import type { Part, PartHost } from '../../../src/parts/part.ts';
import {
  DECAY_RATIOS,
  interpolate,
  multiplierDifferences,
  resolveEnd,
  sampleSpline,
  splineMultipliers,
} from '../../../src/spline/degrees.ts';
import { fixed } from '../../../src/view/format.ts';
import { expectClose } from '../../helpers.ts';

function mount(state: AppState, lang: 'en' | 'ja' = 'en') {
  const slot = document.createElement('section');
  document.body.append(slot);
  const host = { controller: { model: buildModel(state) as Model, selected: state.k } };
  const part = createDegreesPart(
    host as unknown as PartHost,
    new Map([['degrees', slot]]),
    TEACH_CATALOGUES[lang].degrees,
  ) as Required<Pick<Part, 'render'>> & Part;
  part.render();
  return { slot, host, part };
}

/** The points of an "M x,y L x,y …" path, y flipped back up. */
const pointsOf = (d: string) =>
  [...d.matchAll(/[ML](-?[\d.]+),(-?[\d.]+)/g)].flatMap((m) => [Number(m[1]), -Number(m[2])]);

describe('the Compare degrees view', () => {
  it('draws Fig. 2 at degree 2, 3 and 5 as the degrees library samples it, with its counts', () => {
    const s = presetState('fig2')!;
    const { slot } = mount(s);
    const moved = s.knots.slice();
    moved[2 * (s.k! - 1) + 1]! += s.d[1];
    for (const degree of [2, 3, 5] as const) {
      const fig = slot.querySelector(`[data-testid="degrees-${degree}"]`)!;
      expect(fig, `degree ${degree}`).not.toBeNull();
      const end = degree === 3 ? 'paper' : resolveEnd(degree, 'open', 'uniform');
      const before = interpolate({ degree, curve: 'open', knots: s.knots, end });
      const after = interpolate({ degree, curve: 'open', knots: moved, end });
      // 10 segments of 12 samples: 121 points.
      const drawn = (which: string) =>
        pointsOf(
          fig.querySelector(`[data-testid="degrees-${degree}-${which}"]`)!.getAttribute('d')!,
        );
      expectClose(drawn('before'), sampleSpline(before, 121), 5e-4);
      expectClose(drawn('after'), sampleSpline(after, 121), 5e-4);
      const D = multiplierDifferences(before, splineMultipliers(before, s.k!));
      const changed = D.filter((v) => v > 0.01).length;
      const count = fig.querySelector(`[data-testid="degrees-${degree}-changed"]`)!;
      expect(count.getAttribute('data-value')).toBe(String(changed));
      expect(count.textContent).toBe(`${changed} of 10 segments changed by more than 1\u00a0%`);
      // One band path, a subpath per changed segment; one path of dots, one per knot.
      const bands = fig.querySelector('.ks-degrees-changed')!;
      expect(bands.getAttribute('d')!.match(/M/g)).toHaveLength(changed);
      expect(bands.getAttribute('data-count')).toBe(String(changed));
      expect(fig.querySelector('.ks-degrees-knots')!.getAttribute('d')!.match(/h0/g)).toHaveLength(
        11,
      );
      expect(fig.textContent).toContain(fixed(DECAY_RATIOS[degree][0]!, 3));
    }
  });

  it('asks for a move when none is made, and for a knot move in control mode', () => {
    const s = presetState('fig3')!;
    const none = mount({ ...s, k: null, d: [0, 0] }, 'ja');
    expect(none.slot.querySelector('[data-testid="degrees-note"]')!.textContent).toBe(
      TEACH_CATALOGUES.ja.degrees.none,
    );
    expect(none.slot.querySelector('[data-testid="degrees-5-changed"]')).toBeNull();
    const control = mount({ ...s, mode: 'control' });
    expect(control.slot.querySelector('[data-testid="degrees-note"]')!.textContent).toBe(
      TEACH_CATALOGUES.en.degrees.control,
    );
  });

  it('draws again only when the knots or the move change, not on a selection', () => {
    const { slot, host, part } = mount(presetState('fig3')!);
    const first = slot.querySelector('[data-testid="degrees-5"]');
    host.controller.selected = 2;
    part.render();
    expect(slot.querySelector('[data-testid="degrees-5"]')).toBe(first);
    host.controller.model = buildModel({ ...presetState('fig3')!, k: 2, d: [3, 1] });
    part.render();
    expect(slot.querySelector('[data-testid="degrees-5"]')).not.toBe(first);
  });

  it('says which degree needs more knots than the curve has', () => {
    const knots = Float64Array.from([0, 0, 10, 10, 20, 0, 30, 10]);
    const { slot } = mount({ curve: 'open', knots, k: 2, d: [0, 3], end: 'not-a-knot' });
    expect(slot.querySelector('[data-testid="degrees-5"]')!.textContent).toBe(
      'Degree 5 needs at least 6 knots.',
    );
    expect(slot.querySelector('[data-testid="degrees-2-changed"]')).not.toBeNull();
  });

  it('on a 100,000-knot curve compares the stretch round the moved knot, and says so', () => {
    const count = 100_000;
    const knots = Float64Array.from({ length: 2 * count }, (_, j) =>
      j % 2 === 0 ? j / 2 : Math.sin(0.5 * (j / 2)),
    );
    const { slot } = mount({ curve: 'open', knots, k: 50_000, d: [0, 1] });
    // O(1) in n: each curve is the stretch's 120 segments of 12 samples, not the 99,999 segments.
    const path = slot.querySelector('[data-testid="degrees-5-after"]')!.getAttribute('d')!;
    expect(pointsOf(path)).toHaveLength(2 * (120 * 12 + 1));
    expect(slot.querySelector('[data-testid="degrees-stretch"]')!.textContent).toBe(
      TEACH_CATALOGUES.en.degrees.stretch(49_940, 50_060, count),
    );
    for (const d of [2, 3, 5])
      expect(
        Number(
          slot.querySelector(`[data-testid="degrees-${d}-changed"]`)!.getAttribute('data-value'),
        ),
      ).toBeGreaterThan(0);
  });
});
