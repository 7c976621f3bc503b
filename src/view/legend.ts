import { select } from 'd3-selection';
import { CROSS, PLUS } from './marks.ts';
import { influenceColour } from './scale.ts';

/** Visible strings of the legend (English; the i18n pass swaps this object). */
export const STRINGS = {
  before: 'before the move',
  after: 'after the move',
  ctrlBefore: 'control point before',
  ctrlAfter: 'control point after',
  knot: 'knot (drag me)',
  ghost: 'moved knot’s old place, ΔP',
  influence: 'how far it moved per unit ΔP: |mᵢ| for control points (+), Dᵢ for segments (band)',
};

/** The figure's key: line styles, the paper's marks, and the influence colour ramp. */
export class Legend {
  constructor(container: HTMLElement) {
    const S = STRINGS;
    const ul = select(container)
      .append('ul')
      .attr('class', 'ks-figure-legend')
      .attr('data-testid', 'legend');
    const item = (
      draw: (svg: ReturnType<typeof select<SVGSVGElement, unknown>>) => void,
      text: string,
    ) => {
      const li = ul.append('li');
      const svg = li.append('svg').attr('width', 34).attr('height', 16).attr('aria-hidden', 'true');
      draw(svg as unknown as ReturnType<typeof select<SVGSVGElement, unknown>>);
      li.append('span').text(text);
    };
    item(
      (s) => s.append('path').attr('class', 'ks-curve ks-curve-before').attr('d', 'M2,8H32'),
      S.before,
    );
    item(
      (s) => s.append('path').attr('class', 'ks-curve ks-curve-after').attr('d', 'M2,8H32'),
      S.after,
    );
    item(
      (s) =>
        s
          .append('path')
          .attr('class', 'ks-ctrl ks-ctrl-before')
          .attr('transform', 'translate(17,8)')
          .attr('d', CROSS),
      S.ctrlBefore,
    );
    item(
      (s) =>
        s
          .append('path')
          .attr('class', 'ks-ctrl ks-ctrl-after')
          .attr('transform', 'translate(17,8)')
          .attr('d', PLUS),
      S.ctrlAfter,
    );
    item(
      (s) =>
        s.append('circle').attr('class', 'ks-knot-dot').attr('cx', 17).attr('cy', 8).attr('r', 5),
      S.knot,
    );
    item(
      (s) => s.append('circle').attr('class', 'ks-ghost').attr('cx', 17).attr('cy', 8).attr('r', 5),
      S.ghost,
    );
    const ramp = ul.append('li').attr('class', 'ks-ramp');
    const svg = ramp
      .append('svg')
      .attr('width', 150)
      .attr('height', 30)
      .attr('aria-hidden', 'true');
    const values = [1e-4, 1e-3, 1e-2, 1e-1, 1];
    values.forEach((v, j) => {
      svg
        .append('rect')
        .attr('x', 2 + j * 29)
        .attr('y', 2)
        .attr('width', 29)
        .attr('height', 10)
        .attr('fill', influenceColour(v));
      svg
        .append('text')
        .attr('class', 'ks-ramp-label')
        .attr('x', 16 + j * 29)
        .attr('y', 26)
        .attr('text-anchor', 'middle')
        .text(v >= 1 ? '≥ 1' : String(v));
    });
    ramp.append('span').text(S.influence);
  }
}
