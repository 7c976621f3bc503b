import type { Selection } from 'd3-selection';
import { curveBasisOpen } from 'd3-shape';
import { hasMove, type Model } from '../../model/model.ts';
import { segmentControlIndices } from '../../spline/index.ts';
import { influenceColour } from '../influence.ts';
import { crossAt, plusAt } from '../marks.ts';
import { setChanged } from '../plots/plotFrame.ts';
import { controlPath, wholePath } from './paths.ts';
import type { Scene } from './scene.ts';

/** One `<g>` layer of the figure or of its drag overlays. */
export type G = Selection<SVGGElement, unknown, null, undefined>;

/** The figure's layers, bottom to top. */
export type Layers = Record<
  'bands' | 'polygons' | 'curves' | 'arrows' | 'marks' | 'ghost' | 'knots',
  G
>;

const NS = 'http://www.w3.org/2000/svg';

/** The two curves and control polygons (the after pair hidden with no move). */
export function drawCurves(model: Model, scene: Scene, layers: Layers): void {
  const shown = model.k === null ? 'hidden' : null;
  const draw = (layer: G, cls: string, q: Float64Array, spline: boolean, vis?: string | null) =>
    layer
      .select(`.${cls}:not(.ks-rest)`)
      .attr('d', wholePath(scene, q, model.curve, spline))
      .attr('visibility', vis === undefined ? null : vis);
  draw(layers.curves, 'ks-curve-before', model.controlBefore, true);
  draw(layers.polygons, 'ks-polygon-before', model.controlBefore, false);
  draw(layers.curves, 'ks-curve-after', model.controlAfter, true, shown);
  draw(layers.polygons, 'ks-polygon-after', model.controlAfter, false, shown);
}

/** The figure's + marks (test hooks `ctrl-after-i`), index i = control point i. */
export function afterMarks(layers: Layers): HTMLCollection {
  return layers.marks.select<SVGGElement>('.ks-marks-after').node()!.children;
}

/** × (before) or + (after) marks for control points from…from+count−1, with their test hooks. */
export function drawMarks(
  model: Model,
  scene: Scene,
  layer: G,
  which: 'before' | 'after',
  from: number,
  count: number,
): void {
  const q = which === 'before' ? model.controlBefore : model.controlAfter;
  let group = layer.select<SVGGElement>(`.ks-marks-${which}`);
  if (group.empty()) group = layer.append('g').attr('class', `ks-marks-${which}`);
  const g = group.node()!;
  const nodes = g.children;
  const total = model.n + 1;
  while (nodes.length > total) nodes[nodes.length - 1]!.remove();
  // Created in the figure's own document (an iframe's, or the CLI's happy-dom window), not the global one.
  while (nodes.length < total) {
    const p = g.ownerDocument.createElementNS(NS, 'path');
    p.setAttribute('class', `ks-ctrl ks-ctrl-${which}`);
    g.append(p);
  }
  const m = model.exact?.m;
  const at = which === 'before' ? crossAt : plusAt;
  for (let i = from; i < from + count; i++) {
    const el = nodes[i] as SVGPathElement;
    el.setAttribute('data-testid', `ctrl-${which}-${i}`);
    el.setAttribute('data-x', String(q[2 * i]));
    el.setAttribute('data-y', String(q[2 * i + 1]));
    el.setAttribute('d', at(scene.sx(q[2 * i]!), scene.sy(q[2 * i + 1]!)));
    if (which === 'after') {
      el.setAttribute('visibility', model.k === null ? 'hidden' : 'visible');
      if (m) el.setAttribute('stroke', influenceColour(m[i]!));
    }
  }
}

/** Under the after-curve, each segment that moved noticeably, coloured by its D_i. */
export class Bands {
  /** The segments that move noticeably depend on k alone: found once per move, not per frame. */
  private rows: { of: Float64Array | undefined; rows: { i: number; d: number }[] } = {
    of: undefined,
    rows: [],
  };

  /** Draws the bands of the model's move into `layer` (the figure's, or the drag's underlay). */
  draw(model: Model, scene: Scene, layer: G): void {
    const D = model.k !== null ? model.exact?.D : undefined;
    if (this.rows.of !== D) {
      const rows: { i: number; d: number }[] = [];
      if (D)
        for (let j = 0; j < D.length; j++)
          if (D[j]! > 2e-3) rows.push({ i: j + model.first, d: D[j]! });
      this.rows = { of: D, rows };
    }
    const count = model.n + 1;
    const bands = layer
      .selectAll<SVGPathElement, { i: number; d: number }>('path')
      .data(this.rows.rows, (r) => r.i)
      .join('path');
    setChanged(bands, 'class', () => 'ks-band');
    setChanged(bands, 'stroke', (r) => influenceColour(r.d));
    // One segment alone: curveBasisOpen on its four control points draws exactly P_i(t).
    bands.attr('d', (r) =>
      controlPath(
        scene,
        model.controlAfter,
        segmentControlIndices(count, model.curve, r.i),
        curveBasisOpen,
      ),
    );
  }
}

/** Optional ΔQ arrows (`show`) from each control point's old to its new place (only those longer than 1 px). */
export function drawArrows(
  model: Model,
  scene: Scene,
  layer: G,
  markerId: string,
  show: boolean,
  only?: number[],
): void {
  const { sx, sy } = scene;
  const rows: number[] = [];
  if (show && model.k !== null) {
    for (const i of only ?? Array.from({ length: model.n + 1 }, (_, i) => i)) {
      const dx = sx(model.controlAfter[2 * i]!) - sx(model.controlBefore[2 * i]!);
      const dy = sy(model.controlAfter[2 * i + 1]!) - sy(model.controlBefore[2 * i + 1]!);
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
    .attr('marker-end', `url(#${markerId})`)
    .attr('x1', (i) => sx(b[2 * i]!))
    .attr('y1', (i) => sy(b[2 * i + 1]!))
    .attr('x2', (i) => sx(a[2 * i]!))
    .attr('y2', (i) => sy(a[2 * i + 1]!));
}

/** Adds the ghost's two elements (the ΔP arrow, then the circle) to an empty ghost layer. */
export function buildGhost(layer: G, markerId: string): void {
  layer.append('line').attr('class', 'ks-dp-arrow').attr('marker-end', `url(#${markerId})`);
  layer.append('circle').attr('class', 'ks-ghost').attr('r', 6);
}

/** The moved knot's original place (a ghost) and the ΔP arrow to where it is now. */
export function drawGhost(model: Model, scene: Scene, layer: G): void {
  const show = hasMove(model);
  const visibility = show ? 'visible' : 'hidden';
  if (layer.attr('visibility') !== visibility) layer.attr('visibility', visibility);
  if (!show || model.k === null) return;
  const j = model.k - model.first;
  const x0 = scene.sx(model.knotsBefore[2 * j]!);
  const y0 = scene.sy(model.knotsBefore[2 * j + 1]!);
  const x1 = scene.sx(model.knotsAfter[2 * j]!);
  const y1 = scene.sy(model.knotsAfter[2 * j + 1]!);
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
