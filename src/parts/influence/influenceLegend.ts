import { axisBottom } from 'd3-axis';
import { scaleLinear } from 'd3-scale';
import { select } from 'd3-selection';
import type { TeachMessages } from '../../i18n/index.ts';
import { MINUS, readable } from '../../view/format.ts';
import { GAP, LOG_MIN, rampColour, signedLogT, TOP_MIN, ZERO_COLOUR } from './influenceScale.ts';

/**
 * The colour bar's ticks, each side of 0: every decade from 10^LOG_MIN below the top's, and the
 * top itself (the largest |m| shown: 1.73, 2.27, 5.43), where the bar ends.
 */
export function barTicks(top: number): number[] {
  const side: number[] = [];
  for (let e = LOG_MIN; 10 ** e < top; e++) side.push(10 ** e);
  side.push(top);
  return [...side.map((v) => -v).reverse(), 0, ...side];
}

/**
 * The ticks that carry a label: 0, the top, and every other decade above 10^LOG_MIN (whose label
 * would run into 0's across the gap; the title names it) — none within 0.6 of a decade below the
 * top, where its label would run into the top's (√3 against 1).
 */
export function labelled(v: number, top: number): boolean {
  const a = Math.abs(v);
  if (a === 0 || a === top) return true;
  const e = Math.round(Math.log10(a));
  return e > LOG_MIN && (e - LOG_MIN) % 2 === 0 && Math.log10(top) - e >= 0.6;
}

/** The scale's top in words: √3 when it is √3, else its value (5.43). */
export function topText(top: number): string {
  return top === TOP_MIN ? '√3' : readable(top, 3);
}

/** A tick's words: −10⁻⁴, 0, the top's value (1.73, −5.43). */
export function tickText(v: number, top: number): string {
  const a = Math.abs(v);
  const sign = v < 0 ? MINUS : '';
  if (a === 0) return '0';
  if (a === top) return `${sign}${readable(top, 3)}`;
  const e = Math.round(Math.log10(a));
  if (e === 0) return `${sign}1`;
  return `${sign}10${String(e)
    .replace('-', '⁻')
    .replace(/\d/g, (c) => '⁰¹²³⁴⁵⁶⁷⁸⁹'[Number(c)]!)}`;
}

/**
 * The influence matrix's colour bar into `box` (its contents replaced), `W` px wide: the scheme
 * sampled along t, the signed values at their positions (its ends at ±top, the largest |m|
 * shown) and a title naming the range 10⁻⁴ … top.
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
    .attr('fill', (j) => rampColour((j + 0.5) / STEPS));
  // The gap around 0: no non-zero m is drawn in it (signedLogT keeps GAP from the centre).
  svg
    .append('rect')
    .attr('class', 'ks-influence-gap')
    .attr('x', t(0.5 - GAP / 2))
    .attr('y', 4)
    .attr('width', t(0.5 + GAP / 2) - t(0.5 - GAP / 2))
    .attr('height', BAR)
    .attr('fill', ZERO_COLOUR);
  const ticks = barTicks(top);
  svg
    .append('g')
    .attr('class', 'ks-influence-axis')
    .attr('transform', `translate(0,${4 + BAR})`)
    .call(
      axisBottom(t)
        .tickValues(ticks.map((v) => signedLogT(v, top)))
        .tickFormat((_, j) => (labelled(ticks[j]!, top) ? tickText(ticks[j]!, top) : ''))
        .tickSizeOuter(0),
    );
  const title = box.ownerDocument.createElement('p');
  title.className = 'ks-influence-bar-title';
  title.textContent = words;
  box.append(title);
}
