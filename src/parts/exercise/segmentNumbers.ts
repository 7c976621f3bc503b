import type { Model } from '../../model/model.ts';
import { segmentCount } from '../../spline/index.ts';
import type { Scene } from '../../view/figure/scene.ts';

const SVG = 'http://www.w3.org/2000/svg';

/** Screen pixels between a segment's midpoint and its number (off the curve, to one side). */
export const NUMBER_OFFSET = 14;

/** What a tap on a number tells the owner: the segment chosen (paper index). */
export interface SegmentNumbersHandlers {
  pick(segment: number): void;
}

/**
 * The segments' numbers on the figure while a segment question is open: segment i (P_i → P_{i+1},
 * the paper's numbering; a closed curve's segment n closes the loop) at the midpoint of the
 * before-curve, P_i(½) = (Q_{i−1} + 23Q_i + 23Q_{i+1} + Q_{i+2}) / 48, set off along the normal.
 * Every number is drawn alike and from the before-curve only, so none tells the answer. A tap or
 * click on one picks it (the owner fills the answer field); the field stays the way to answer by
 * keyboard, so the numbers are hidden from screen readers (the question says how they run).
 */
export class SegmentNumbers {
  private readonly layer: SVGGElement;
  private model: Model | null = null;
  private readonly off: () => void;

  constructor(
    private readonly svg: SVGSVGElement,
    private readonly scene: Scene,
    handlers: SegmentNumbersHandlers,
  ) {
    const doc = svg.ownerDocument;
    this.layer = doc.createElementNS(SVG, 'g') as SVGGElement;
    this.layer.setAttribute('class', 'ks-seg-numbers');
    this.layer.setAttribute('aria-hidden', 'true');
    this.layer.setAttribute('data-testid', 'segment-numbers');
    // A press on a number is the number's, not a pan of the figure or a knot's drag.
    const mine = (e: Event) => e.stopPropagation();
    this.layer.addEventListener('mousedown', mine);
    this.layer.addEventListener('pointerdown', mine);
    this.layer.addEventListener('touchstart', mine, { passive: true });
    const click = (e: Event) => {
      const g = (e.target as Element).closest?.('[data-segment]');
      if (g) handlers.pick(Number(g.getAttribute('data-segment')));
    };
    this.layer.addEventListener('click', click);
    this.off = () => this.layer.removeEventListener('click', click);
  }

  /** Numbers the segments of `model`'s before-curve (drawn now and at every `draw`). */
  show(model: Model): void {
    this.model = model;
    this.draw();
  }

  /** Takes the numbers off the figure. */
  hide(): void {
    this.model = null;
    this.layer.replaceChildren();
    this.layer.remove();
  }

  /** Places the numbers with the figure's current scales, on top of the figure. */
  draw(): void {
    const m = this.model;
    if (!m) return;
    if (this.svg.lastElementChild !== this.layer) this.svg.append(this.layer);
    const { sx, sy } = this.scene;
    const q = m.controlBefore;
    const count = m.n + 1;
    // Q_j in screen space; an open curve's Q_{−1}, Q_{n+1} never occur (segments 1…n−2).
    const at = (j: number): [number, number] => {
      const w = ((j % count) + count) % count;
      return [sx(q[2 * w]!), sy(q[2 * w + 1]!)];
    };
    const segments = segmentCount(m.n, m.curve);
    const doc = this.svg.ownerDocument;
    const nodes = this.layer.children;
    for (let s = 0; s < segments; s++) {
      const i = m.first + s;
      const [a, b, c, d] = [at(i - 1), at(i), at(i + 1), at(i + 2)];
      // The midpoint and the tangent there: x(½) = (1, 23, 23, 1)/48, x′(½) = (−1, −5, 5, 1)/8.
      const x = (a[0] + 23 * b[0] + 23 * c[0] + d[0]) / 48;
      const y = (a[1] + 23 * b[1] + 23 * c[1] + d[1]) / 48;
      const tx = -a[0] - 5 * b[0] + 5 * c[0] + d[0];
      const ty = -a[1] - 5 * b[1] + 5 * c[1] + d[1];
      const len = Math.hypot(tx, ty) || 1;
      // The normal to the left of the direction of travel (screen y is down).
      const px = x + (NUMBER_OFFSET * ty) / len;
      const py = y - (NUMBER_OFFSET * tx) / len;
      let g = nodes[s] as SVGGElement | undefined;
      if (!g) {
        g = doc.createElementNS(SVG, 'g') as SVGGElement;
        g.setAttribute('class', 'ks-seg-number');
        const disc = doc.createElementNS(SVG, 'circle');
        disc.setAttribute('r', '10');
        const text = doc.createElementNS(SVG, 'text');
        text.setAttribute('text-anchor', 'middle');
        text.setAttribute('dy', '0.35em');
        g.append(disc, text);
        this.layer.append(g);
      }
      g.setAttribute('transform', `translate(${px},${py})`);
      g.setAttribute('data-segment', String(i));
      g.setAttribute('data-testid', `segment-number-${i}`);
      g.lastElementChild!.textContent = String(i);
    }
    while (nodes.length > segments) nodes[nodes.length - 1]!.remove();
  }

  /** Removes the layer and its listener. */
  destroy(): void {
    this.off();
    this.layer.remove();
  }
}
