import { axisBottom } from 'd3-axis';
import { scaleLinear } from 'd3-scale';
import { select } from 'd3-selection';
import type { TeachMessages } from '../../i18n/index.ts';
import { MINUS, readable } from '../../view/format.ts';
import { GAP, rdBu, signedLogT, TOP_MIN } from './influenceScale.ts';

/** Colour-bar ticks: 0 and ±10⁻⁶, ±10⁻⁴, ±10⁻², ±1 and the scale's ±top, at their place on it. */
function ticksOf(top: number): number[] {
  const inner = [1e-6, 1e-4, 1e-2, 1];
  return [-top, ...inner.map((v) => -v).reverse(), 0, ...inner, top];
}

/** The ticks that carry a label (±top and ±10⁻⁶ sit too near their neighbours; the title names them). */
const LABELLED = [-1, -1e-2, -1e-4, 0, 1e-4, 1e-2, 1];

/** The scale's top in words: √3 when it is √3, else its value (5.43). */
export function topText(top: number): string {
  return top === TOP_MIN ? '√3' : readable(top, 3);
}

/** A tick's words: −10⁻⁴, 0, 1. */
function tickText(v: number): string {
  const a = Math.abs(v);
  const sign = v < 0 ? MINUS : '';
  if (a === 0) return '0';
  if (a === 1) return `${sign}1`;
  const e = Math.round(Math.log10(a));
  return `${sign}10${String(e)
    .replace('-', '⁻')
    .replace(/\d/g, (c) => '⁰¹²³⁴⁵⁶⁷⁸⁹'[Number(c)]!)}`;
}

/**
 * The influence matrix's colour bar into `box` (its contents replaced), `W` px wide: the scheme
 * sampled along t, the signed values at their positions and a title naming the range 10⁻⁶ … top.
 */
export function drawInfluenceLegend(
  box: HTMLElement,
  S: TeachMessages['influence'],
  W: number,
  top: number,
): void {
  box.replaceChildren();
  const BAR = 14;
  const words = S.legend(topText(top));
  const svg = select(box)
    .append('svg')
    .attr('class', 'ks-influence-bar')
    .attr('data-testid', 'influence-legend')
    .attr('width', W + 40)
    .attr('height', BAR + 24)
    .attr('role', 'img')
    .attr('aria-label', words);
  const t = scaleLinear([0, 1], [20, W + 20]);
  const STEPS = 96;
  svg
    .append('g')
    .selectAll('rect')
    .data(Array.from({ length: STEPS }, (_, j) => j))
    .join('rect')
    .attr('x', (j) => t(j / STEPS))
    .attr('y', 4)
    .attr('width', W / STEPS + 0.5)
    .attr('height', BAR)
    .attr('fill', (j) => rdBu((j + 0.5) / STEPS));
  // The gap around 0: no non-zero m is drawn in it (signedLogT keeps GAP from the centre).
  svg
    .append('rect')
    .attr('class', 'ks-influence-gap')
    .attr('x', t(0.5 - GAP / 2))
    .attr('y', 4)
    .attr('width', t(0.5 + GAP / 2) - t(0.5 - GAP / 2))
    .attr('height', BAR)
    .attr('fill', rdBu(0.5));
  const ticks = ticksOf(top);
  svg
    .append('g')
    .attr('class', 'ks-influence-axis')
    .attr('transform', `translate(0,${4 + BAR})`)
    .call(
      axisBottom(t)
        .tickValues(ticks.map((v) => signedLogT(v, top)))
        .tickFormat((_, j) => (LABELLED.includes(ticks[j]!) ? tickText(ticks[j]!) : ''))
        .tickSizeOuter(0),
    );
  const title = box.ownerDocument.createElement('p');
  title.className = 'ks-influence-bar-title';
  title.textContent = words;
  box.append(title);
}
