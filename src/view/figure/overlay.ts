import { type Selection, select } from 'd3-selection';
import { curveBasisOpen, curveLinear } from 'd3-shape';
import type { Model } from '../../model/model.ts';
import { classNameOf, classOf, type EncodingClass, markStyle } from '../encoding.ts';
import { plusAt } from '../marks.ts';
import { setAttr } from './attr.ts';
import { isDense } from './dense.ts';
import {
  type Bands,
  buildGhost,
  drawArrows,
  drawGhost,
  type G,
  type Layers,
  type Marks,
} from './draw.ts';
import { dotAt, type Knots, placeAt } from './knots.ts';
import { controlPath, wholePath } from './paths.ts';
import { chunkRest, dragPieces, type Pieces } from './pieces.ts';
import type { Scene } from './scene.ts';

type Svg = Selection<SVGSVGElement, unknown, null, undefined>;

const NS = 'http://www.w3.org/2000/svg';

/**
 * The moved knot's test hooks. While it is lifted they are on its copy in the overlay, the one
 * drawn under the pointer (its box and data-x / data-y follow every frame); the figure's own knot
 * keeps the focus and gets them back when the window is lowered.
 */
const HOOKS = ['data-testid', 'data-x', 'data-y'];

/**
 * What the figure shares with its overlay: its svg, layers (and the Q labels' layer), scales,
 * bands, knots, marks and arrowhead.
 */
export interface OverlayParts {
  root: Svg;
  layers: Layers;
  qLabels: G;
  scene: Scene;
  bands: Bands;
  knots: Knots;
  marks: Marks;
  markerId: string;
}

/**
 * The drag's own layers. A drag changes only moveKnot's window of control points, so only the
 * segments, marks and knots near it. Those are drawn, every frame, in two small composited SVGs
 * over and under the figure, which itself then stays untouched: the browser repaints a few dozen
 * elements, not every knot and mark (see `npm run bench:profile`). The bands go under the figure,
 * the rest over it.
 */
export class DragOverlay {
  /** The underlay and overlay svgs (the figure sizes them with itself). */
  readonly svgs: [Svg, Svg];
  private readonly over: Record<
    'bands' | 'polygon' | 'curve' | 'arrows' | 'marks' | 'ghost' | 'labels' | 'knots',
    G
  >;
  /** The Q labels of the window's control points, moved into the overlay while it is lifted. */
  private readonly qLifted = new Map<number, SVGTextElement>();
  /** A dense figure's after-curve and polygon pieces hidden while lifted (their rest is drawn). */
  private hiddenPieces: Element[] = [];
  /** The figure's after-curve and polygon without the window (shown while lifted). */
  private readonly rest: Record<'curve' | 'polygon', SVGPathElement>;
  /**
   * The figure's moved knots and their copies while the copies hold their hooks (see HOOKS): the
   * moved knot, or in control mode the knots the control point carries (P_{k−1}, P_k, P_{k+1}).
   */
  private hooked: { knot: Element; copy: SVGGElement; j: number }[] = [];
  /** The drag window drawn in the overlays, or null when the figure shows the whole model. */
  private lifted: {
    from: number;
    count: number;
    window: number[];
    pieces: Pieces;
    /** The window's control points drawn in the overlay, by encoding class (the handle left out). */
    byClass: number[][];
  } | null = null;

  /** Adds the two svgs around the figure's own (already in `container`) and the rest paths to its layers. */
  constructor(
    container: HTMLElement,
    private readonly parts: OverlayParts,
  ) {
    const layerSvg = (cls: string) =>
      (cls === 'ks-figure-underlay'
        ? select(container).insert('svg', '.ks-figure')
        : select(container).append('svg')
      )
        .attr('class', cls)
        .attr('aria-hidden', 'true')
        .attr('visibility', 'hidden');
    const underlay = layerSvg('ks-figure-underlay');
    const overlay = layerSvg('ks-figure-overlay');
    this.svgs = [underlay, overlay];
    const overLayer = (name: string) => overlay.append('g').attr('class', `ks-${name}`);
    this.over = {
      bands: underlay.append('g').attr('class', 'ks-bands'),
      polygon: overLayer('polygons'),
      curve: overLayer('curves'),
      arrows: overLayer('dq-arrows'),
      marks: overLayer('marks'),
      ghost: overLayer('ghost-layer'),
      labels: overLayer('q-labels'),
      knots: overLayer('knots'),
    };
    this.over.polygon.append('path').attr('class', 'ks-polygon ks-polygon-after');
    this.over.curve.append('path').attr('class', 'ks-curve ks-curve-after');
    buildGhost(this.over.ghost, parts.markerId);
    const restPath = (layer: G, cls: string) =>
      layer.append('path').attr('class', `${cls} ks-rest`).attr('visibility', 'hidden').node()!;
    this.rest = {
      polygon: restPath(parts.layers.polygons, 'ks-polygon ks-polygon-after'),
      curve: restPath(parts.layers.curves, 'ks-curve ks-curve-after'),
    };
  }

  /**
   * Redraws a drag step: control points `from…from+count−1` (cyclic) changed, and knot k moved.
   * The first step of a window lifts it into the overlays; each step then redraws only them.
   * The moved knot's test hooks (data-x, data-y) follow; the control points' are written when the
   * gesture ends (render), which keeps a frame's work to what the person sees.
   */
  step(model: Model, from: number, count: number, arrows: boolean): void {
    if (model.k === null) return;
    const { scene, knots } = this.parts;
    const l = this.lifted;
    const lifted = l && l.from === from && l.count === count ? l : this.lift(model, from, count);
    const q = model.controlAfter;
    const piece = (p: number[] | 'closed', spline: boolean) =>
      p === 'closed'
        ? wholePath(scene, q, 'closed', spline)
        : controlPath(scene, q, p, spline ? curveBasisOpen : curveLinear);
    setAttr(
      this.over.curve.select<SVGPathElement>('path').node()!,
      'd',
      piece(lifted.pieces.localCurve, true),
    );
    setAttr(
      this.over.polygon.select<SVGPathElement>('path').node()!,
      'd',
      piece(lifted.pieces.localPolygon, false),
    );
    // One path per encoding class (a few elements to restyle, lay out and paint, not one per
    // control point); far from k a class's marks move by far less than the 0.01 px they are
    // written with, so its path data is unchanged and not written.
    const marks = this.over.marks.node()!.children;
    lifted.byClass.forEach((idx, c) => {
      let d = '';
      for (const i of idx) d += plusAt(scene.sx(q[2 * i]!), scene.sy(q[2 * i + 1]!));
      setAttr(marks[c]!, 'd', d);
    });
    this.parts.bands.draw(model, scene, this.over.bands);
    drawArrows(model, scene, this.over.arrows, this.parts.markerId, arrows, lifted.window);
    drawGhost(model, scene, this.over.ghost);
    if (model.mode === 'control') {
      // The handle keeps the focus in the figure (a hidden element would lose it): it moves there.
      const k = model.k;
      const mark = this.parts.marks.node('after', k);
      if (mark) setAttr(mark, 'd', plusAt(scene.sx(q[2 * k]!), scene.sy(q[2 * k + 1]!)));
    }
    const a = model.knotsAfter;
    if (!this.hooked.length) {
      // Not lifted with hooks (no copy held them): the figure's own knot keeps them current.
      const el = knots.node(model.k);
      const j = model.k - model.first;
      el?.setAttribute('data-x', String(a[2 * j]));
      el?.setAttribute('data-y', String(a[2 * j + 1]));
    }
    for (const { copy, j } of this.hooked) {
      const [x, y] = [a[2 * j]!, a[2 * j + 1]!];
      placeAt(copy, scene.sx(x), scene.sy(y));
      copy.setAttribute('data-x', String(x));
      copy.setAttribute('data-y', String(y));
    }
  }

  /** Control point i's label while it is lifted into the overlay (its mark moves), else null. */
  qLabel(i: number): SVGTextElement | null {
    return this.qLifted.get(i) ?? null;
  }

  /**
   * Starts drawing a drag window in the overlays: the figure's after-curve and polygon become
   * their static rest (segments that the window does not touch), and what the window changes
   * (its marks, bands, arrows, the ghost, the moved knot and its neighbours) moves to the overlays.
   */
  private lift(model: Model, from: number, count: number): NonNullable<DragOverlay['lifted']> {
    this.lower(); // another window of the same gesture: start from the figure as drawn
    const { root, layers, scene, knots, marks } = this.parts;
    const total = model.n + 1;
    const dense = isDense(model);
    const pieces = dragPieces(total, model.curve, from, count, !dense);
    const window = Array.from({ length: count }, (_, c) => (from + c) % total);
    const q = model.controlAfter;
    const rests = { curve: pieces.restCurve, polygon: pieces.restPolygon };
    for (const [which, hook, reach] of [
      ['curve', '.ks-curve-after', 3],
      ['polygon', '.ks-polygon-after', 1],
    ] as const) {
      const drawn = root.select<SVGElement>(`${hook}:not(.ks-rest)`);
      if (dense) {
        // Only the chunks the window reaches are hidden, and only their rest drawn: O(CHUNK).
        const { touched, rest } = chunkRest(total, model.curve, reach, from, count);
        const children = drawn.node()!.children;
        for (const c of touched) {
          const el = children[c];
          if (!el) continue;
          el.setAttribute('visibility', 'hidden');
          this.hiddenPieces.push(el);
        }
        rests[which] = rest;
      } else drawn.attr('visibility', 'hidden');
      const shape = which === 'curve' ? curveBasisOpen : curveLinear;
      this.rest[which].setAttribute(
        'd',
        rests[which].map((r) => controlPath(scene, q, r, shape)).join(''),
      );
      this.rest[which].setAttribute('visibility', 'visible');
    }
    const inWindow = new Set(window);
    // Control mode: the dragged handle stays in the figure (it has the focus), its copy hidden.
    const handle = model.mode === 'control' ? model.k : null;
    for (const i of window)
      if (i !== handle) marks.node('after', i)?.setAttribute('visibility', 'hidden');
    layers.arrows
      .selectAll<SVGLineElement, number>('line')
      .attr('visibility', (i) => (inWindow.has(i) ? 'hidden' : null));
    layers.bands.attr('visibility', 'hidden');
    layers.ghost.attr('visibility', 'hidden');
    // The overlay's marks: the window's + marks, one path per encoding class (|mᵢ| is fixed for
    // the gesture). Control mode's handle stays in the figure.
    const m = model.exact?.m;
    const groups = new Map<EncodingClass, number[]>();
    for (const i of window) {
      if (i === handle) continue;
      const c = classOf(m?.[i] ?? 0);
      const g = groups.get(c);
      if (g) g.push(i);
      else groups.set(c, [i]);
    }
    const classes = [...groups.keys()];
    this.over.marks
      .selectAll<SVGPathElement, EncodingClass>('path')
      .data(classes)
      .join('path')
      .each(function (c) {
        // One write per attribute (encodeMark toggles every class's name).
        this.setAttribute('class', `ks-ctrl ks-ctrl-after ${classNameOf(c)}`);
        this.setAttribute('data-marks', String(groups.get(c)!.length));
        for (const [k, v] of Object.entries(markStyle(c))) this.setAttribute(k, String(v));
      });
    const byClass = classes.map((c) => groups.get(c)!);
    // The knots the local curve passes, copied so it stays under them; the moved one follows the drag.
    const copies = this.over.knots.node()!;
    copies.replaceChildren();
    const count0 = model.knotsAfter.length / 2;
    // The local curve reaches three control points past the window on each side; so do the copies
    // (each knot once, also when the window wraps around a whole closed curve).
    const copied = new Set<number>();
    let dots = '';
    // The knots that move: the dragged one, or those the dragged control point carries.
    const carried = new Set(
      model.mode === 'control' && model.control ? model.control.moved : [model.k! - model.first],
    );
    for (let i = from - 3; i <= from + count + 2; i++) {
      const j =
        model.curve === 'closed'
          ? (((i - model.first) % count0) + count0) % count0
          : i - model.first;
      if (j < 0 || j >= count0 || copied.has(j)) continue;
      copied.add(j);
      const g = knots.node(j + model.first);
      if (!g) {
        // A dense figure's knot without a handle is a dot of the figure's dots path, and is
        // copied as one: a dot of the overlay's (as drawn there, no halo of its own).
        const x = model.knotsAfter[2 * j]!;
        const y = model.knotsAfter[2 * j + 1]!;
        dots += dotAt(scene.sx(x), scene.sy(y));
        continue;
      }
      const copy = g.cloneNode(true) as SVGGElement;
      const moved = carried.has(j);
      for (const a of [...copy.attributes])
        if (a.name !== 'class' && !(moved && HOOKS.includes(a.name))) copy.removeAttribute(a.name);
      if (moved) {
        // The hooks go with the drawn knot; its hit circle stays, so its box is the knot's box.
        for (const a of HOOKS) g.removeAttribute(a);
        this.hooked.push({ knot: g, copy, j });
        g.classList.add('ks-lifted');
        if (g.matches(':focus-visible')) copy.classList.add('ks-focus');
      } else copy.querySelector('.ks-knot-hit')?.remove();
      copies.append(copy);
    }
    if (dots) {
      const path = copies.ownerDocument.createElementNS(NS, 'path');
      path.setAttribute('class', 'ks-knot-dots');
      path.setAttribute('d', dots);
      copies.prepend(path);
    }
    // The window's Q labels follow their + marks (followLabels): in the overlay, so the figure
    // itself is not repainted on a frame.
    for (const t of [...this.parts.qLabels.node()!.children] as SVGTextElement[]) {
      const i = (select(t).datum() as { index?: number } | undefined)?.index;
      if (i === undefined || !inWindow.has(i)) continue;
      this.qLifted.set(i, t);
      this.over.labels.node()!.append(t);
    }
    for (const svg of this.svgs) svg.attr('visibility', 'visible');
    this.lifted = { from, count, window, pieces, byClass };
    return this.lifted;
  }

  /** Ends a lift (render draws the whole model again in the figure); nothing when none is lifted. */
  lower(): void {
    const lifted = this.lifted;
    if (!lifted) return;
    this.lifted = null;
    const { layers } = this.parts;
    for (const { knot, copy } of this.hooked)
      for (const a of HOOKS) knot.setAttribute(a, copy.getAttribute(a) ?? '');
    this.hooked = [];
    for (const i of lifted.window)
      this.parts.marks.node('after', i)?.setAttribute('visibility', 'visible');
    const home = this.parts.qLabels.node()!;
    for (const t of this.qLifted.values()) home.append(t);
    this.qLifted.clear();
    for (const el of this.hiddenPieces) el.removeAttribute('visibility');
    this.hiddenPieces = [];
    for (const svg of this.svgs) svg.attr('visibility', 'hidden');
    // Empty the overlays too: a child with visibility="visible" (the ghost, a selected knot's
    // ring) would still show inside a hidden <svg>.
    for (const layer of [this.over.bands, this.over.arrows, this.over.marks, this.over.knots])
      layer.selectAll('*').remove();
    this.over.ghost.attr('visibility', 'hidden');
    for (const layer of [this.over.curve, this.over.polygon]) layer.select('path').attr('d', null);
    for (const el of [this.rest.curve, this.rest.polygon]) el.setAttribute('visibility', 'hidden');
    layers.bands.attr('visibility', null);
    layers.arrows.selectAll('line').attr('visibility', null);
    layers.knots.selectAll('.ks-lifted').classed('ks-lifted', false);
  }
}
