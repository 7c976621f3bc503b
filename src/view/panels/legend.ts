import { select } from 'd3-selection';
import { en, type Messages } from '../../i18n/index.ts';
import { BAND_CORE, classNameOf, encodeMark } from '../encoding.ts';
import { type LegendData, type LegendShape, legendEntries, SWATCH } from './legendEntries.ts';

const NS = 'http://www.w3.org/2000/svg';

/** One swatch: a small SVG with the given shapes, drawn with the figure's own classes. */
function swatch(doc: Document, shapes: readonly LegendShape[]): SVGSVGElement {
  const svg = doc.createElementNS(NS, 'svg');
  svg.setAttribute('width', String(SWATCH.width));
  svg.setAttribute('height', String(SWATCH.height));
  svg.setAttribute('aria-hidden', 'true');
  for (const [tag, attrs, text] of shapes) {
    const shape = doc.createElementNS(NS, tag);
    for (const [k, v] of Object.entries(attrs)) shape.setAttribute(k, String(v));
    if (text) shape.textContent = text;
    svg.append(shape);
  }
  return svg;
}

/** Width of one class's column in the encoding's key, in px. */
const CELL = 50;

/**
 * The figure's key: line styles, the paper's marks, what × and + in one place mean, the Qᵢ
 * labels, and the encoding's five classes (encoding.ts), each drawn exactly as the figure draws
 * that class: a + mark in its colour and width, and (for the classes a band is drawn in) a band
 * with its core of paper.
 */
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
    data.swatches.forEach((entry, j) => {
      const li = ul.append('li').attr('data-testid', `legend-item-${j}`);
      li.node()!.append(swatch(doc, entry.shapes));
      li.append('span').text(entry.label);
    });
    this.classes(ul, data.classes);
    this.list = ul.node()!;
  }

  /** The encoding's key: one column per class, its + and band over its range. */
  private classes(
    ul: ReturnType<typeof select<HTMLUListElement, unknown>>,
    key: LegendData['classes'],
  ) {
    const li = ul.append('li').attr('class', 'ks-ramp');
    const svg = li
      .append('svg')
      .attr('class', 'ks-enc-key')
      .attr('width', CELL * key.classes.length + 4)
      .attr('height', 52)
      .attr('aria-hidden', 'true');
    for (const c of key.classes) {
      const g = svg
        .append('g')
        .attr('class', `ks-enc-cell ${classNameOf(c)}`)
        .attr('data-testid', `legend-class-${c.index}`)
        .attr('transform', `translate(${2 + c.index * CELL},0)`);
      const mark = g
        .append('path')
        .attr('class', 'ks-ctrl ks-ctrl-after')
        .attr('data-testid', `legend-mark-${c.index}`)
        .attr('d', `M${CELL / 2 - 6},9h12m-6,-6v12`);
      encodeMark(mark.node()!, c);
      // Bands are drawn only for D > 0.002, so never in the first class: no swatch promises one.
      if (c.index > 0) {
        g.append('rect')
          .attr('class', `ks-band-swatch ${classNameOf(c)}`)
          .attr('data-testid', `legend-band-${c.index}`)
          .attr('x', 3)
          .attr('y', 26 - c.band / 2)
          .attr('width', CELL - 6)
          .attr('height', c.band)
          .attr('fill', c.colour);
        g.append('rect')
          .attr('class', 'ks-band-swatch-core')
          .attr('x', 3)
          .attr('y', 26 - BAND_CORE / 2)
          .attr('width', CELL - 6)
          .attr('height', BAND_CORE);
      }
      g.append('text')
        .attr('class', 'ks-ramp-label')
        .attr('x', CELL / 2)
        .attr('y', 47)
        .attr('text-anchor', 'middle')
        .text(c.label);
    }
    li.append('span').text(key.label);
  }

  /** Removes the key. */
  destroy(): void {
    this.list.remove();
  }
}
