import { select } from 'd3-selection';
import { en, type Messages } from '../../i18n/index.ts';
import { legendEntries } from './legendEntries.ts';

const NS = 'http://www.w3.org/2000/svg';

/** One swatch: a small SVG with a single shape, drawn with the figure's own classes. */
function swatch(
  doc: Document,
  tag: 'path' | 'circle',
  attrs: Readonly<Record<string, string | number>>,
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
    const doc = container.ownerDocument;
    const ul = select(container)
      .append('ul')
      .attr('class', 'ks-figure-legend')
      .attr('data-testid', 'legend');
    const data = legendEntries(strings);
    for (const entry of data.swatches) {
      const li = ul.append('li');
      li.node()!.append(swatch(doc, entry.tag, entry.attrs));
      li.append('span').text(entry.label);
    }
    const ramp = ul.append('li').attr('class', 'ks-ramp');
    const svg = ramp
      .append('svg')
      .attr('width', 172)
      .attr('height', 30)
      .attr('aria-hidden', 'true');
    data.ramp.stops.forEach((stop, j) => {
      svg
        .append('rect')
        .attr('x', 2 + j * 34)
        .attr('y', 2)
        .attr('width', 34)
        .attr('height', 10)
        .attr('fill', stop.colour);
      svg
        .append('text')
        .attr('class', 'ks-ramp-label')
        .attr('x', 19 + j * 34)
        .attr('y', 26)
        .attr('text-anchor', 'middle')
        .text(stop.label);
    });
    ramp.append('span').text(data.ramp.label);
    this.list = ul.node()!;
  }

  /** Removes the key. */
  destroy(): void {
    this.list.remove();
  }
}
