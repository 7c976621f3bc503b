import { axisBottom, axisLeft } from 'd3-axis';
import { scaleLinear, scaleLog } from 'd3-scale';
import { select } from 'd3-selection';
import { line, symbol, symbolCircle, symbolTriangle } from 'd3-shape';
import type { TeachMessages } from '../../i18n/index.ts';
import { cellOf, type InfluenceMatrix } from '../../model/influenceMatrix.ts';
import { influenceCellColour } from './influenceScale.ts';

type Strings = TeachMessages['influence'];

const HEIGHT = 170;
const M = { top: 10, right: 14, bottom: 30, left: 46 };
const UP = symbol(symbolTriangle, 34)()!;
const RING = symbol(symbolCircle, 150)()!;
/** The marks in the map's two hues at their deepest (±1 on a scale whose top is 1). */
const FILL = { plus: influenceCellColour(1, 1), minus: influenceCellColour(-1, 1) };

/** 10 to the power e in superscript digits: 10⁻¹², 10⁰. */
export function powerText(e: number): string {
  return `10${String(e)
    .replace('-', '⁻')
    .replace(/\d/g, (c) => '⁰¹²³⁴⁵⁶⁷⁸⁹'[Number(c)]!)}`;
}

/**
 * The decades of a log axis over [lo, hi] (both > 0): 10^floor(log lo) … 10^ceil(log hi), and
 * ticks on every `step`-th decade so that at most six carry a label.
 */
export function decades(lo: number, hi: number): { domain: [number, number]; ticks: number[] } {
  const e0 = Math.floor(Math.log10(lo));
  const e1 = Math.max(e0 + 1, Math.ceil(Math.log10(hi)));
  const step = Math.max(1, Math.ceil((e1 - e0) / 5));
  const ticks: number[] = [];
  for (let e = e1; e >= e0; e -= step) ticks.push(10 ** e);
  return { domain: [10 ** e0, 10 ** e1], ticks: ticks.reverse() };
}

/** The row profile's drawing: its svg, redrawn for a row and its marked column. */
export interface RowProfile {
  readonly element: SVGSVGElement;
  /** Draws |m_i| of row k of `m` on a log axis, `W` px wide, column `col` marked. */
  draw(m: InfluenceMatrix, k: number, col: number, W: number): void;
  /** Moves the mark to column `col` of the row drawn. */
  mark(col: number): void;
}

/**
 * A row of the influence matrix as a plot (hook `influence-profile`): |m_i| against i on a d3 log
 * axis, ▲ where m_i > 0 and ▼ where m_i < 0 joined by a line, exact zeros (which a log axis cannot
 * place) as rings on the i axis, and the cell the readout reads marked.
 */
export function createRowProfile(parent: HTMLElement, S: Strings): RowProfile {
  const svg = select(parent)
    .append('svg')
    .attr('class', 'ks-influence-profile')
    .attr('data-testid', 'influence-profile')
    .attr('height', HEIGHT);
  const xAxis = svg.append('g').attr('class', 'ks-influence-axis');
  const yAxis = svg.append('g').attr('class', 'ks-influence-axis');
  const yTitle = svg.append('text').attr('class', 'ks-profile-title');
  const path = svg.append('path').attr('class', 'ks-profile-line');
  const dots = svg.append('g');
  const ring = svg.append('path').attr('class', 'ks-profile-mark').attr('d', RING);
  let x = scaleLinear();
  let y = scaleLog();
  let row: [number, number][] = [];

  const place = (i: number, v: number) =>
    v === 0 ? [x(i), HEIGHT - M.bottom] : [x(i), y(Math.abs(v))];

  return {
    element: svg.node()!,
    draw(m, k, col, W) {
      row = [];
      for (let i = m.cols[0]; i <= m.cols[1]; i++) row.push([i, cellOf(m, k, i)]);
      const sizes = row.map(([, v]) => Math.abs(v)).filter((a) => a > 0 && Number.isFinite(a));
      const { domain, ticks } = sizes.length
        ? decades(Math.min(...sizes), Math.max(...sizes))
        : decades(1e-4, 1);
      x = scaleLinear([m.cols[0], m.cols[1]], [M.left, W - M.right]);
      y = scaleLog(domain, [HEIGHT - M.bottom, M.top]);
      svg
        .attr('width', W)
        .attr('data-k', k)
        // An image from its first drawing on, named with it (the part draws in a task after its
        // build: an empty image without a name would be read meanwhile).
        .attr('role', 'img')
        .attr('aria-label', S.profileLabel(k, m.cols[0], m.cols[1]));
      const count = m.cols[1] - m.cols[0] + 1;
      xAxis.attr('transform', `translate(0,${HEIGHT - M.bottom})`).call(
        axisBottom(x)
          .ticks(Math.min(count, Math.floor(W / 40)))
          .tickFormat((i) => (Number.isInteger(i) ? String(i) : '')),
      );
      yAxis.attr('transform', `translate(${M.left},0)`).call(
        axisLeft(y)
          .tickValues(ticks)
          .tickFormat((v) => powerText(Math.round(Math.log10(Number(v))))),
      );
      yTitle
        .attr('x', W - M.right)
        .attr('y', HEIGHT - 2)
        .attr('text-anchor', 'end')
        .text(S.profileAxis);
      path.attr(
        'd',
        line<[number, number]>()
          .defined(([, v]) => v !== 0 && Number.isFinite(v))
          .x(([i]) => x(i))
          .y(([, v]) => y(Math.abs(v)))(row) ?? '',
      );
      dots
        .selectAll<SVGPathElement, [number, number]>('path')
        .data(row, (d) => d[0])
        .join('path')
        .attr('class', ([, v]) =>
          v === 0 ? 'ks-profile-zero' : v > 0 ? 'ks-profile-plus' : 'ks-profile-minus',
        )
        .attr('data-testid', ([i]) => `profile-${i}`)
        .attr('data-value', ([, v]) => String(v))
        .attr('d', ([, v]) => (v === 0 ? symbol(symbolCircle, 20)()! : UP))
        .attr('fill', ([, v]) => (v === 0 ? null : v > 0 ? FILL.plus : FILL.minus))
        .attr('transform', ([i, v]) => {
          const [px, py] = place(i, v);
          return `translate(${px},${py})${v < 0 ? ' rotate(180)' : ''}`;
        });
      this.mark(col);
    },
    mark(col) {
      const at = row.find(([i]) => i === col);
      ring.attr('display', at ? null : 'none');
      if (!at) return;
      const [px, py] = place(at[0], at[1]);
      ring.attr('transform', `translate(${px},${py})`);
    },
  };
}
