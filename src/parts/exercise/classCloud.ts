import type { Scene } from '../../view/figure/scene.ts';

const SVG = 'http://www.w3.org/2000/svg';
/** Screen pixels per cell of the cloud: guesses in one cell are one dot, darker and larger with more. */
export const CLOUD_CELL = 6;

/**
 * A class's guesses of a point (the live classroom's projector) as a cloud on the figure: the
 * guesses binned into CLOUD_CELL-pixel cells, one dot per cell whose size and darkness grow with
 * its count, so 300 guesses read as a density, not 300 overlapping rings; and, once revealed, the
 * true point over them. Positions are model units, placed with the figure's scales at each draw.
 */
export class ClassCloud {
  private readonly layer: SVGGElement;
  private readonly dots: SVGGElement;
  private readonly truth: SVGCircleElement;
  private points: readonly (readonly [number, number])[] = [];
  private truePoint: [number, number] | null = null;

  constructor(
    private readonly svg: SVGSVGElement,
    private readonly scene: Scene,
  ) {
    const doc = svg.ownerDocument;
    this.layer = doc.createElementNS(SVG, 'g');
    this.layer.setAttribute('class', 'ks-cloud-layer');
    this.layer.setAttribute('data-testid', 'room-cloud');
    this.dots = doc.createElementNS(SVG, 'g');
    this.truth = doc.createElementNS(SVG, 'circle');
    this.truth.setAttribute('class', 'ks-guess-true');
    this.truth.setAttribute('r', '8');
    this.truth.setAttribute('data-testid', 'room-truth');
    this.layer.append(this.dots, this.truth);
  }

  /** Shows these guesses (the true point stays as it was). */
  show(points: readonly (readonly [number, number])[]): void {
    this.points = points;
    this.draw();
  }

  /** Shows the true point over the guesses (null: none). */
  reveal(point: [number, number] | null): void {
    this.truePoint = point && [point[0], point[1]];
    this.draw();
  }

  hide(): void {
    this.points = [];
    this.truePoint = null;
    this.layer.remove();
  }

  /** Places the cells with the figure's current scales; keeps the layer on top. */
  draw(): void {
    if (this.points.length === 0 && !this.truePoint) {
      this.layer.remove();
      return;
    }
    if (this.svg.lastElementChild !== this.layer) this.svg.append(this.layer);
    const { sx, sy } = this.scene;
    const cells = new Map<string, { x: number; y: number; n: number }>();
    for (const [x, y] of this.points) {
      const px = sx(x);
      const py = sy(y);
      const key = `${Math.floor(px / CLOUD_CELL)},${Math.floor(py / CLOUD_CELL)}`;
      const c = cells.get(key);
      if (c) {
        c.x += px;
        c.y += py;
        c.n++;
      } else cells.set(key, { x: px, y: py, n: 1 });
    }
    const doc = this.svg.ownerDocument;
    const dots: SVGCircleElement[] = [];
    for (const c of cells.values()) {
      const dot = doc.createElementNS(SVG, 'circle');
      dot.setAttribute('class', 'ks-cloud-dot');
      dot.setAttribute('cx', (c.x / c.n).toFixed(1));
      dot.setAttribute('cy', (c.y / c.n).toFixed(1));
      dot.setAttribute('r', (2.5 + 1.5 * Math.sqrt(c.n)).toFixed(1));
      dot.setAttribute('fill-opacity', Math.min(0.9, 0.3 + 0.12 * c.n).toFixed(2));
      dots.push(dot);
    }
    this.dots.replaceChildren(...dots);
    this.layer.setAttribute('data-count', String(this.points.length));
    this.layer.setAttribute('data-cells', String(cells.size));
    const t = this.truePoint;
    this.truth.style.display = t ? '' : 'none';
    if (t) {
      this.truth.setAttribute('cx', String(sx(t[0])));
      this.truth.setAttribute('cy', String(sy(t[1])));
      this.truth.setAttribute('data-x', String(t[0]));
      this.truth.setAttribute('data-y', String(t[1]));
    }
  }

  destroy(): void {
    this.layer.remove();
  }
}
