import { drag } from 'd3-drag';
import { scaleLinear } from 'd3-scale';
import { type Selection, select } from 'd3-selection';
import { curveBasisClosed, curveBasisOpen, curveLinear, curveLinearClosed, line } from 'd3-shape';
import type { Model } from '../app/model.ts';
import { basisWeights, segmentControlIndices } from '../spline/index.ts';
import { CROSS, PLUS, uniqueId } from './marks.ts';
import { influenceColour } from './scale.ts';

/** What the figure asks of the page: the gestures it saw, in model units (y up). */
export interface FigureHandlers {
  dragStart(k: number): void;
  dragMove(k: number, dx: number, dy: number): void;
  dragEnd(k: number): void;
  focusKnot(k: number): void;
  keydown(k: number, event: KeyboardEvent): void;
  insert(segment: number, t: number): void;
}

/** Display options the person can toggle. */
export interface FigureOptions {
  arrows: boolean;
  labels: boolean;
  /** No dragging, no keyboard focus, no double-click insert: the state is only shown. */
  readonly?: boolean;
}

/** Visible strings of the figure (English; `figure.ja.ts` holds the Japanese twin). */
export const STRINGS = {
  title: 'Curve before (solid) and after (dashed) the move of one knot',
  knot: (i: number, x: string, y: string) => `Knot P${i}, x ${x}, y ${y}`,
  knotRole: 'draggable knot',
  knotHelp: 'Drag, or use the arrow keys (Shift for 10 units); Enter commits, Escape resets.',
};

type G = Selection<SVGGElement, unknown, null, undefined>;
const NS = 'http://www.w3.org/2000/svg';
const TOUCH_RADIUS = 22; // px: a 44 px touch target around each knot
const fmt = (v: number) => v.toFixed(2);

/** The interactive figure of Figs. 2 and 3: draws a Model, reports drags; never solves. */
export class Figure {
  readonly element: SVGSVGElement;
  private readonly root: Selection<SVGSVGElement, unknown, null, undefined>;
  private readonly overlay: Selection<SVGSVGElement, unknown, null, undefined>;
  private readonly layers: Record<
    'bands' | 'polygons' | 'curves' | 'arrows' | 'marks' | 'ghost' | 'knots',
    G
  >;
  private readonly markerId = uniqueId('ks-arrow');
  private readonly helpId = uniqueId('ks-help');
  private sx = scaleLinear();
  private sy = scaleLinear();
  private width = 600;
  private height = 420;
  private model: Model | null = null;
  private options: FigureOptions = { arrows: false, labels: true };
  private selected: number | null = null;
  private activeDrag: number | null = null;
  private fittedWidth = 0;

  /** `strings` are its labels and help text, in the widget's language (English by default). */
  constructor(
    container: HTMLElement,
    private readonly handlers: FigureHandlers,
    private readonly strings: typeof STRINGS = STRINGS,
  ) {
    this.root = select(container)
      .append('svg')
      .attr('class', 'ks-figure')
      .attr('data-testid', 'figure')
      .attr('role', 'group')
      .attr('aria-label', strings.title);
    this.element = this.root.node()!;
    // During a drag the after-curve and its polygon change across the whole width every frame; drawn
    // in a separate, composited SVG on top, only that layer is repainted, not every knot and mark.
    this.overlay = select(container)
      .append('svg')
      .attr('class', 'ks-figure-overlay')
      .attr('aria-hidden', 'true')
      .attr('visibility', 'hidden');
    this.overlay.append('path').attr('class', 'ks-polygon ks-polygon-after');
    this.overlay.append('path').attr('class', 'ks-curve ks-curve-after');
    const defs = this.root.append('defs');
    defs
      .append('marker')
      .attr('id', this.markerId)
      .attr('viewBox', '0 0 10 10')
      .attr('refX', 9)
      .attr('refY', 5)
      .attr('markerWidth', 7)
      .attr('markerHeight', 7)
      .attr('orient', 'auto-start-reverse')
      .append('path')
      .attr('class', 'ks-arrowhead')
      .attr('d', 'M0,0L10,5L0,10z');
    this.root.append('desc').attr('id', this.helpId).text(strings.knotHelp);
    const layer = (name: string) => this.root.append('g').attr('class', `ks-${name}`);
    this.layers = {
      bands: layer('bands'),
      polygons: layer('polygons'),
      curves: layer('curves'),
      arrows: layer('dq-arrows'),
      marks: layer('marks'),
      ghost: layer('ghost-layer'), // not 'ks-ghost': that class styles the ghost circle itself
      knots: layer('knots'),
    };
    this.layers.curves
      .append('path')
      .attr('class', 'ks-curve ks-curve-before')
      .attr('data-testid', 'curve-before');
    this.layers.curves
      .append('path')
      .attr('class', 'ks-curve ks-curve-after')
      .attr('data-testid', 'curve-after');
    this.layers.polygons.append('path').attr('class', 'ks-polygon ks-polygon-before');
    this.layers.polygons.append('path').attr('class', 'ks-polygon ks-polygon-after');
    this.layers.ghost
      .append('line')
      .attr('class', 'ks-dp-arrow')
      .attr('marker-end', `url(#${this.markerId})`);
    this.layers.ghost.append('circle').attr('class', 'ks-ghost').attr('r', 6);
    this.root.on('dblclick', (event: MouseEvent) => this.onDoubleClick(event));
  }

  /** Sets the pixel size (from the container's width) and redraws. */
  resize(width: number): void {
    this.width = Math.max(240, Math.round(width));
    if (this.model) this.render(this.model, this.selected, this.options);
  }

  /** Is a drag gesture in progress on this figure? */
  get dragging(): boolean {
    return this.activeDrag !== null;
  }

  /** Ends a drag from outside (pointercancel, window blur): the page then ignores its last events. */
  cancelDrag(): void {
    const k = this.activeDrag;
    this.activeDrag = null;
    if (k !== null) this.handlers.dragEnd(k);
  }

  /** Draws everything from the model: scales are fitted here, and kept during a drag. */
  render(model: Model, selected: number | null, options: FigureOptions): void {
    this.model = model;
    this.selected = selected;
    this.options = options;
    if (!this.dragging && this.needsFit(model)) this.fit(model);
    this.root
      .attr('viewBox', `0 0 ${this.width} ${this.height}`)
      .attr('width', this.width)
      .attr('height', this.height);
    this.overlay
      .attr('viewBox', `0 0 ${this.width} ${this.height}`)
      .attr('width', this.width)
      .attr('height', this.height);
    this.drawCurves(model);
    this.drawMarks(model, 'before', 0, model.n + 1);
    this.drawMarks(model, 'after', 0, model.n + 1);
    this.drawBands(model);
    this.drawArrows(model);
    this.drawGhost(model);
    this.drawKnots(model);
  }

  /** Redraws what a drag step changed: control points `from…from+count−1` (cyclic), the curves, the knot. */
  update(model: Model, from: number, count: number): void {
    this.model = model;
    this.drawCurves(model, true);
    const total = model.n + 1;
    if (from + count <= total) this.drawMarks(model, 'after', from, count);
    else {
      this.drawMarks(model, 'after', from, total - from);
      this.drawMarks(model, 'after', 0, from + count - total);
    }
    this.drawBands(model);
    this.drawArrows(model);
    this.drawGhost(model);
    if (model.k !== null) this.placeKnot(model, model.k);
  }

  /**
   * Keeps the scales while the content still fits well, so the figure does not jump after each
   * move; refits when something left the frame, the content fills too little of it, or the size changed.
   */
  private needsFit(model: Model): boolean {
    if (this.fittedWidth !== this.width) return true;
    const [x0, x1, y0, y1] = bounds(model);
    const px = [this.sx(x0), this.sx(x1)];
    const py = [this.sy(y1), this.sy(y0)];
    const inside =
      px[0]! >= 4 && px[1]! <= this.width - 4 && py[0]! >= 4 && py[1]! <= this.height - 4;
    const fills =
      px[1]! - px[0]! > 0.6 * (this.width - 56) || py[1]! - py[0]! > 0.6 * (this.height - 56);
    return !(inside && fills);
  }

  /** Equal-unit scales that fit every knot and control point, y up. */
  private fit(model: Model): void {
    this.fittedWidth = this.width;
    const [x0, x1, y0, y1] = bounds(model);
    const pad = 28;
    const w = Math.max(x1 - x0, 1e-9);
    const h = Math.max(y1 - y0, 1e-9);
    const aspect = Math.min(1.1, Math.max(0.5, h / w));
    this.height = Math.round(
      Math.min(640, Math.max(240, (this.width - 2 * pad) * aspect + 2 * pad)),
    );
    const s = Math.min((this.width - 2 * pad) / w, (this.height - 2 * pad) / h);
    const cx = (this.width - s * w) / 2;
    const cy = (this.height - s * h) / 2;
    this.sx = scaleLinear()
      .domain([x0, x1])
      .range([cx, cx + s * w]);
    this.sy = scaleLinear()
      .domain([y0, y1])
      .range([this.height - cy, this.height - cy - s * h]);
  }

  /** d3-shape draws the B-spline itself: basis curves on Q_0…Q_n are exactly the paper's curve. */
  private path(
    q: Float64Array,
    curve: 'open' | 'closed',
    spline: boolean,
    from = 0,
    to = q.length / 2 - 1,
  ): string {
    const idx: number[] = [];
    for (let i = from; i <= to; i++) idx.push(i);
    const closed = curve === 'closed';
    const shape = spline
      ? closed
        ? curveBasisClosed
        : curveBasisOpen
      : closed
        ? curveLinearClosed
        : curveLinear;
    return (
      line<number>()
        .x((i) => this.sx(q[2 * i]!))
        .y((i) => this.sy(q[2 * i + 1]!))
        .curve(shape)(idx) ?? ''
    );
  }

  /** The two curves and control polygons; during a drag only "after" changes, so only it is redrawn. */
  private drawCurves(model: Model, afterOnly = false): void {
    const [before, after] = [
      this.layers.curves.select('.ks-curve-before'),
      this.layers.curves.select('.ks-curve-after'),
    ];
    if (!afterOnly) {
      before.attr('d', this.path(model.controlBefore, model.curve, true));
      this.layers.polygons
        .select('.ks-polygon-before')
        .attr('d', this.path(model.controlBefore, model.curve, false));
    }
    const curveD = this.path(model.controlAfter, model.curve, true);
    const polygonD = this.path(model.controlAfter, model.curve, false);
    // The figure's own paths stay current (test hooks, export); while dragging they are hidden and
    // the overlay shows them, so their repaint does not spread over the whole figure.
    const shown = model.k === null ? 'hidden' : afterOnly ? 'hidden' : null;
    after.attr('d', curveD).attr('visibility', shown);
    this.layers.polygons.select('.ks-polygon-after').attr('d', polygonD).attr('visibility', shown);
    this.overlay.attr('visibility', afterOnly && model.k !== null ? 'visible' : 'hidden');
    if (afterOnly) {
      this.overlay.select('.ks-curve-after').attr('d', curveD);
      this.overlay.select('.ks-polygon-after').attr('d', polygonD);
    }
  }

  /** × (before) or + (after) marks for control points from…from+count−1, with their test hooks. */
  private drawMarks(model: Model, which: 'before' | 'after', from: number, count: number): void {
    const q = which === 'before' ? model.controlBefore : model.controlAfter;
    let group = this.layers.marks.select<SVGGElement>(`.ks-marks-${which}`);
    if (group.empty()) group = this.layers.marks.append('g').attr('class', `ks-marks-${which}`);
    const nodes = group.node()!.children;
    const total = model.n + 1;
    while (nodes.length > total) nodes[nodes.length - 1]!.remove();
    while (nodes.length < total) {
      const p = document.createElementNS(NS, 'path');
      p.setAttribute('class', `ks-ctrl ks-ctrl-${which}`);
      p.setAttribute('d', which === 'before' ? CROSS : PLUS);
      group.node()!.append(p);
    }
    const m = model.exact?.m;
    for (let i = from; i < from + count; i++) {
      const el = nodes[i] as SVGPathElement;
      el.setAttribute('data-testid', `ctrl-${which}-${i}`);
      el.setAttribute('data-x', String(q[2 * i]));
      el.setAttribute('data-y', String(q[2 * i + 1]));
      el.setAttribute('transform', `translate(${this.sx(q[2 * i]!)},${this.sy(q[2 * i + 1]!)})`);
      if (which === 'after') {
        el.setAttribute('visibility', model.k === null ? 'hidden' : 'visible');
        if (m) el.setAttribute('stroke', influenceColour(m[i]!));
      }
    }
  }

  /** Under the after-curve, each segment that moved noticeably, coloured by its D_i. */
  private drawBands(model: Model): void {
    const D = model.exact?.D;
    const rows: { i: number; d: number }[] = [];
    if (D && model.k !== null) {
      for (let j = 0; j < D.length; j++)
        if (D[j]! > 2e-3) rows.push({ i: j + model.first, d: D[j]! });
    }
    const count = model.n + 1;
    this.layers.bands
      .selectAll<SVGPathElement, { i: number; d: number }>('path')
      .data(rows, (r) => r.i)
      .join('path')
      .attr('class', 'ks-band')
      .attr('stroke', (r) => influenceColour(r.d))
      .attr('d', (r) => {
        // One segment alone: curveBasisOpen on its four control points draws exactly P_i(t).
        const q = new Float64Array(8);
        segmentControlIndices(count, model.curve, r.i).forEach((j, c) => {
          q[2 * c] = model.controlAfter[2 * j]!;
          q[2 * c + 1] = model.controlAfter[2 * j + 1]!;
        });
        return this.path(q, 'open', true);
      });
  }

  /** Optional ΔQ arrows from each control point's old to its new place (only those longer than 1 px). */
  private drawArrows(model: Model): void {
    const rows: number[] = [];
    if (this.options.arrows && model.k !== null) {
      for (let i = 0; i <= model.n; i++) {
        const dx = this.sx(model.controlAfter[2 * i]!) - this.sx(model.controlBefore[2 * i]!);
        const dy =
          this.sy(model.controlAfter[2 * i + 1]!) - this.sy(model.controlBefore[2 * i + 1]!);
        if (dx * dx + dy * dy > 1) rows.push(i);
      }
    }
    const b = model.controlBefore;
    const a = model.controlAfter;
    this.layers.arrows
      .selectAll<SVGLineElement, number>('line')
      .data(rows, (i) => i)
      .join('line')
      .attr('class', 'ks-dq-arrow')
      .attr('marker-end', `url(#${this.markerId})`)
      .attr('x1', (i) => this.sx(b[2 * i]!))
      .attr('y1', (i) => this.sy(b[2 * i + 1]!))
      .attr('x2', (i) => this.sx(a[2 * i]!))
      .attr('y2', (i) => this.sy(a[2 * i + 1]!));
  }

  /** The moved knot's original place (a ghost) and the ΔP arrow to where it is now. */
  private drawGhost(model: Model): void {
    const show = model.k !== null && (model.d[0] !== 0 || model.d[1] !== 0);
    this.layers.ghost.attr('visibility', show ? 'visible' : 'hidden');
    if (!show || model.k === null) return;
    const j = model.k - model.first;
    const x0 = this.sx(model.knotsBefore[2 * j]!);
    const y0 = this.sy(model.knotsBefore[2 * j + 1]!);
    const x1 = this.sx(model.knotsAfter[2 * j]!);
    const y1 = this.sy(model.knotsAfter[2 * j + 1]!);
    this.layers.ghost
      .select('.ks-ghost')
      .attr('cx', x0)
      .attr('cy', y0)
      .attr('data-testid', 'ghost');
    const len = Math.hypot(x1 - x0, y1 - y0);
    const back = Math.min(len, 9) / Math.max(len, 1e-9); // stop short of the knot's dot
    this.layers.ghost
      .select('.ks-dp-arrow')
      .attr('x1', x0)
      .attr('y1', y0)
      .attr('x2', x1 - (x1 - x0) * back)
      .attr('y2', y1 - (y1 - y0) * back);
  }

  private drawKnots(model: Model): void {
    const count = model.knotsAfter.length / 2;
    const ids = Array.from({ length: count }, (_, j) => j + model.first);
    const h = this.handlers;
    const place = (k: number) => ({
      k,
      x: this.sx(model.knotsAfter[2 * (k - model.first)]!),
      y: this.sy(model.knotsAfter[2 * (k - model.first) + 1]!),
    });
    const behaviour = drag<SVGGElement, number, { k: number; x: number; y: number }>()
      .container(this.element)
      .touchable(() => true)
      .filter((event: MouseEvent) => this.activeDrag === null && !event.button && !event.ctrlKey)
      // On a dense curve the 44 px targets overlap and the topmost is not the one meant: the drag
      // takes the knot nearest to the pointer, as d3's own examples do for crowded points.
      .subject((event, k) => place(this.nearestKnot(model, event.x, event.y) ?? k))
      .on('start', (event) => {
        const k = event.subject.k;
        this.activeDrag = k;
        // Focus follows the finger or mouse, so the arrow keys continue the same move.
        this.knotNode(model, k)?.focus({ preventScroll: true });
        h.dragStart(k);
      })
      .on('drag', (event) => {
        const k = event.subject.k;
        if (this.activeDrag !== k) return;
        const s = this.sx(1) - this.sx(0);
        h.dragMove(k, event.dx / s, -event.dy / s);
      })
      .on('end', (event) => {
        const k = event.subject.k;
        if (this.activeDrag !== k) return;
        this.activeDrag = null;
        h.dragEnd(k);
      });
    const interactive = !this.options.readonly;
    const knots = this.layers.knots
      .selectAll<SVGGElement, number>('g.ks-knot')
      .data(ids, (k) => k)
      .join((enter) => {
        const g = enter.append('g').attr('class', 'ks-knot');
        g.append('circle').attr('class', 'ks-knot-hit').attr('r', TOUCH_RADIUS);
        g.append('circle').attr('class', 'ks-knot-ring').attr('r', 11);
        g.append('circle').attr('class', 'ks-knot-dot').attr('r', 5.5);
        g.append('text')
          .attr('class', 'ks-knot-label')
          .attr('dy', -12)
          .attr('text-anchor', 'middle');
        return g;
      })
      .attr('data-testid', (k) => `knot-${k}`)
      .attr('tabindex', interactive ? 0 : null)
      .attr('role', interactive ? 'button' : 'img')
      .attr('aria-roledescription', interactive ? this.strings.knotRole : null)
      .attr('aria-describedby', interactive ? this.helpId : null)
      .classed('ks-moved', (k) => k === model.k)
      .classed('ks-selected', (k) => k === this.selected)
      .on('focus', (_, k) => h.focusKnot(k))
      .on('keydown', (event: KeyboardEvent, k) => interactive && h.keydown(k, event));
    if (interactive) {
      knots.call(behaviour);
      // d3-drag follows mouse and touch events on the window; capturing the pointer as well keeps
      // pen and mouse events on the knot and makes the browser's pointercancel arrive here.
      knots.on('pointerdown.capture', (event: PointerEvent) => {
        (event.currentTarget as Element).setPointerCapture?.(event.pointerId);
      });
    } else knots.on('.drag', null).on('pointerdown.capture', null);
    knots.select('text').text((k) => (this.options.labels && count <= 40 ? `P${k}` : ''));
    for (const k of ids) this.placeKnot(model, k);
  }

  /** The knot (paper index) nearest to the point (px), if one is within the touch radius. */
  private nearestKnot(model: Model, px: number, py: number): number | null {
    let best: number | null = null;
    let bestD = TOUCH_RADIUS * TOUCH_RADIUS;
    const a = model.knotsAfter;
    for (let j = 0; j < a.length / 2; j++) {
      const dx = this.sx(a[2 * j]!) - px;
      const dy = this.sy(a[2 * j + 1]!) - py;
      const d = dx * dx + dy * dy;
      if (d <= bestD) {
        bestD = d;
        best = j + model.first;
      }
    }
    return best;
  }

  private knotNode(model: Model, k: number): SVGGElement | undefined {
    return this.layers.knots.node()!.children[k - model.first] as SVGGElement | undefined;
  }

  /** Focuses knot k (after a redraw, so keyboard users keep their place). */
  focusKnot(k: number): void {
    if (this.model) this.knotNode(this.model, k)?.focus({ preventScroll: true });
  }

  /** Positions knot k and refreshes its test hooks and label. */
  private placeKnot(model: Model, k: number): void {
    const j = k - model.first;
    const x = model.knotsAfter[2 * j]!;
    const y = model.knotsAfter[2 * j + 1]!;
    const g = this.knotNode(model, k);
    if (!g) return;
    g.setAttribute('transform', `translate(${this.sx(x)},${this.sy(y)})`);
    g.setAttribute('data-x', String(x));
    g.setAttribute('data-y', String(y));
    g.setAttribute('aria-label', this.strings.knot(k, fmt(x), fmt(y)));
  }

  /** A double click on the curve inserts a knot there: the nearest segment and parameter, found by sampling. */
  private onDoubleClick(event: MouseEvent): void {
    const model = this.model;
    if (!model || this.options.readonly || (event.target as Element).closest('.ks-knot')) return;
    const rect = this.element.getBoundingClientRect();
    const px = ((event.clientX - rect.left) * this.width) / rect.width;
    const py = ((event.clientY - rect.top) * this.height) / rect.height;
    const q = model.controlAfter;
    const count = model.n + 1;
    const segments = model.curve === 'open' ? model.n - 2 : model.n + 1;
    let best = { d: Number.POSITIVE_INFINITY, i: 0, t: 0 };
    const w = new Float64Array(4);
    for (let s = 0; s < segments; s++) {
      const i = s + model.first;
      const c = segmentControlIndices(count, model.curve, i);
      for (let step = 1; step < 20; step++) {
        const t = step / 20;
        basisWeights(t, w);
        let x = 0;
        let y = 0;
        for (let m = 0; m < 4; m++) {
          x += w[m]! * q[2 * c[m]!]!;
          y += w[m]! * q[2 * c[m]! + 1]!;
        }
        const d = Math.hypot(this.sx(x) - px, this.sy(y) - py);
        if (d < best.d) best = { d, i, t };
      }
    }
    if (best.d <= TOUCH_RADIUS) this.handlers.insert(best.i, best.t);
  }
}

/** Bounds [x0, x1, y0, y1] of every knot and control point, before and after, in model units. */
function bounds(model: Model): [number, number, number, number] {
  let x0 = Number.POSITIVE_INFINITY;
  let x1 = Number.NEGATIVE_INFINITY;
  let y0 = x0;
  let y1 = x1;
  for (const a of [model.knotsBefore, model.knotsAfter, model.controlBefore, model.controlAfter]) {
    for (let i = 0; i < a.length; i += 2) {
      x0 = Math.min(x0, a[i]!);
      x1 = Math.max(x1, a[i]!);
      y0 = Math.min(y0, a[i + 1]!);
      y1 = Math.max(y1, a[i + 1]!);
    }
  }
  return [x0, x1, y0, y1];
}
