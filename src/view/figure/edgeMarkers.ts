import { select } from 'd3-selection';
import type { Model } from '../../model/model.ts';
import { edgeMarks, MAX_MARKERS } from './edgeMarks.ts';

const NS = 'http://www.w3.org/2000/svg';

/** What the markers say: the button's text and its help (`Messages['figure']`). */
export interface EdgeMarkerStrings {
  offView: string;
  offViewHelp: string;
}

import { setAttr } from './attr.ts';
import { subscript } from './labelLayer.ts';
import type { Scene } from './scene.ts';

const r2 = (v: number) => Math.round(v * 100) / 100;

/**
 * Arrows at the figure's edge pointing to the moved control points out of view, with a Fit view
 * button on the figure that shows while one does. Drawn in an svg of their own over the figure
 * (not in it: a drag frame does not repaint the figure, and an export does not draw them). The
 * view never changes during a drag: the markers say where the point went and the button
 * brings it back into view, one tap away. A frame writes only what changed: a fixed pool of
 * MAX_MARKERS groups, hidden when unused.
 */
export class EdgeMarkers {
  /** The markers' svg (the figure sizes it with itself). */
  readonly svg: SVGSVGElement;
  readonly button: HTMLButtonElement;
  private readonly pool: SVGGElement[] = [];

  constructor(container: HTMLElement, strings: EdgeMarkerStrings, onFit: () => void) {
    const doc = container.ownerDocument;
    this.svg = doc.createElementNS(NS, 'svg') as SVGSVGElement;
    this.svg.setAttribute('class', 'ks-figure-markers');
    this.svg.setAttribute('aria-hidden', 'true');
    container.append(this.svg);
    for (let c = 0; c < MAX_MARKERS; c++) {
      const g = doc.createElementNS(NS, 'g') as SVGGElement;
      g.setAttribute('class', 'ks-edge-marker');
      g.setAttribute('visibility', 'hidden');
      g.append(doc.createElementNS(NS, 'path'), doc.createElementNS(NS, 'text'));
      this.svg.append(g);
      this.pool.push(g);
    }
    const button = doc.createElement('button');
    button.type = 'button';
    button.className = 'ks-fit-view ks-fit-figure';
    button.dataset.testid = 'fit-figure';
    button.textContent = strings.offView;
    button.title = strings.offViewHelp;
    button.hidden = true;
    button.addEventListener('click', onFit);
    container.append(button);
    this.button = button;
  }

  /** Draws the markers of the model's move at the scene's scales: O(MAX_MARKERS). */
  draw(model: Model, scene: Scene): void {
    const marks = edgeMarks(model, scene);
    this.pool.forEach((g, c) => {
      const m = marks[c];
      if (!m) {
        setAttr(g, 'visibility', 'hidden');
        setAttr(g, 'data-testid', null);
        return;
      }
      const { x, y, ux, uy } = m;
      // A triangle whose tip is at (x, y), pointing along u, and the point's name behind it.
      const [bx, by] = [x - 12 * ux, y - 12 * uy];
      const [px, py] = [-uy * 6, ux * 6];
      const [path, text] = g.children as unknown as [SVGPathElement, SVGTextElement];
      setAttr(
        path,
        'd',
        `M${r2(x)},${r2(y)}L${r2(bx + px)},${r2(by + py)}L${r2(bx - px)},${r2(by - py)}Z`,
      );
      setAttr(text, 'x', r2(x - 22 * ux));
      setAttr(text, 'y', r2(y - 22 * uy + 4));
      const name = `Q${subscript(m.i)}`;
      if (text.textContent !== name) text.textContent = name;
      setAttr(g, 'data-testid', `edge-marker-${m.i}`);
      setAttr(g, 'data-dx', r2(ux));
      setAttr(g, 'data-dy', r2(uy));
      setAttr(g, 'visibility', null);
    });
    const none = marks.length === 0;
    if (this.button.hidden !== none) this.button.hidden = none;
  }

  /** Sizes the markers' svg as the figure. */
  size(width: number, height: number): void {
    select(this.svg)
      .attr('viewBox', `0 0 ${width} ${height}`)
      .attr('width', width)
      .attr('height', height);
  }

  /** Removes the markers and the button. */
  destroy(): void {
    this.svg.remove();
    this.button.remove();
  }
}
