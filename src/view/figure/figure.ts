import { type Selection, select } from 'd3-selection';
import { en, type Messages } from '../../i18n/index.ts';
import type { Model } from '../../model/model.ts';
import { uniqueId } from '../marks.ts';
import { later } from '../steps.ts';
import { chunk } from './chunk.ts';
import type { CatmullRomCurves } from './compare.ts';
import { drawControlHandles } from './controlHandles.ts';
import { nearestOnCurve } from './curvePick.ts';
import { hookedControls } from './dense.ts';
import {
  Bands,
  buildGhost,
  Curves,
  drawArrows,
  drawGhost,
  type G,
  type Layers,
  Marks,
} from './draw.ts';
import type { EdgeMarkers } from './edgeMarkers.ts';
import { edgeMarks } from './edgeMarks.ts';
import type { FigureHandlers } from './handlers.ts';
import { Knots, nearestKnot } from './knots.ts';
import { drawLabels, followLabels, type LabelScene } from './labelLayer.ts';
import type { FigureOptions } from './options.ts';
import { DragOverlay } from './overlay.ts';
import { Scene } from './scene.ts';
import { Zoom } from './zoom.ts';

export { type FigureHandlers, NO_HANDLERS } from './handlers.ts';

/** The edge markers' drawing: fetched the first time a moved control point leaves the view. */
const edgeChunk = chunk(() => import('./edgeMarkers.ts'));
/** The Catmull–Rom comparison's drawing (most figures never show it): fetched when asked for. */
const compareChunk = chunk(() => import('./compare.ts'));

/** The edge markers' chunk, for a caller that needs them drawn at once (a test). */
export const loadEdgeMarkers = () => edgeChunk.load();
/** The comparison's chunk, for a caller that needs it drawn at once (an export, a test). */
export const loadCompare = () => compareChunk.load();
export type { FigureOptions } from './options.ts';

/** The interactive figure of Figs. 2 and 3: draws a Model, reports drags; never solves. */
export class Figure {
  readonly element: SVGSVGElement;
  private readonly root: Selection<SVGSVGElement, unknown, null, undefined>;
  private readonly layers: Layers;
  /** The scales and size the figure is drawn with (read by the page's teaching layers). */
  readonly scene = new Scene();
  private readonly bands = new Bands();
  private readonly curves = new Curves();
  /** The comparison's curves, once its chunk is here and one was asked for. */
  private crCurves: CatmullRomCurves | null = null;
  private readonly marks: Marks;
  private readonly knots: Knots;
  private readonly overlay: DragOverlay;
  private readonly zoom: Zoom;
  /** Arrows at the edge to moved control points out of view, and Fit view on the figure. */
  private edges: EdgeMarkers | null = null;
  private readonly markerId = uniqueId('ks-arrow');
  private readonly helpId = uniqueId('ks-help');
  private readonly qLabels: G;
  private readonly box: HTMLElement;
  /** What the last label pass placed (its boxes in px), for tests. */
  labelScene: LabelScene | null = null;
  /** The scales (Scene.version) the labels were placed with: a refit places them afresh. */
  private labelVersion = -1;
  /** Cancels a label pass still waiting for its task (render's `labelsLater`). */
  private cancelLabels: (() => void) | null = null;
  private model: Model | null = null;
  /** Called after each render and drag step (the page's teaching layers draw on top then). */
  drawn: ((model: Model, step: boolean) => void) | null = null;
  private options: FigureOptions = { arrows: false, labels: true };
  private selected: number | null = null;

  /** Draws into `container`'s own document; `strings` are its labels and help text (English by default). */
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
    const curve = (layer: G, cls: string, testid?: string) =>
      layer
        .append('path')
        .attr('class', cls)
        .attr('data-testid', testid ?? null);
    curve(this.layers.curves, 'ks-curve ks-curve-before', 'curve-before');
    curve(this.layers.curves, 'ks-curve ks-curve-after', 'curve-after');
    curve(this.layers.polygons, 'ks-polygon ks-polygon-before');
    curve(this.layers.polygons, 'ks-polygon ks-polygon-after');
    this.marks = new Marks(this.layers.marks);
    this.box = container;
    this.qLabels = this.root.insert<SVGGElement>('g', '.ks-knots').attr('class', 'ks-q-labels');
    buildGhost(this.layers.ghost, this.markerId);
    this.layers.ghost.select('.ks-ghost').attr('data-testid', 'ghost');
    this.knots = new Knots(
      this.layers.knots,
      this.element,
      this.scene,
      handlers,
      strings,
      this.helpId,
    );
    this.knots.controlNode = (i) => this.marks.node('after', i);
    this.overlay = new DragOverlay(container, {
      root: this.root,
      layers: this.layers,
      scene: this.scene,
      bands: this.bands,
      knots: this.knots,
      marks: this.marks,
      markerId: this.markerId,
      qLabels: this.qLabels,
    });
    this.root.on('dblclick', (event: MouseEvent) => this.onDoubleClick(event));
    // After the knots' drag, so a press on a knot is the drag's (it stops the event there).
    this.zoom = new Zoom(this.element, {
      allow: (event) =>
        handlers.shifting() === null &&
        (event.type !== 'mousedown' || this.knots.under(event as MouseEvent) === null),
      zoomed: (t) => {
        // Dropped mid-shift: d3-zoom's own transform goes back to the drawn one (no jump later).
        if (handlers.shifting() !== null) return this.zoom.set(this.scene.transform);
        this.scene.zoomTo(t);
        if (this.model) this.render(this.model, this.selected, this.options);
      },
      size: () => [this.scene.width, this.scene.height],
    });
  }

  /**
   * Sets the pixel size (from the container's width; at most `maxHeight` tall) and redraws; the
   * size it has already redraws nothing (issue 23: the ResizeObserver's first call after the
   * opening drew Fig. 2 a second time, labels and all).
   */
  resize(width: number, maxHeight?: number): void {
    const version = this.scene.version;
    if (!this.scene.resize(width, maxHeight)) return;
    if (this.scene.version !== version) this.zoom.set(this.scene.transform);
    if (this.model) this.render(this.model, this.selected, this.options);
  }

  /**
   * Draws everything from the model. The view is fitted here only when asked (the first render,
   * fitView: a preset, link or file, the Fit view button), never after a move: the dragged knot
   * must stay under the pointer. With `labelsLater` the labels are placed in a task after this
   * one, once the rest could paint (a big figure's opening, issue 23), unless a render or a drag
   * frame comes first.
   */
  render(model: Model, selected: number | null, options: FigureOptions, labelsLater = false): void {
    this.model = model;
    this.selected = selected;
    this.options = options;
    const { scene, layers } = this;
    if (this.handlers.shifting() === null && scene.needsFit()) {
      scene.fit(model);
      this.zoom.set(scene.transform);
    }
    for (const svg of [this.root, ...this.overlay.svgs])
      svg
        .attr('viewBox', `0 0 ${scene.width} ${scene.height}`)
        .attr('width', scene.width)
        .attr('height', scene.height);
    this.edges?.size(scene.width, scene.height);
    this.overlay.lower();
    this.curves.draw(model, scene, layers);
    const compare = options.compare ?? 'none';
    if (compare !== 'none' && !this.crCurves) {
      const m = compareChunk.here;
      if (m) this.crCurves = new m.CatmullRomCurves(this.layers.curves);
      else
        loadCompare().then(
          () => this.model && this.render(this.model, this.selected, this.options),
          () => {}, // not drawn; the next render asks again
        );
    }
    this.crCurves?.draw(model, scene, compare);
    const handled = this.knots.draw(model, selected, options);
    const hooked = hookedControls(model, selected, handled);
    this.marks.draw(model, scene, hooked);
    drawControlHandles(
      this.marks,
      model,
      hooked,
      this.handlers,
      this.strings,
      this.helpId,
      !options.readonly,
    );
    this.bands.draw(model, scene, layers.bands);
    drawArrows(model, scene, layers.arrows, this.markerId, options.arrows);
    drawGhost(model, scene, layers.ghost);
    // Layers the person switched off: classes on the box, so the drag's overlays follow them.
    for (const [cls, on] of [
      ['ks-hide-polygons', options.polygons],
      ['ks-hide-band', options.band],
      ['ks-hide-before', options.before],
    ] as const)
      this.box.classList.toggle(cls, on === false);
    this.cancelLabels?.();
    const place = () => {
      this.cancelLabels = null;
      this.labelScene = drawLabels(
        model,
        scene,
        this.qLabels,
        (k) => this.knots.node(k)?.querySelector('text') ?? null,
        selected,
        { labels: options.labels, qLabels: options.qLabels ?? true, arrows: options.arrows },
        // Labels keep their places across moves, not across a refit or resize: so a figure drawn
        // at a size places them as any other drawing of it does (the CLI's export, a reload).
        this.labelVersion === scene.version ? this.labelScene : null,
      );
      this.labelVersion = scene.version;
    };
    const win = labelsLater && this.element.ownerDocument.defaultView;
    if (win) this.cancelLabels = later(win, place);
    else place();
    this.drawEdges(model, scene);
    this.drawn?.(model, false);
  }

  /**
   * Redraws a drag step: control points `from…from+count−1` (cyclic) changed, and the moved knot
   * with them. Only the drag overlays are redrawn (DragOverlay.step), and only the labels the
   * move carries follow it (followLabels): O(window) a frame, whatever n is. Every label is placed
   * afresh when the gesture ends (render).
   */
  update(model: Model, from: number, count: number): void {
    this.cancelLabels?.(); // the gesture's end places them
    // Control mode too: Q_k (and an end's copy of it) and the knots it carries are the window.
    this.model = model;
    this.overlay.step(model, from, count, this.options.arrows);
    this.crCurves?.follow(model, this.scene);
    const o = this.options;
    const wanted = { labels: o.labels, qLabels: o.qLabels ?? true, arrows: o.arrows };
    if (this.labelScene)
      this.labelScene = followLabels(
        model,
        this.scene,
        this.labelScene,
        this.selected,
        wanted,
        from,
        count,
        (i) => this.overlay.qLabel(i),
      );
    // Only the move's window can newly leave the view: O(MAX_MARKERS) a frame.
    this.drawEdges(model, this.scene);
    this.drawn?.(model, true);
  }

  /**
   * Fits the view to the content: at once (a redraw), or with `redraw` false at the next render
   * (call it before setting a new state, so that state is drawn once, fitted).
   */
  fitView(redraw = true): void {
    this.scene.invalidate();
    if (redraw && this.model) this.render(this.model, this.selected, this.options);
  }

  /**
   * Runs `fn` (an export) on the figure drawn fitted to its content, whatever the person's zoom,
   * so a saved figure shows the whole curve; then draws the person's view again.
   */
  fitted<T>(fn: (svg: SVGSVGElement) => T): T {
    const model = this.model;
    if (!model) return fn(this.element);
    const view = this.scene.snapshot();
    this.scene.fit(model);
    this.render(model, this.selected, this.options);
    try {
      return fn(this.element);
    } finally {
      this.scene.restore(view);
      this.render(model, this.selected, this.options);
    }
  }

  /**
   * Fits the view when none of the curve shows: after undo or redo, which may bring back a figure
   * that was loaded (a preset, a link) with other bounds. A move never goes this far.
   */
  fitIfAway(): void {
    if (this.model && this.scene.isAway(this.model)) this.fitView();
  }

  /** The edge markers of the move: made (their chunk fetched) the first time one is needed. */
  private drawEdges(model: Model, scene: Scene): void {
    if (this.edges) {
      this.edges.draw(model, scene);
      return;
    }
    if (edgeMarks(model, scene).length === 0) return;
    const m = edgeChunk.here;
    if (!m) {
      loadEdgeMarkers().then(
        () => this.model && this.drawEdges(this.model, this.scene),
        () => {}, // no markers; Fit view in the toolbar still brings the point back
      );
      return;
    }
    this.edges = new m.EdgeMarkers(this.box, this.strings, () => this.fitView());
    this.edges.size(scene.width, scene.height);
    this.edges.draw(model, scene);
  }

  /** Removes the figure and its drag layers (their listeners go with them). */
  destroy(): void {
    this.cancelLabels?.();
    this.zoom.cancel();
    for (const svg of [this.root, ...this.overlay.svgs]) svg.remove();
    this.edges?.destroy();
    this.model = null;
  }

  /**
   * A layer of the figure's own for a part to draw in (`ks-NAME`), above the curves and under
   * the ΔQ arrows, marks and knots; so a drag's knot stays on top of it.
   */
  addLayer(name: string): G {
    return this.root.insert<SVGGElement>('g', '.ks-dq-arrows').attr('class', `ks-${name}`);
  }

  /** Focuses knot k (after a redraw, so keyboard users keep their place), giving it a handle. */
  focusKnot(k: number): void {
    if (this.model?.mode === 'control') this.marks.node('after', k)?.focus({ preventScroll: true });
    else if (this.model) this.knots.pin(k)?.focus({ preventScroll: true });
  }

  /** A double click on the curve inserts a knot there: the nearest segment and parameter. */
  private onDoubleClick(event: MouseEvent): void {
    const model = this.model;
    if (!model || this.options.readonly || (event.target as Element).closest('.ks-knot')) return;
    const rect = this.element.getBoundingClientRect();
    const px = ((event.clientX - rect.left) * this.scene.width) / rect.width;
    const py = ((event.clientY - rect.top) * this.scene.height) / rect.height;
    // On a knot (a dense figure's have no handle to be the target): a drag's, not an insert.
    if (nearestKnot(model, this.scene, px, py) !== null) return;
    const hit = nearestOnCurve(model, this.scene, px, py);
    if (hit) this.handlers.insert(hit.segment, hit.t);
  }
}
