import { select } from 'd3-selection';
import { en, type Messages } from '../../i18n/index.ts';
import { influenceColour } from '../influence.ts';
import { CROSS, PLUS } from '../marks.ts';

const NS = 'http://www.w3.org/2000/svg';

/** One swatch: a small SVG with a single shape, drawn with the figure's own classes. */
function swatch(
  doc: Document,
  tag: 'path' | 'circle',
  attrs: Record<string, string | number>,
): SVGSVGElement {
  const svg = doc.createElementNS(NS, 'svg');
  svg.setAttribute('width', '34');
  svg.setAttribute('height', '16');
  svg.setAttribute('aria-hidden', 'true');
  const shape = doc.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) shape.setAttribute(k, String(v));
  svg.append(shape);
  return svg;
}

/** The figure's key: line styles, the paper's marks, and the influence colour ramp. */
export class Legend {
  private readonly list: HTMLUListElement;

  /** Builds the key into `container`, its words from `strings` (English by default). */
  constructor(container: HTMLElement, strings: Messages['legend'] = en.legend) {
    const S = strings;
    const doc = container.ownerDocument;
    const ul = select(container)
      .append('ul')
      .attr('class', 'ks-figure-legend')
      .attr('data-testid', 'legend');
    const items: [SVGSVGElement, string][] = [
      [swatch(doc, 'path', { class: 'ks-curve ks-curve-before', d: 'M2,8H32' }), S.before],
      [swatch(doc, 'path', { class: 'ks-curve ks-curve-after', d: 'M2,8H32' }), S.after],
      [
        swatch(doc, 'path', {
          class: 'ks-ctrl ks-ctrl-before',
          transform: 'translate(17,8)',
          d: CROSS,
        }),
        S.ctrlBefore,
      ],
      [
        swatch(doc, 'path', {
          class: 'ks-ctrl ks-ctrl-after',
          transform: 'translate(17,8)',
          d: PLUS,
        }),
        S.ctrlAfter,
      ],
      [swatch(doc, 'circle', { class: 'ks-knot-dot', cx: 17, cy: 8, r: 5 }), S.knot],
      [swatch(doc, 'circle', { class: 'ks-ghost', cx: 17, cy: 8, r: 5 }), S.ghost],
    ];
    for (const [svg, text] of items) {
      const li = ul.append('li');
      li.node()!.append(svg);
      li.append('span').text(text);
    }
    const ramp = ul.append('li').attr('class', 'ks-ramp');
    const svg = ramp
      .append('svg')
      .attr('width', 172)
      .attr('height', 30)
      .attr('aria-hidden', 'true');
    const stops: [number, string][] = [
      [1e-4, '10⁻⁴'],
      [1e-3, '10⁻³'],
      [1e-2, '0.01'],
      [1e-1, '0.1'],
      [1, '≥ 1'],
    ];
    stops.forEach(([v, label], j) => {
      svg
        .append('rect')
        .attr('x', 2 + j * 34)
        .attr('y', 2)
        .attr('width', 34)
        .attr('height', 10)
        .attr('fill', influenceColour(v));
      svg
        .append('text')
        .attr('class', 'ks-ramp-label')
        .attr('x', 19 + j * 34)
        .attr('y', 26)
        .attr('text-anchor', 'middle')
        .text(label);
    });
    ramp.append('span').text(S.influence);
    this.list = ul.node()!;
  }

  /** Removes the key. */
  destroy(): void {
    this.list.remove();
  }
}
