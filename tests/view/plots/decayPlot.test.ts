// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { enParts } from '../../../src/i18n/all.ts';
import { DECAY_RATIOS, uniformMultipliers } from '../../../src/spline/degrees.ts';
import type { Curve } from '../../../src/spline/index.ts';
import { paperMultipliers, shiftMultipliers } from '../../../src/spline/index.ts';
import { fixed } from '../../../src/view/format.ts';
import { createDecayPlot, type DecayPlotData } from '../../../src/view/plots/decayPlot.ts';

/** A plot in a fresh div, and its data for the given curve (no measured values unless asked). */
function render(curve: Curve, n: number, k: number, measured = false) {
  const div = document.createElement('div');
  document.body.append(div);
  const plot = createDecayPlot(div);
  const exact = shiftMultipliers(n, k, curve);
  const data: DecayPlotData = {
    curve,
    n,
    k,
    exact,
    paper: paperMultipliers(n, k, curve),
    measured: measured ? exact.map((v) => v * 1.01) : null,
  };
  plot.update(data);
  return { plot, data, svg: plot.element };
}

/** The translate(x, y) of an element, as numbers. */
function xy(el: Element): [number, number] {
  const m = /translate\(([-\d.e]+),([-\d.e]+)\)/.exec(el.getAttribute('transform') ?? '');
  if (!m) throw new Error(`no translate on ${el.outerHTML}`);
  return [Number(m[1]), Number(m[2])];
}

/** The vertices of a path made of M/L commands (d3's symbols and lines). */
function vertices(d: string): [number, number][] {
  return [...d.matchAll(/[ML]\s*([-\d.e]+)[ ,]([-\d.e]+)/g)].map((m) => [
    Number(m[1]),
    Number(m[2]),
  ]);
}

/** +1 for a ▲ (one vertex alone at the top), −1 for a ▼ (one vertex alone at the bottom). */
function pointing(d: string): number {
  const ys = vertices(d).map(([, y]) => y);
  const top = Math.min(...ys);
  const bottom = Math.max(...ys);
  const atTop = ys.filter((y) => Math.abs(y - top) < 1e-6).length;
  const atBottom = ys.filter((y) => Math.abs(y - bottom) < 1e-6).length;
  if (ys.length !== 3) throw new Error(`not a triangle: ${d}`);
  return atTop === 1 && atBottom === 2 ? 1 : atTop === 2 && atBottom === 1 ? -1 : 0;
}

const marker = (svg: Element, i: number) =>
  svg.querySelector(`[data-testid="decay-point-${i}"]`) as SVGPathElement;
const markers = (svg: Element) => [...svg.querySelectorAll('[data-testid^="decay-point-"]')];
const indexOf = (el: Element) => Number(el.getAttribute('data-testid')!.split('-').at(-1));

describe('createDecayPlot', () => {
  it('draws one exact marker per m_i with its full-precision value', () => {
    const { svg, data } = render('open', 12, 6);
    expect(svg.getAttribute('data-testid')).toBe('decay-plot');
    expect(markers(svg).map(indexOf)).toEqual(Array.from({ length: 13 }, (_, i) => i));
    for (let i = 0; i <= 12; i++) {
      expect(marker(svg, i).getAttribute('data-value')).toBe(String(data.exact[i]));
    }
    expect(Number(marker(svg, 6).getAttribute('data-value'))).toBeCloseTo(1.732049, 6);
  });

  it('puts the markers at heights affine in log|m_i|, larger |m_i| higher', () => {
    const { svg, data } = render('open', 12, 6);
    const pts = [...Array(13).keys()].map((i) => [
      Math.log10(Math.abs(data.exact[i]!)),
      xy(marker(svg, i))[1],
    ]);
    // Two markers fix the scale; every other one must sit on the same line (0.01 rounding).
    const [[l0, y0], [l1, y1]] = [pts[6]!, pts[2]!];
    const slope = (y1! - y0!) / (l1! - l0!);
    expect(slope).toBeLessThan(0); // SVG y grows downwards: bigger |m| is higher
    for (const [l, y] of pts) expect(Math.abs(y! - (y0! + slope * (l! - l0!)))).toBeLessThan(0.02);
    // The paper's headline numbers: 1.732 above 0.464 above 0.124.
    expect(xy(marker(svg, 6))[1]).toBeLessThan(xy(marker(svg, 5))[1]);
    expect(xy(marker(svg, 5))[1]).toBeLessThan(xy(marker(svg, 4))[1]);
  });

  it('shows the sign by shape: ▲ at k, alternating ▼ ▲ each step away (finding 3)', () => {
    for (const [curve, n, k] of [
      ['open', 12, 6],
      ['closed', 11, 6],
      ['open', 20, 3],
    ] as const) {
      const { svg, data } = render(curve, n, k);
      for (const el of markers(svg)) {
        const i = indexOf(el);
        expect(pointing(el.getAttribute('d')!), `i = ${i}`).toBe(Math.sign(data.exact[i]!));
      }
      // Independently of the data: the drawn shape flips at every step on the long side of k.
      for (let i = k; i < n; i++) {
        expect(pointing(marker(svg, i).getAttribute('d')!)).toBe((-1) ** (i - k));
      }
    }
  });

  it('draws the reference line √3 (2−√3)^|i−k| through m_k within a pixel for large n', () => {
    for (const [curve, n, k] of [
      ['open', 5000, 2500],
      ['closed', 10000, 3],
    ] as const) {
      const { svg } = render(curve, n, k);
      const [mx, my] = xy(marker(svg, k));
      const ref = svg.querySelector('path.ks-ref')!.getAttribute('d')!;
      const at = vertices(ref).find(([x]) => Math.abs(x - mx) < 0.02);
      expect(at, `${curve} n = ${n}`).toBeDefined();
      expect(Math.abs(at![1] - my)).toBeLessThan(1);
    }
  });

  it('shows a window of ±25 around k for n = 5000, and says which', () => {
    const { svg } = render('open', 5000, 2500);
    const shown = markers(svg).map(indexOf);
    expect(shown).toEqual(Array.from({ length: 51 }, (_, s) => 2475 + s));
    expect(svg.textContent).toContain('i = 2475 … 2525 of 0 … 5000');
    // A closed curve wraps round: n and 0 are neighbours.
    const closed = render('closed', 10000, 3).svg;
    expect(markers(closed).map(indexOf)).toEqual([
      ...Array.from({ length: 22 }, (_, s) => 9979 + s),
      ...Array.from({ length: 29 }, (_, s) => s),
    ]);
    expect(closed.textContent).toContain('i = 9979 … 28 of 0 … 10000');
    // An open curve's window slides at its ends instead.
    expect(markers(render('open', 5000, 1).svg).map(indexOf)).toEqual([...Array(51).keys()]);
    expect(render('open', 12, 6).svg.textContent).not.toContain(' of 0 … ');
  });

  it('puts values below the log axis on its bottom edge, the smallest ones only', () => {
    const { svg, data } = render('open', 5000, 2500);
    const clipped = markers(svg).filter((el) => el.classList.contains('ks-clipped'));
    const kept = markers(svg).filter((el) => !el.classList.contains('ks-clipped'));
    expect(clipped.length).toBeGreaterThan(0);
    const bottom = Math.max(...markers(svg).map((el) => xy(el)[1]));
    for (const el of clipped) expect(xy(el)[1]).toBe(bottom);
    const abs = (el: Element) => Math.abs(data.exact[indexOf(el)]!);
    expect(Math.max(...clipped.map(abs))).toBeLessThan(Math.min(...kept.map(abs)));
    expect(svg.textContent).toContain(`${clipped.length} values below 1e−7 sit on the bottom edge`);
  });

  it('overlays measured values and, while only they change, keeps the rest as drawn', () => {
    const { svg, plot, data } = render('open', 12, 6, true);
    const rings = () => [...svg.querySelectorAll('[data-testid^="decay-measured-"]')];
    expect(rings().map((el) => el.getAttribute('data-value'))).toEqual(
      Array.from(data.measured!, String),
    );
    const before = markers(svg);
    const tick = svg.querySelector('.ks-axis .tick text')!;
    tick.textContent = 'probe'; // an axis redraw would overwrite it
    const measured = data.exact.map((v) => v * 0.5);
    plot.update({ ...data, measured });
    expect(markers(svg)).toEqual(before);
    expect(tick.textContent).toBe('probe');
    expect(rings().map((el) => el.getAttribute('data-value'))).toEqual(
      Array.from(measured, String),
    );
    // Half of |m_6| sits lower than |m_6| itself.
    expect(xy(rings()[6]!)[1]).toBeGreaterThan(xy(marker(svg, 6))[1]);
    plot.update({ ...data, measured: null });
    expect(rings()).toHaveLength(0);
  });

  it('marks the paper’s values when there are some, and says so in the legend', () => {
    const { svg, data } = render('open', 12, 6);
    const ticks = [...svg.querySelectorAll('[data-testid^="decay-paper-"]')];
    expect(ticks.map((el) => el.getAttribute('data-value'))).toEqual(
      Array.from(data.paper!, String),
    );
    const legend = svg.querySelector('.ks-legend')!.textContent;
    for (const s of [enParts.decayPlot.exact, enParts.decayPlot.measured, enParts.decayPlot.paper])
      expect(legend).toContain(s);
    expect(legend).toContain('√3 (2−√3)|i−k|');
    const none = render('open', 4, 2).svg; // the paper has no formula for n < 5
    expect(none.querySelectorAll('[data-testid^="decay-paper-"]')).toHaveLength(0);
    expect(none.querySelector('.ks-legend')!.textContent).not.toContain(enParts.decayPlot.paper);
  });

  it('summarises itself in words with the numbers of the paper', () => {
    const { svg } = render('open', 12, 6);
    expect(svg.getAttribute('role')).toBe('img');
    const label = svg.getAttribute('aria-label')!;
    expect(label).toContain('m_6 = 1.732');
    expect(label).toContain('neighbours −0.464, 0.124');
    expect(label).toContain('each about 0.268 times the last');
    expect(label).toContain('alternating in sign');
    expect(render('closed', 11, 6).svg.getAttribute('aria-label')).toContain(
      'closed curve, n = 11',
    );
  });

  it('shows an empty state before a move and after update(null)', () => {
    const div = document.createElement('div');
    const plot = createDecayPlot(div);
    expect(plot.element.getAttribute('aria-label')).toMatch(/^Move a knot to see/);
    const { svg, plot: p } = render('open', 12, 6);
    p.update(null);
    const empty = svg.querySelector('.ks-empty')!;
    expect(empty.textContent).toMatch(/^Move a knot to see/);
    expect(empty.getAttribute('display')).toBeNull();
    expect(markers(svg)).toHaveLength(0);
    expect(svg.getAttribute('aria-label')).toBe(enParts.decayPlot.empty);
  });

  it('scales with its column and uses no inline styles (strict CSP)', () => {
    const { svg } = render('closed', 11, 6, true);
    expect(svg.getAttribute('width')).toBe('100%');
    expect(svg.getAttribute('viewBox')).toMatch(/^0 0 380 \d+/);
    expect(svg.querySelectorAll('[style]')).toHaveLength(0);
  });
});

describe('the other degrees’ lines (issue 27)', () => {
  /** Turns the switch on and waits for its chunk and the redraw. */
  async function degreesOn(div: Element) {
    const box = div.querySelector<HTMLInputElement>('[data-testid="decay-degrees"]')!;
    expect(div.querySelectorAll('.ks-degree-line')).toHaveLength(0);
    box.checked = true;
    box.dispatchEvent(new Event('change'));
    await expect
      .poll(() => div.querySelectorAll('path.ks-degree-line[data-testid]').length)
      .toBe(4);
  }

  it('draws degree 2–5 with the library’s ratios; on a closed curve they pass through its exact multipliers', async () => {
    const { svg, data } = render('closed', 11, 6, true);
    const div = svg.parentElement!.parentElement!;
    await degreesOn(div);
    // The axis grew for the quintic's peak: the measured rings moved with the exact marks.
    for (let i = 0; i <= 11; i++) {
      const ring = svg.querySelector(`[data-testid="decay-measured-${i}"]`)!;
      expect(Math.abs(xy(ring)[1] - xy(marker(svg, i))[1]), `ring ${i}`).toBeLessThan(1);
    }
    // The plot's log scale, read off two exact markers: y = a + b log10 |m|.
    const [y0, y1] = [marker(svg, 6), marker(svg, 3)].map((m) => xy(m)[1]);
    const [v0, v1] = [6, 3].map((i) => Math.log10(Math.abs(data.exact[i]!)));
    const b = (y1! - y0!) / (v1! - v0!);
    const a = y0! - b * v0!;
    for (const degree of [2, 3, 4, 5] as const) {
      const path = svg.querySelector(`[data-testid="decay-degree-${degree}"]`)!;
      expect(Number(path.getAttribute('data-ratio'))).toBe(DECAY_RATIOS[degree][0]);
      // The oracle: the library's own column solve of a uniform closed curve of 12 knots.
      const { m } = uniformMultipliers(degree, 'closed', 12, 6);
      const ys = vertices(path.getAttribute('d')!).map(([, y]) => y);
      expect(ys).toHaveLength(12);
      ys.forEach((y, i) => {
        expect(
          Math.abs(y - (a + b * Math.log10(Math.abs(m[i]!)))),
          `${degree}, i = ${i}`,
        ).toBeLessThan(0.02);
      });
    }
    expect(svg.querySelector('[data-testid="decay-degree-3"]')!.getAttribute('class')).toContain(
      'ks-current',
    );
    // This curve's own ratio in the caption, against degree 3's.
    expect(svg.querySelector('.ks-caption')!.textContent).toContain(
      `m₈ / m₇ = ${fixed(data.exact[8]! / data.exact[7]!, 4)} (λ₃ = ${fixed(DECAY_RATIOS[3][0]!, 4)})`,
    );
    expect(svg.querySelector('.ks-legend')!.textContent).toContain('d = 5: λ = −0.431');
  });

  it('on an open curve degree 3’s line is the paper’s reference √3 (2 − √3)^|i−k|, and off removes them', async () => {
    const { svg } = render('open', 12, 6);
    const div = svg.parentElement!.parentElement!;
    await degreesOn(div);
    const ref = svg.querySelector('path.ks-ref')!.getAttribute('d');
    expect(svg.querySelector('[data-testid="decay-degree-3"]')!.getAttribute('d')).toBe(ref);
    const box = div.querySelector<HTMLInputElement>('[data-testid="decay-degrees"]')!;
    box.checked = false;
    box.dispatchEvent(new Event('change'));
    expect(svg.querySelectorAll('.ks-degree-lines path')).toHaveLength(0);
    expect(svg.querySelector('.ks-legend')!.textContent).not.toContain('d = 5');
  });
});
