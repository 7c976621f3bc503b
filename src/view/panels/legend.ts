import { select } from 'd3-selection';
import { en, type Messages } from '../../i18n/index.ts';
import { classNameOf } from '../encoding.ts';
import type { Compare } from '../figure/compare.ts';
import {
  appendShapes,
  CELL,
  CELL_HEIGHT,
  classCell,
  compareSwatches,
  type LegendData,
  type LegendShape,
  type LegendSwatch,
  legendEntries,
  SWATCH,
} from './legendEntries.ts';

const NS = 'http://www.w3.org/2000/svg';

/** One swatch: a small SVG with the given shapes, drawn with the figure's own classes. */
function swatch(doc: Document, shapes: readonly LegendShape[]): SVGSVGElement {
  const svg = doc.createElementNS(NS, 'svg');
  svg.setAttribute('width', String(SWATCH.width));
  svg.setAttribute('height', String(SWATCH.height));
  svg.setAttribute('aria-hidden', 'true');
  appendShapes(doc, svg, shapes);
  return svg;
}

/** One entry of the key: its swatch and its words, with the test hook `testid`. */
function item(doc: Document, entry: LegendSwatch, testid: string): HTMLLIElement {
  const li = doc.createElement('li');
  li.setAttribute('data-testid', testid);
  const span = doc.createElement('span');
  span.textContent = entry.label;
  li.append(swatch(doc, entry.shapes), span);
  return li;
}

/**
 * The figure's key: line styles, the paper's marks, what × and + in one place mean, the Qᵢ
 * labels, and the encoding's five classes (encoding.ts), each drawn exactly as the figure draws
 * that class: a + mark in its colour and width, and (for the classes a band is drawn in) a band
 * with its core of paper.
 */
export class Legend {
  private readonly list: HTMLUListElement;
  private compared: Compare = 'none';
  /** The Qᵢ entry's words, and the pairs of control points they name as one. */
  private readonly qText: HTMLSpanElement | null;
  private same = '';

  /** Builds the key into `container`, its words from `strings` (English by default). */
  constructor(
    container: HTMLElement,
    private readonly strings: Messages['legend'] = en.legend,
  ) {
    const doc = container.ownerDocument;
    const ul = select(container)
      .append('ul')
      .attr('class', 'ks-figure-legend')
      .attr('data-testid', 'legend');
    const data = legendEntries(strings);
    const items = data.swatches.map((entry, j) => item(doc, entry, `legend-item-${j}`));
    ul.node()!.append(...items);
    const q = data.swatches.findIndex((entry) => entry.id === 'q-label');
    this.qText = items[q]?.querySelector('span') ?? null;
    this.classes(ul, data.classes);
    this.list = ul.node()!;
  }

  /**
   * Names the control points the figure draws as one in the Qᵢ entry ("Q₀ = Q₁: two in one
   * place"), only those that are (model/doubledEnds.ts): none under natural or not-a-knot ends.
   */
  setSame(pairs: readonly (readonly [number, number])[]): void {
    const same = pairs.join(';');
    if (same === this.same || !this.qText) return;
    this.same = same;
    this.qText.textContent = this.strings.qLabel(pairs);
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
      .attr('height', CELL_HEIGHT)
      .attr('aria-hidden', 'true');
    for (const c of key.classes) {
      const g = svg
        .append('g')
        .attr('class', `ks-enc-cell ${classNameOf(c)}`)
        .attr('data-testid', `legend-class-${c.index}`)
        .attr('transform', `translate(${2 + c.index * CELL},0)`);
      appendShapes(li.node()!.ownerDocument, g.node()!, classCell(c));
    }
    li.append('span').text(key.label);
  }

  /**
   * Shows the comparison curve's entries (hooks `legend-cr-before`, `legend-cr-after`) after the
   * B-spline's two while `compare` is on, and none while it is off.
   */
  setCompare(compare: Compare): void {
    if (compare === this.compared) return;
    this.compared = compare;
    for (const li of this.list.querySelectorAll('[data-testid^="legend-cr-"]')) li.remove();
    const doc = this.list.ownerDocument;
    const items = compareSwatches(compare, this.strings).map((entry, j) =>
      item(doc, entry, `legend-cr-${j ? 'after' : 'before'}`),
    );
    this.list.querySelector('[data-testid="legend-item-1"]')?.after(...items);
  }

  /** Removes the key. */
  destroy(): void {
    this.list.remove();
  }
}
