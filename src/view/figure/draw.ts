import type { Selection } from 'd3-selection';
import { curveBasisOpen, curveLinear } from 'd3-shape';
import { hasMove, type Model } from '../../model/model.ts';
import { segmentControlIndices } from '../../spline/index.ts';
import { setChanged } from '../changed.ts';
import {
  BAND_CORE,
  CLASSES,
  classNameOf,
  classOf,
  type EncodingClass,
  encodeMark,
} from '../encoding.ts';
import { crossAt, plusAt } from '../marks.ts';
import { setAttr } from './attr.ts';
import { controlWindow, isDense } from './dense.ts';
import { controlPath, wholePath } from './paths.ts';
import { PathWriter } from './pathWriter.ts';
import { chunks } from './pieces.ts';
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
 * pair also with the move (k, ΔP).
 *
 * A dense figure draws each as a `<g>` of pieces of CHUNK segments (`chunks`), so the browser
 * rasters a piece, not a 100,000-segment path, per tile, and a move rewrites and re-rasters only
 * the pieces that reach moveKnot's window: beyond it a move changes control points by under
 * 1e-18 |ΔP|, so there the after-curve is drawn with the before-curve's path data.
 */
export class Curves {
  /** What each path (or piece) was last drawn from, and its data. */
  private readonly keys = new Map<string, string>();
  private readonly paths = new Map<string, string>();
  private of: Float64Array | null = null;

  draw(model: Model, scene: Scene, layers: Layers): void {
    if (this.of !== model.controlBefore) {
      this.keys.clear();
      this.paths.clear();
    }
    this.of = model.controlBefore;
    const shown = model.k === null ? 'hidden' : null;
    const base = `${scene.version} ${model.curve}`;
    const moved = hasMove(model);
    const after = moved ? `${base} ${model.k} ${model.d[0]} ${model.d[1]}` : base;
    const dense = isDense(model);
    const inWindow = dense && moved ? new Set(controlWindow(model, model.k!)) : null;
    const draw = (layer: G, cls: string, spline: boolean) => {
      const isAfter = cls.endsWith('-after');
      const q = isAfter ? model.controlAfter : model.controlBefore;
      const el = this.element(layer, cls, dense);
      el.attr('visibility', isAfter ? shown : null);
      const twin = cls.replace('-after', '-before');
      if (!dense) {
        const key = isAfter ? after : base;
        if (this.keys.get(cls) === key) return;
        this.keys.set(cls, key);
        // With no move the after pair is the before pair (the same solve of the same knots).
        const d =
          (isAfter && !moved ? this.paths.get(twin) : undefined) ??
          wholePath(scene, q, model.curve, spline);
        this.paths.set(cls, d);
        el.attr('d', d);
        return;
      }
      const pieces = chunks(model.n + 1, model.curve, spline ? 3 : 1);
      const shape = spline ? curveBasisOpen : curveLinear;
      const nodes = el
        .selectAll<SVGPathElement, number[]>('path')
        .data(pieces)
        .join('path')
        .nodes();
      pieces.forEach((idx, c) => {
        const reaches = isAfter && inWindow !== null && idx.some((i) => inWindow.has(i));
        const key = isAfter && reaches ? after : base;
        const id = `${cls} ${c}`;
        if (this.keys.get(id) === key) return;
        this.keys.set(id, key);
        const d =
          (isAfter && !reaches ? this.paths.get(`${twin} ${c}`) : undefined) ??
          controlPath(scene, q, idx, shape);
        this.paths.set(id, d);
        nodes[c]!.setAttribute('d', d);
      });
    };
    draw(layers.curves, 'ks-curve-before', true);
    draw(layers.polygons, 'ks-polygon-before', false);
    draw(layers.curves, 'ks-curve-after', true);
    draw(layers.polygons, 'ks-polygon-after', false);
  }

  /** The curve's element: a path, or a dense figure's `<g>` of pieces (the same class and hook). */
  private element(layer: G, cls: string, dense: boolean) {
    const tag = dense ? 'g' : 'path';
    let el = layer.select<SVGElement>(`.${cls}:not(.ks-rest)`);
    if (el.node()?.localName !== tag) {
      const old = el.node();
      const made = layer
        .insert<SVGElement>(tag, () => old)
        .attr('class', old?.getAttribute('class') ?? cls)
        .attr('data-testid', old?.getAttribute('data-testid') ?? null);
      old?.remove();
      for (const key of [...this.keys.keys()]) if (key.startsWith(cls)) this.keys.delete(key);
      el = made;
    }
    return el;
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
 * The control points' marks: × before the move, + after (in |mᵢ|'s encoding class, encoding.ts). The hooked control
 * points (`hookedControls`: all of them up to DENSE knots) have a path each with their test hooks
 * `ctrl-before-i` / `ctrl-after-i`; a dense figure draws the marks outside moveKnot's window as
 * one path per kind and class (a mark within half a pixel of the previous one drawn once, see
 * HalfPixels).
 * There a move changes nothing (|mᵢ| < 1e-18), so that path is rewritten only when the curve,
 * the scales or k change.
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
      // Control mode: the + marks are the handles, always shown.
      const shown = model.k !== null || model.mode === 'control';
      const visibility = which === 'after' ? (shown ? 'visible' : 'hidden') : null;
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
        if (which === 'after') encodeMark(el, classOf(m?.[i] ?? 0));
      });
      const total = model.n + 1;
      // One bulk path per encoding class for the + marks (a few, whatever n), one for the ×.
      const kinds = which === 'after' ? CLASSES : [null];
      const bulks = g
        .selectAll<SVGPathElement, EncodingClass | null>('path.ks-ctrl-bulk')
        .data(hooked.length >= total ? [] : kinds)
        .join((enter) => {
          // Under the hooked marks, lowest class first.
          const made = enter.append('path');
          for (const n of made.nodes().reverse()) g.node()!.prepend(n);
          return made;
        })
        .attr('class', `ks-ctrl ks-ctrl-${which} ks-ctrl-bulk`)
        .each(function (c) {
          if (c) encodeMark(this, c);
        });
      if (bulks.empty()) {
        this.bulkKey[which] = '';
        continue;
      }
      if (visibility) bulks.attr('visibility', visibility);
      // The moved knot's window is hooked and left out (those marks move); any other hooked mark
      // is drawn here too, on the same place, so a focus change rewrites nothing here.
      const key = `${scene.version} ${model.k}`;
      if (key === this.bulkKey[which]) continue;
      this.bulkKey[which] = key;
      const skip = new Set(model.k === null ? [] : controlWindow(model, model.k));
      const writers = new Map<number, PathWriter>();
      const seen = new Map<number, HalfPixels>();
      const { sx, sy } = scene;
      for (let i = 0; i < total; i++) {
        if (skip.has(i)) continue;
        const c = which === 'after' ? classOf(m?.[i] ?? 0).index : 0;
        let w = writers.get(c);
        if (!w) {
          w = new PathWriter(c === 0 ? 24 * total : 256);
          writers.set(c, w);
          seen.set(c, new HalfPixels());
        }
        const [x, y] = [sx(q[2 * i]!), sy(q[2 * i + 1]!)];
        if (seen.get(c)!.again(x, y)) continue;
        if (which === 'before') {
          w.command(77, x - 4.5, y - 4.5);
          w.raw('l9,9m-9,0l9,-9');
        } else {
          w.command(77, x - 6, y);
          w.raw('h12m-6,-6v12');
        }
      }
      bulks.attr('d', (c) => writers.get(c?.index ?? 0)?.toString() ?? null);
    }
  }
}

/**
 * Under the after-curve, each segment that moved noticeably, drawn in its D_i's encoding class;
 * none while nothing moved (ΔP = 0: a knot selected or reset, D_i of a move not made).
 */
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
    // Found with the multipliers (at a render), drawn once the knot moves (a drag frame: O(rows)).
    const rows = hasMove(model) ? this.rows.rows : [];
    const count = model.n + 1;
    // Each band in its class's colour and width, fully opaque (what the legend's swatch shows),
    // and over all of them a core of paper as wide as the curve's casing, so the dashed
    // after-curve reads on the darkest class too: the class shows on either side of it.
    const group = (cls: string) =>
      layer
        .selectAll<SVGGElement, string>(`g.${cls}`)
        .data([cls])
        .join((enter) => enter.append('g').attr('class', cls));
    const fills = group('ks-band-fills');
    const cores = group('ks-band-cores');
    // One segment alone: curveBasisOpen on its four control points draws exactly P_i(t). Each
    // path once a draw, and written only where it changed (a drag frame moves the few near k).
    const paths = new Map(
      rows.map((r) => [
        r.i,
        controlPath(
          scene,
          model.controlAfter,
          segmentControlIndices(count, model.curve, r.i),
          curveBasisOpen,
        ),
      ]),
    );
    const d = (r: { i: number }) => paths.get(r.i)!;
    const bands = fills
      .selectAll<SVGPathElement, { i: number; d: number }>('path')
      .data(rows, (r) => r.i)
      .join('path');
    setChanged(bands, 'class', (r) => `ks-band ${classNameOf(classOf(r.d))}`);
    setChanged(bands, 'stroke', (r) => classOf(r.d).colour);
    setChanged(bands, 'stroke-width', (r) => String(classOf(r.d).band));
    setChanged(bands, 'data-value', (r) => String(r.d));
    setChanged(bands, 'd', d);
    const core = cores
      .selectAll<SVGPathElement, { i: number; d: number }>('path')
      .data(rows, (r) => r.i)
      .join('path');
    setChanged(core, 'class', () => 'ks-band-core');
    setChanged(core, 'stroke-width', () => String(BAND_CORE));
    setChanged(core, 'd', d);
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
  const lines = layer
    .selectAll<SVGLineElement, number>('line')
    .data(rows, (i) => i)
    .join((enter) =>
      enter.append('line').attr('class', 'ks-dq-arrow').attr('marker-end', `url(#${markerId})`),
    );
  // A drag frame writes only the ends that moved (the before end never does).
  setChanged(lines, 'x1', (i) => String(sx(b[2 * i]!)));
  setChanged(lines, 'y1', (i) => String(sy(b[2 * i + 1]!)));
  setChanged(lines, 'x2', (i) => String(sx(a[2 * i]!)));
  setChanged(lines, 'y2', (i) => String(sy(a[2 * i + 1]!)));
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
  const ghost = layer.select<SVGCircleElement>('.ks-ghost').node()!;
  setAttr(ghost, 'cx', x0);
  setAttr(ghost, 'cy', y0);
  const len = Math.hypot(x1 - x0, y1 - y0);
  const back = Math.min(len, 9) / Math.max(len, 1e-9); // stop short of the knot's dot
  const arrow = layer.select<SVGLineElement>('.ks-dp-arrow').node()!;
  setAttr(arrow, 'x1', x0);
  setAttr(arrow, 'y1', y0);
  setAttr(arrow, 'x2', x1 - (x1 - x0) * back);
  setAttr(arrow, 'y2', y1 - (y1 - y0) * back);
}
