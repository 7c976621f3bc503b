// @vitest-environment happy-dom

import { describe, expect, it } from 'vitest';
import { enParts } from '../../../src/i18n/all.ts';
import { findings } from '../../../src/model/findings.ts';
import type { Curve } from '../../../src/spline/index.ts';
import { firstIndex, segmentCount, segmentDifferences } from '../../../src/spline/index.ts';
import {
  createDifferencesPlot,
  type DifferencesPlotData,
} from '../../../src/view/plots/differencesPlot.ts';

/** A plot in a fresh div, and its data for the given curve (no measured values unless asked). */
function render(curve: Curve, n: number, k: number, measured = false) {
  const div = document.createElement('div');
  document.body.append(div);
  const plot = createDifferencesPlot(div);
  const exact = segmentDifferences(n, k, curve);
  const data: DifferencesPlotData = {
    curve,
    n,
    k,
    first: firstIndex(curve),
    exact,
    measured: measured ? exact.map((v) => v * 0.99) : null,
  };
  plot.update(data);
  return { plot, data, svg: plot.element };
}

const bar = (svg: Element, i: number) =>
  svg.querySelector(`[data-testid="D-bar-${i}"]`) as SVGRectElement;
const bars = (svg: Element) => [...svg.querySelectorAll('[data-testid^="D-bar-"]')];
const indexOf = (el: Element) => Number(el.getAttribute('data-testid')!.split('-').at(-1));
const top = (el: Element) => Number(el.getAttribute('y'));
const bottom = (el: Element) => top(el) + Number(el.getAttribute('height'));
/** The y of a horizontal rule, from its translate(0, y). */
const ruleY = (svg: Element, id: string) => {
  const t = svg.querySelector(`[data-testid="${id}"]`)!.getAttribute('transform')!;
  return Number(/translate\(0,([-\d.e]+)\)/.exec(t)![1]);
};

describe('createDifferencesPlot', () => {
  it('draws one bar per segment, by the paper’s segment index, with its exact value', () => {
    for (const [curve, n] of [
      ['open', 12],
      ['closed', 11],
    ] as const) {
      const { svg, data } = render(curve, n, 6);
      expect(svg.getAttribute('data-testid')).toBe('differences-plot');
      // n − 2 segments 1 … n−2 open, n + 1 segments 0 … n closed.
      expect(bars(svg)).toHaveLength(curve === 'open' ? n - 2 : n + 1);
      expect(bars(svg)).toHaveLength(segmentCount(n, curve));
      const first = curve === 'open' ? 1 : 0;
      expect(bars(svg).map(indexOf)).toEqual(bars(svg).map((_, j) => j + first));
      for (const el of bars(svg)) {
        expect(el.getAttribute('data-value')).toBe(String(data.exact[indexOf(el) - first]));
      }
    }
  });

  it('draws the paper’s 4% line between the bars of D = 0.0366 and D = 0.1367', () => {
    const { svg, data } = render('open', 12, 6);
    expect(data.exact[2]).toBeCloseTo(0.03664, 5); // segment 3
    expect(data.exact[3]).toBeCloseTo(0.136706, 5); // segment 4
    const y4 = ruleY(svg, 'D-rule-4');
    expect(top(bar(svg, 4))).toBeLessThan(y4);
    expect(y4).toBeLessThan(top(bar(svg, 3)));
    const rule = svg.querySelector('[data-testid="D-rule-4"]')!;
    expect(rule.getAttribute('data-value')).toBe('0.04');
    expect(rule.textContent).toBe('4%');
    // D = 1 next to the knot: those bars reach the 100% line exactly.
    expect(Math.abs(top(bar(svg, 5)) - ruleY(svg, 'D-rule-1'))).toBeLessThan(0.02);
  });

  it('puts bar tops at heights affine in log D, all bars standing on the axis', () => {
    const { svg, data } = render('closed', 11, 6);
    const pts = bars(svg).map((el) => [Math.log10(data.exact[indexOf(el)]!), top(el)] as const);
    const [l0, y0] = pts[6]!;
    const [l1, y1] = pts[1]!;
    const slope = (y1 - y0) / (l1 - l0);
    expect(slope).toBeLessThan(0);
    for (const [l, y] of pts) expect(Math.abs(y - (y0 + slope * (l - l0)))).toBeLessThan(0.02);
    const base = bottom(bars(svg)[0]!);
    for (const el of bars(svg)) expect(Math.abs(bottom(el) - base)).toBeLessThan(0.02);
  });

  it('highlights the two segments that end at knot k, wrapping on a closed curve', () => {
    const highlighted = (svg: Element) =>
      bars(svg)
        .filter((el) => el.classList.contains('ks-bar-k'))
        .map(indexOf);
    expect(highlighted(render('open', 12, 6).svg)).toEqual([5, 6]);
    expect(highlighted(render('closed', 11, 0).svg)).toEqual([0, 11]);
    expect(highlighted(render('open', 12, 1).svg)).toEqual([1]); // there is no segment 0
    expect(highlighted(render('open', 12, 11).svg)).toEqual([10]); // nor a segment 11
  });

  it('marks a segment that moves more than the knot (open, n = 15, k = 2: D_1 = 1.0004)', () => {
    const { svg, data } = render('open', 15, 2);
    expect(data.exact[0]).toBeGreaterThan(1.0003);
    const over = [...svg.querySelectorAll('[data-testid^="D-over-"]')];
    expect(over.map(indexOf)).toEqual([1]);
    expect(over[0]!.getAttribute('fill')).toMatch(/^url\(#.+-hatch\)$/);
    expect(svg.textContent).toContain('segment 1 (D = 1.0004');
    expect(svg.getAttribute('aria-label')).toContain('Moves more than the knot: segment 1');
    // In the paper's example D = 1 next to k is not an overshoot; nor is n = 12, k = 5's
    // D_4 = 1 + 5.1e−11, which reads 1.000000: the plot and the findings share one threshold.
    expect(render('open', 12, 6).svg.querySelectorAll('[data-testid^="D-over-"]')).toHaveLength(0);
    for (const [n, k] of [
      [12, 5],
      [12, 3],
      [15, 2],
    ] as const) {
      const plotted = render('open', n, k).svg.querySelectorAll('[data-testid^="D-over-"]').length;
      const said = findings('open', n, k)[3]!.flags.overshoots;
      expect(plotted > 0, `n = ${n}, k = ${k}`).toBe(said);
    }
  });

  it('shows the 50 segments around k for n = 5000, and says which', () => {
    const { svg } = render('open', 5000, 2500);
    expect(bars(svg).map(indexOf)).toEqual(Array.from({ length: 50 }, (_, s) => 2475 + s));
    expect(svg.textContent).toContain('segments i = 2475 … 2524 of 1 … 4998');
    const closed = render('closed', 5000, 0).svg;
    expect(bars(closed).map(indexOf).slice(24, 26)).toEqual([5000, 0]);
    expect(closed.textContent).toContain('segments i = 4976 … 24 of 0 … 5000');
  });

  it('overlays measured D and, while only they change, keeps the bars and axes as drawn', () => {
    const { svg, plot, data } = render('open', 12, 6, true);
    const marks = () => [...svg.querySelectorAll('[data-testid^="D-measured-"]')];
    expect(marks().map(indexOf)).toEqual([...Array(10).keys()].map((j) => j + 1));
    expect(marks().map((el) => el.getAttribute('data-value'))).toEqual(
      Array.from(data.measured!, String),
    );
    const before = bars(svg);
    const tick = svg.querySelector('.ks-axis .tick text')!;
    tick.textContent = 'probe'; // an axis redraw would overwrite it
    plot.update({ ...data, measured: data.exact.map((v) => v * 0.5) });
    expect(bars(svg)).toEqual(before);
    expect(tick.textContent).toBe('probe');
    expect(marks()[0]!.getAttribute('data-value')).toBe(String(data.exact[0]! * 0.5));
  });

  it('summarises itself in words with the numbers of the paper', () => {
    const { svg } = render('open', 12, 6);
    expect(svg.getAttribute('role')).toBe('img');
    const label = svg.getAttribute('aria-label')!;
    expect(label).toContain('D_5 = 1 and D_6 = 1 next to knot 6');
    expect(label).toContain('then 0.137, 0.0366, 0.00985');
    expect(label).toContain('below 4% from 3 segments away'); // finding 4
  });

  it('shows an empty state after update(null)', () => {
    const { svg, plot } = render('closed', 11, 6);
    plot.update(null);
    expect(svg.querySelector('.ks-empty')!.textContent).toMatch(/^Move a knot to see/);
    expect(bars(svg)).toHaveLength(0);
    expect(svg.getAttribute('aria-label')).toBe(enParts.differencesPlot.empty);
    plot.update(render('closed', 11, 6).data);
    expect(bars(svg)).toHaveLength(12);
  });

  it('scales with its column and uses no inline styles (strict CSP)', () => {
    const { svg } = render('open', 15, 2, true);
    expect(svg.getAttribute('width')).toBe('100%');
    expect(svg.getAttribute('viewBox')).toMatch(/^0 0 380 \d+/);
    expect(svg.querySelectorAll('[style]')).toHaveLength(0);
  });
});
