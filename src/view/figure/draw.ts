import type { Selection } from 'd3-selection';
import { curveBasisOpen } from 'd3-shape';
import { hasMove, type Model } from '../../model/model.ts';
import { segmentControlIndices } from '../../spline/index.ts';
import { influenceColour } from '../influence.ts';
import { crossAt, plusAt } from '../marks.ts';
import { setChanged } from '../plots/plotFrame.ts';
import { controlPath, wholePath } from './paths.ts';
import { PathWriter } from './pathWriter.ts';
import type { Scene } from './scene.ts';

/** One `<g>` layer of the figure or of its drag overlays. */
export type G = Selection<SVGGElement, unknown, null, undefined>;

/** The figure's layers, bottom to top. */
export type Layers = Record<
  'bands' | 'polygons' | 'curves' | 'arrows' | 'marks' | 'ghost' | 'knots',
  G
>;

/**
 * The two curves and control polygons (the after pair hidden with no move). A path is rewritten
 * only when what it is drawn from changed: the before pair with the curve or the scales, the after
 * pair also with the move (k, ΔP); a key press on a 100,000-knot curve rewrites two paths, not four.
 */
export class Curves {
  /** What each path was last drawn from, and its data. */
  private readonly keys = new Map<string, string>();
  private readonly paths = new Map<string, string>();
  private of: Float64Array | null = null;

  draw(model: Model, scene: Scene, layers: Layers): void {
    if (this.of !== model.controlBefore) this.keys.clear();
    this.of = model.controlBefore;
    const shown = model.k === null ? 'hidden' : null;
    const base = `${scene.version} ${model.curve}`;
    const moved = hasMove(model);
    // With no move the after pair is the before pair (the same solve of the same knots): the same path.
    const after = moved ? `${base} ${model.k} ${model.d[0]} ${model.d[1]}` : base;
    const draw = (
      layer: G,
      cls: string,
      q: Float64Array,
      spline: boolean,
      key: string,
      vis?: string | null,
    ) => {
      const path = layer.select(`.${cls}:not(.ks-rest)`);
      path.attr('visibility', vis === undefined ? null : vis);
      if (this.keys.get(cls) === key) return;
      this.keys.set(cls, key);
      const same =
        !moved && cls.endsWith('-after')
          ? this.paths.get(cls.replace('-after', '-before'))
          : undefined;
      const d = same ?? wholePath(scene, q, model.curve, spline);
      this.paths.set(cls, d);
      path.attr('d', d);
    };
    draw(layers.curves, 'ks-curve-before', model.controlBefore, true, base);
    draw(layers.polygons, 'ks-polygon-before', model.controlBefore, false, base);
    draw(layers.curves, 'ks-curve-after', model.controlAfter, true, after, shown);
    draw(layers.polygons, 'ks-polygon-after', model.controlAfter, false, after, shown);
  }
}

/**
 * Whether a mark at (x, y) px would land within half a pixel of the one drawn just before it: on a
 * dense figure neighbours are often hundredths of a pixel apart, and a mark drawn on itself looks
 * the same as one. Keeps the paths a dense figure rasterizes to what a screen can show.
 */
export class HalfPixels {
  private last = Number.NaN;

  again(x: number, y: number): boolean {
    const key = Math.round(2 * x) * 1e7 + Math.round(2 * y);
    if (key === this.last) return true;
    this.last = key;
    return false;
  }
}

/**
 * The control points' marks: × before the move, + after (coloured by |mᵢ|). The hooked control
 * points (`hookedControls`: all of them up to DENSE knots) have a path each with their test hooks
 * `ctrl-before-i` / `ctrl-after-i`; a dense figure draws the others as one path per kind (a mark
 * within half a pixel of the previous one drawn once, see HalfPixels). Those
 * lie outside moveKnot's window, where a move changes nothing (|mᵢ| < 1e-18), so that path is
 * rewritten only when the curve, the scales, k or the hooked set change.
 */
export class Marks {
  private readonly hooked = {
    before: new Map<number, SVGPathElement>(),
    after: new Map<number, SVGPathElement>(),
  };
  private readonly bulkKey = { before: '', after: '' };
  private bulkOf: Float64Array | null = null;

  constructor(private readonly layer: G) {
    for (const which of ['before', 'after'] as const)
      layer.append('g').attr('class', `ks-marks-${which}`);
  }

  /** Control point i's mark (`which`), if it has one of its own now. */
  node(which: 'before' | 'after', i: number): SVGPathElement | undefined {
    return this.hooked[which].get(i);
  }

  draw(model: Model, scene: Scene, hooked: number[]): void {
    if (this.bulkOf !== model.controlBefore) this.bulkKey.before = this.bulkKey.after = '';
    this.bulkOf = model.controlBefore;
    for (const which of ['before', 'after'] as const) {
      const q = which === 'before' ? model.controlBefore : model.controlAfter;
      const g = this.layer.select<SVGGElement>(`.ks-marks-${which}`);
      const m = model.exact?.m;
      const at = which === 'before' ? crossAt : plusAt;
      const visibility = which === 'after' ? (model.k === null ? 'hidden' : 'visible') : null;
      const marks = g
        .selectAll<SVGPathElement, number>('path.ks-ctrl-hook')
        .data(hooked, (i) => i)
        .join((enter) =>
          enter.append('path').attr('class', `ks-ctrl ks-ctrl-${which} ks-ctrl-hook`),
        );
      const map = this.hooked[which];
      map.clear();
      marks.each((i, c, nodes) => {
        const el = nodes[c]!;
        map.set(i, el);
        el.setAttribute('data-testid', `ctrl-${which}-${i}`);
        el.setAttribute('data-x', String(q[2 * i]));
        el.setAttribute('data-y', String(q[2 * i + 1]));
        el.setAttribute('d', at(scene.sx(q[2 * i]!), scene.sy(q[2 * i + 1]!)));
        if (visibility) el.setAttribute('visibility', visibility);
        if (which === 'after' && m) el.setAttribute('stroke', influenceColour(m[i]!));
      });
      const total = model.n + 1;
      let bulk = g.select<SVGPathElement>('.ks-ctrl-bulk');
      if (hooked.length >= total) {
        bulk.remove();
        this.bulkKey[which] = '';
        continue;
      }
      if (bulk.empty())
        bulk = g
          .insert('path', ':first-child')
          .attr('class', `ks-ctrl ks-ctrl-${which} ks-ctrl-bulk`);
      if (visibility) bulk.attr('visibility', visibility);
      const key = `${scene.version} ${which === 'after' ? model.k : ''} ${hooked.join(',')}`;
      if (key === this.bulkKey[which]) continue;
      this.bulkKey[which] = key;
      const skip = new Set(hooked);
      const w = new PathWriter(24 * total);
      const { sx, sy } = scene;
      const seen = new HalfPixels();
      for (let i = 0; i < total; i++) {
        if (skip.has(i)) continue;
        const [x, y] = [sx(q[2 * i]!), sy(q[2 * i + 1]!)];
        if (seen.again(x, y)) continue;
        if (which === 'before') {
          w.command(77, x - 4.5, y - 4.5);
          w.raw('l9,9m-9,0l9,-9');
        } else {
          w.command(77, x - 6, y);
          w.raw('h12m-6,-6v12');
        }
      }
      bulk.attr('d', w.toString());
      if (which === 'after') bulk.attr('stroke', influenceColour(0));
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
