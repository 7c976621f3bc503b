import { line } from 'd3-shape';
import { subscript } from '../../i18n/en.ts';
import { DEGREES, type Degree } from '../../spline/degree.ts';
import { cardinalMultiplier, DECAY_RATIOS } from '../../spline/eulerFrobenius.ts';
import { fixed } from '../format.ts';
import { adoptPartStyles } from '../styles/index.ts';
import type { DecayPlotData } from './decayPlot.ts';
import css from './degreeLines.css?inline';
import type { LegendEntry, Sel } from './plotFrame.ts';

/** One degree's line on the decay plot: |m| at each index shown, and its ratio per step. */
export interface DegreeLine {
  degree: Degree;
  /** The ratio per step (the Euler–Frobenius root of largest modulus < 1). */
  ratio: number;
  /** |c_j| at each index shown, j its distance from k (cyclic on a closed curve). */
  values: number[];
}

/**
 * Each degree's line on the decay plot (issue 27), from knotshift/spline/degrees: the multiplier
 * of a uniform curve at distance j from the moved knot, far from any end (the bi-infinite row's
 * inverse; a closed curve's own circulant of `count` control points), so degree 3's is the
 * paper's √3 (2 − √3)^|i−k|.
 */
export function degreeLines(
  curve: 'open' | 'closed',
  count: number,
  k: number,
  idx: readonly number[],
): DegreeLine[] {
  const N = curve === 'closed' ? count : Number.POSITIVE_INFINITY;
  const dist = (i: number) => {
    const a = Math.abs(i - k);
    return curve === 'closed' ? Math.min(a, count - a) : a;
  };
  return DEGREES.map((degree) => ({
    degree,
    ratio: DECAY_RATIOS[degree][0]!,
    values: idx.map((i) => Math.abs(cardinalMultiplier(degree, N, dist(i)))),
  }));
}

/**
 * This curve's own ratio per step two steps out on the longer side, m_{k±2} / m_{k±1} (the
 * degree's ratio far from the ends): its indices and value, or null where there is none.
 */
export function measuredRatio(d: DecayPlotData): [number, number, number] | null {
  const count = d.n + 1;
  const step = d.curve === 'closed' || d.n - d.k >= d.k ? 1 : -1;
  const wrap = (i: number) => (d.curve === 'closed' ? (i + count) % count : i);
  const [a, b] = [wrap(d.k + step), wrap(d.k + 2 * step)];
  if (b < 0 || b > d.n || (d.curve === 'closed' && count <= 4) || d.exact[a] === 0) return null;
  return [b, a, d.exact[b]! / d.exact[a]!];
}

/**
 * Draws the lines (`degreeLines`) into `g` (x of a slot, y of a value on the plot's log axis) and returns their
 * legend entries and the caption's line: `d = 2: λ = −0.172` and `m₈ / m₇ = −0.2679 (λ₃ = …)`,
 * notation that reads the same in every language. This file is a chunk of its own, fetched when
 * the plot's switch is first turned on, so the default element does not carry it.
 */
export function drawDegreeLines(
  g: Sel,
  d: DecayPlotData,
  all: DegreeLine[],
  idx: readonly number[],
  x: (slot: number) => number,
  y: (v: number) => number,
): { entries: LegendEntry[]; caption: string | null } {
  adoptPartStyles(g.node()!, css, 5);
  const cls = (l: DegreeLine) =>
    `ks-degree-line ks-degree-${l.degree}${l.degree === 3 ? ' ks-current' : ''}`;
  g.selectAll<SVGPathElement, DegreeLine>('path')
    .data(all, (l) => l.degree)
    .join('path')
    .attr('class', cls)
    .attr('data-testid', (l) => `decay-degree-${l.degree}`)
    .attr('data-ratio', (l) => String(l.ratio))
    .attr('d', (l) =>
      line<number>(
        (_, s) => x(s),
        (_, s) => y(l.values[s]!),
      ).digits(2)(idx as number[]),
    );
  const own = measuredRatio(d);
  return {
    entries: all.map((l) => ({
      cls: cls(l),
      d: 'M-6,0H6',
      label: `d = ${l.degree}: λ = ${fixed(l.ratio, 3)}`,
    })),
    caption: own
      ? `m${subscript(own[0])} / m${subscript(own[1])} = ${fixed(own[2], 4)} (λ${subscript(3)} = ${fixed(DECAY_RATIOS[3][0]!, 4)})`
      : null,
  };
}
