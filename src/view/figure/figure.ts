import { drag } from 'd3-drag';
import { scaleLinear } from 'd3-scale';
import { type Selection, select } from 'd3-selection';
import {
  type CurveFactory,
  curveBasisClosed,
  curveBasisOpen,
  curveLinear,
  curveLinearClosed,
  line,
} from 'd3-shape';
import { en, type Messages } from '../../i18n/index.ts';
import type { Model } from '../../model/model.ts';
import { basisWeights, segmentControlIndices } from '../../spline/index.ts';
import { influenceColour } from '../influence.ts';
import { crossAt, plusAt, uniqueId } from '../marks.ts';
import { setChanged } from '../plots/plotFrame.ts';
import { dragPieces, type Pieces } from './pieces.ts';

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

type G = Selection<SVGGElement, unknown, null, undefined>;
const NS = 'http://www.w3.org/2000/svg';
const TOUCH_RADIUS = 22; // px: a 44 px touch target around each knot
const fmt = (v: number) => v.toFixed(2);

/** The interactive figure of Figs. 2 and 3: draws a Model, reports drags; never solves. */
export class Figure {
  readonly element: SVGSVGElement;
  private readonly root: Selection<SVGSVGElement, unknown, null, undefined>;
  /** The drag's own layers (see lift): the bands under the figure, the rest over it. */
  private readonly underlay: Selection<SVGSVGElement, unknown, null, undefined>;
  private readonly overlay: Selection<SVGSVGElement, unknown, null, undefined>;
  private readonly over: Record<
    'bands' | 'polygon' | 'curve' | 'arrows' | 'marks' | 'ghost' | 'knots',
    G
  >;
  private readonly rest: Record<'curve' | 'polygon', SVGPathElement>;
  /** The drag window drawn in the overlays, or null when the figure shows the whole model. */
  private bandRows: { of: Float64Array | undefined; rows: { i: number; d: number }[] } = {
    of: undefined,
    rows: [],
  };
  private lifted: { from: number; count: number; window: number[]; pieces: Pieces } | null = null;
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
    private readonly strings: Messages['figure'] = en.figure,
  ) {
    this.root = select(container)
      .append('svg')
      .attr('class', 'ks-figure')
      .attr('data-testid', 'figure')
      .attr('role', 'group')
      .attr('aria-label', strings.title);
    this.element = this.root.node()!;
    // A drag changes only moveKnot's window of control points, so only the segments, marks and
    // knots near it. Those are drawn, every frame, in two small composited SVGs over and under the
    // figure, which itself then stays untouched: the browser repaints a few dozen elements, not
    // every knot and mark (see `npm run bench:profile`).
    const layerSvg = (cls: string) =>
      (cls === 'ks-figure-underlay'
        ? select(container).insert('svg', '.ks-figure')
        : select(container).append('svg')
      )
        .attr('class', cls)
        .attr('aria-hidden', 'true')
        .attr('visibility', 'hidden');
    this.underlay = layerSvg('ks-figure-underlay');
    this.overlay = layerSvg('ks-figure-overlay');
    const overLayer = (name: string) => this.overlay.append('g').attr('class', `ks-${name}`);
    this.over = {
      bands: this.underlay.append('g').attr('class', 'ks-bands'),
      polygon: overLayer('polygons'),
      curve: overLayer('curves'),
      arrows: overLayer('dq-arrows'),
      marks: overLayer('marks'),
      ghost: overLayer('ghost-layer'),
      knots: overLayer('knots'),
    };
    this.over.polygon.append('path').attr('class', 'ks-polygon ks-polygon-after');
    this.over.curve.append('path').attr('class', 'ks-curve ks-curve-after');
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
    const restPath = (layer: G, cls: string) =>
      layer.append('path').attr('class', `${cls} ks-rest`).attr('visibility', 'hidden').node()!;
    this.rest = {
      polygon: restPath(this.layers.polygons, 'ks-polygon ks-polygon-after'),
      curve: restPath(this.layers.curves, 'ks-curve ks-curve-after'),
    };
    for (const ghost of [this.layers.ghost, this.over.ghost]) {
      ghost
        .append('line')
        .attr('class', 'ks-dp-arrow')
        .attr('marker-end', `url(#${this.markerId})`);
      ghost.append('circle').attr('class', 'ks-ghost').attr('r', 6);
    }
    this.layers.ghost.select('.ks-ghost').attr('data-testid', 'ghost');
    this.root.on('dblclick', (event: MouseEvent) => this.onDoubleClick(event));
    // A drag focuses the knot it takes (the nearest); the browser's own focus on mousedown would
    // then move to the topmost knot under the pointer, a neighbour on a dense curve. Captured,
    // since d3-drag stops the event at the knot.
    this.layers.knots.on('mousedown.focus', (event: MouseEvent) => event.preventDefault(), true);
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
    for (const svg of [this.root, this.underlay, this.overlay])
      svg
        .attr('viewBox', `0 0 ${this.width} ${this.height}`)
        .attr('width', this.width)
        .attr('height', this.height);
    this.lower();
    this.drawCurves(model);
    this.drawMarks(model, 'before', 0, model.n + 1);
    this.drawMarks(model, 'after', 0, model.n + 1);
    this.drawBands(model, this.layers.bands);
    this.drawArrows(model, this.layers.arrows);
    this.drawGhost(model, this.layers.ghost);
    this.drawKnots(model);
  }

  /**
   * Redraws a drag step: control points `from…from+count−1` (cyclic) changed, and knot k moved.
   * The first step of a window lifts it into the overlays; each step then redraws only them.
   * The moved knot's test hooks (data-x, data-y) follow; the control points' are written when the
   * gesture ends (render), which keeps a frame's work to what the person sees.
   */
  update(model: Model, from: number, count: number): void {
    this.model = model;
    if (model.k === null) return;
    const l = this.lifted;
    const lifted = l && l.from === from && l.count === count ? l : this.lift(model, from, count);
    const q = model.controlAfter;
    const piece = (p: number[] | 'closed', spline: boolean) =>
      p === 'closed'
        ? this.wholePath(q, 'closed', spline)
        : this.path(q, p, spline ? curveBasisOpen : curveLinear);
    this.over.curve.select('path').attr('d', piece(lifted.pieces.localCurve, true));
    this.over.polygon.select('path').attr('d', piece(lifted.pieces.localPolygon, false));
    const marks = this.over.marks.node()!.children;
    lifted.window.forEach((i, c) => {
      marks[c]!.setAttribute('d', plusAt(this.sx(q[2 * i]!), this.sy(q[2 * i + 1]!)));
    });
    this.drawBands(model, this.over.bands);
    this.drawArrows(model, this.over.arrows, lifted.window);
    this.drawGhost(model, this.over.ghost);
    const j = model.k - model.first;
    const [kx, ky] = [model.knotsAfter[2 * j]!, model.knotsAfter[2 * j + 1]!];
    const knot = this.knotNode(model, model.k);
    knot?.setAttribute('data-x', String(kx));
    knot?.setAttribute('data-y', String(ky));
    const copy = this.over.knots.select<SVGGElement>('.ks-moved').node();
    if (copy) placeAt(copy, this.sx(kx), this.sy(ky));
  }

  /**
   * Starts drawing a drag window in the overlays: the figure's after-curve and polygon become
   * their static rest (segments that the window does not touch), and what the window changes
   * (its marks, bands, arrows, the ghost, the moved knot and its neighbours) moves to the overlays.
   */
  private lift(model: Model, from: number, count: number): NonNullable<Figure['lifted']> {
    this.lower(); // another window of the same gesture: start from the figure as drawn
    const total = model.n + 1;
    const pieces = dragPieces(total, model.curve, from, count);
    const window = Array.from({ length: count }, (_, c) => (from + c) % total);
    const q = model.controlAfter;
    this.rest.curve.setAttribute(
      'd',
      pieces.restCurve.map((r) => this.path(q, r, curveBasisOpen)).join(''),
    );
    this.rest.polygon.setAttribute(
      'd',
      pieces.restPolygon.map((r) => this.path(q, r, curveLinear)).join(''),
    );
    for (const el of [this.rest.curve, this.rest.polygon]) el.setAttribute('visibility', 'visible');
    for (const hook of ['.ks-curve-after', '.ks-polygon-after'] as const)
      this.root.select(`${hook}:not(.ks-rest)`).attr('visibility', 'hidden');
    const inWindow = new Set(window);
    const hooks = this.afterMarks();
    for (const i of window) hooks[i]!.setAttribute('visibility', 'hidden');
    this.layers.arrows
      .selectAll<SVGLineElement, number>('line')
      .attr('visibility', (i) => (inWindow.has(i) ? 'hidden' : null));
    this.layers.bands.attr('visibility', 'hidden');
    this.layers.ghost.attr('visibility', 'hidden');
    // The overlay's marks: one + per window control point, in its influence colour.
    const m = model.exact?.m;
    this.over.marks
      .selectAll('path')
      .data(window)
      .join('path')
      .attr('class', 'ks-ctrl ks-ctrl-after')
      .attr('stroke', (i) => (m ? influenceColour(m[i]!) : null));
    // The knots the local curve passes, copied so it stays under them; the moved one follows the drag.
    const knots = this.over.knots.node()!;
    knots.replaceChildren();
    const count0 = model.knotsAfter.length / 2;
    // The local curve reaches three control points past the window on each side; so do the copies
    // (each knot once, also when the window wraps around a whole closed curve).
    const copied = new Set<number>();
    for (let i = from - 3; i <= from + count + 2; i++) {
      const j =
        model.curve === 'closed'
          ? (((i - model.first) % count0) + count0) % count0
          : i - model.first;
      const g = this.layers.knots.node()!.children[j];
      if (j < 0 || j >= count0 || !g || copied.has(j)) continue;
      copied.add(j);
      const copy = g.cloneNode(true) as SVGGElement;
      for (const a of [...copy.attributes]) if (a.name !== 'class') copy.removeAttribute(a.name);
      copy.querySelector('.ks-knot-hit')?.remove();
      if (j + model.first === model.k && g.matches(':focus-visible'))
        copy.classList.add('ks-focus');
      knots.append(copy);
    }
    this.knotNode(model, model.k!)?.classList.add('ks-lifted');
    this.underlay.attr('visibility', 'visible');
    this.overlay.attr('visibility', 'visible');
    this.lifted = { from, count, window, pieces };
    return this.lifted;
  }

  /** The figure's + marks (test hooks `ctrl-after-i`), index i = control point i. */
  private afterMarks(): HTMLCollection {
    return this.layers.marks.select<SVGGElement>('.ks-marks-after').node()!.children;
  }

  /** Ends a lift (render draws the whole model again in the figure). */
  private lower(): void {
    const lifted = this.lifted;
    if (!lifted) return;
    this.lifted = null;
    const hooks = this.afterMarks();
    for (const i of lifted.window) hooks[i]?.setAttribute('visibility', 'visible');
    this.underlay.attr('visibility', 'hidden');
    this.overlay.attr('visibility', 'hidden');
    // Empty the overlays too: a child with visibility="visible" (the ghost, a selected knot's
    // ring) would still show inside a hidden <svg>.
    for (const layer of [this.over.bands, this.over.arrows, this.over.marks, this.over.knots])
      layer.selectAll('*').remove();
    this.over.ghost.attr('visibility', 'hidden');
    for (const layer of [this.over.curve, this.over.polygon]) layer.select('path').attr('d', null);
    for (const el of [this.rest.curve, this.rest.polygon]) el.setAttribute('visibility', 'hidden');
    this.layers.bands.attr('visibility', null);
    this.layers.arrows.selectAll('line').attr('visibility', null);
    this.layers.knots.selectAll('.ks-lifted').classed('ks-lifted', false);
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
  private wholePath(q: Float64Array, curve: 'open' | 'closed', spline: boolean): string {
    const idx = Array.from({ length: q.length / 2 }, (_, i) => i);
    const closed = curve === 'closed';
    const shape = spline
      ? closed
        ? curveBasisClosed
        : curveBasisOpen
      : closed
        ? curveLinearClosed
        : curveLinear;
    return this.path(q, idx, shape);
  }

  /** The path through control points `idx` (indices into q) with a d3-shape curve. */
  private path(q: Float64Array, idx: number[], shape: CurveFactory): string {
    return (
      line<number>()
        .x((i) => this.sx(q[2 * i]!))
        .y((i) => this.sy(q[2 * i + 1]!))
        .curve(shape)(idx) ?? ''
    );
  }

  /** The two curves and control polygons (the after pair hidden with no move). */
  private drawCurves(model: Model): void {
    const shown = model.k === null ? 'hidden' : null;
    const draw = (layer: G, cls: string, q: Float64Array, spline: boolean, vis?: string | null) =>
      layer
        .select(`.${cls}:not(.ks-rest)`)
        .attr('d', this.wholePath(q, model.curve, spline))
        .attr('visibility', vis === undefined ? null : vis);
    draw(this.layers.curves, 'ks-curve-before', model.controlBefore, true);
    draw(this.layers.polygons, 'ks-polygon-before', model.controlBefore, false);
    draw(this.layers.curves, 'ks-curve-after', model.controlAfter, true, shown);
    draw(this.layers.polygons, 'ks-polygon-after', model.controlAfter, false, shown);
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
      group.node()!.append(p);
    }
    const m = model.exact?.m;
    for (let i = from; i < from + count; i++) {
      const el = nodes[i] as SVGPathElement;
      el.setAttribute('data-testid', `ctrl-${which}-${i}`);
      el.setAttribute('data-x', String(q[2 * i]));
      el.setAttribute('data-y', String(q[2 * i + 1]));
      const at = which === 'before' ? crossAt : plusAt;
      el.setAttribute('d', at(this.sx(q[2 * i]!), this.sy(q[2 * i + 1]!)));
      if (which === 'after') {
        el.setAttribute('visibility', model.k === null ? 'hidden' : 'visible');
        if (m) el.setAttribute('stroke', influenceColour(m[i]!));
      }
    }
  }

  /** Under the after-curve, each segment that moved noticeably, coloured by its D_i. */
  private drawBands(model: Model, layer: G): void {
    const D = model.k !== null ? model.exact?.D : undefined;
    // The segments that move noticeably depend on k alone: found once per move, not per frame.
    if (this.bandRows.of !== D) {
      const rows: { i: number; d: number }[] = [];
      if (D)
        for (let j = 0; j < D.length; j++)
          if (D[j]! > 2e-3) rows.push({ i: j + model.first, d: D[j]! });
      this.bandRows = { of: D, rows };
    }
    const count = model.n + 1;
    const bands = layer
      .selectAll<SVGPathElement, { i: number; d: number }>('path')
      .data(this.bandRows.rows, (r) => r.i)
      .join('path');
    setChanged(bands, 'class', () => 'ks-band');
    setChanged(bands, 'stroke', (r) => influenceColour(r.d));
    // One segment alone: curveBasisOpen on its four control points draws exactly P_i(t).
    bands.attr('d', (r) =>
      this.path(model.controlAfter, segmentControlIndices(count, model.curve, r.i), curveBasisOpen),
    );
  }

  /** Optional ΔQ arrows from each control point's old to its new place (only those longer than 1 px). */
  private drawArrows(model: Model, layer: G, only?: number[]): void {
    const rows: number[] = [];
    if (this.options.arrows && model.k !== null) {
      for (const i of only ?? Array.from({ length: model.n + 1 }, (_, i) => i)) {
        const dx = this.sx(model.controlAfter[2 * i]!) - this.sx(model.controlBefore[2 * i]!);
        const dy =
          this.sy(model.controlAfter[2 * i + 1]!) - this.sy(model.controlBefore[2 * i + 1]!);
        if (dx * dx + dy * dy > 1) rows.push(i);
      }
    }
    const b = model.controlBefore;
    const a = model.controlAfter;
    layer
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
  private drawGhost(model: Model, layer: G): void {
    const show = model.k !== null && (model.d[0] !== 0 || model.d[1] !== 0);
    const visibility = show ? 'visible' : 'hidden';
    if (layer.attr('visibility') !== visibility) layer.attr('visibility', visibility);
    if (!show || model.k === null) return;
    const j = model.k - model.first;
    const x0 = this.sx(model.knotsBefore[2 * j]!);
    const y0 = this.sy(model.knotsBefore[2 * j + 1]!);
    const x1 = this.sx(model.knotsAfter[2 * j]!);
    const y1 = this.sy(model.knotsAfter[2 * j + 1]!);
    layer.select('.ks-ghost').attr('cx', x0).attr('cy', y0);
    const len = Math.hypot(x1 - x0, y1 - y0);
    const back = Math.min(len, 9) / Math.max(len, 1e-9); // stop short of the knot's dot
    layer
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
    placeAt(g, this.sx(x), this.sy(y));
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

/**
 * Puts a knot's circles and label at (x, y) px. Absolute coordinates, no transform: a transform
 * per knot gives the browser a paint chunk and a property node per knot to re-layerize each frame.
 */
function placeAt(g: Element, x: number, y: number): void {
  const [px, py] = [String(x), String(y)];
  for (const c of g.children) {
    c.setAttribute(c.localName === 'text' ? 'x' : 'cx', px);
    c.setAttribute(c.localName === 'text' ? 'y' : 'cy', py);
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
