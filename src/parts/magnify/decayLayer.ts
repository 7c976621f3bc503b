import { format } from 'd3-format';
import { type Selection, select } from 'd3-selection';
import { curveBasisOpen, curveLinear } from 'd3-shape';
import type { TeachMessages } from '../../i18n/index.ts';
import { type DecayLabel, decayLabels } from '../../model/decayLabels.ts';
import { magnify } from '../../model/magnify.ts';
import type { Model } from '../../model/model.ts';
import { evaluate } from '../../spline/index.ts';
import { CLASSES, classNameOf, classOf, markStyle } from '../../view/encoding.ts';
import type { LabelScene } from '../../view/figure/labelLayer.ts';
import {
  boxAt,
  candidateCentre,
  type LabelRequest,
  type Obstacle,
  type Placement,
  placeLabels,
  pointObstacle,
  textSize,
} from '../../view/figure/labels.ts';
import { controlPath, wholePath } from '../../view/figure/paths.ts';
import { dragPieces } from '../../view/figure/pieces.ts';
import type { Scene } from '../../view/figure/scene.ts';
import { plusAt } from '../../view/marks.ts';

/** What the layer reads of the figure: its svg, its scales and the P/Q label pass's boxes. */
export interface DecayFigure {
  readonly element: SVGSVGElement;
  readonly scene: Scene;
  readonly labelScene: LabelScene | null;
}

/**
 * Control points each side of k redrawn magnified on a drag frame. Beyond them the change is
 * below (2 − √3)^24 ≈ 1.9·10⁻¹⁴ of ΔP, ×100 still far below a pixel: the rest is drawn at render.
 */
export const MAGNIFY_WINDOW = 24;
/** Font size (px) of a segment's label (`.ks-seg-label`). */
export const SEG_SIZE = 10;

/** Dᵢ / D_max as a percentage with two significant figures: 100, 14, 3.7, 1, 0.27. */
export const percentText = format('.2~r');

const round = (v: number) => Math.round(v * 100) / 100;

/** A label to place: one segment's request, its text and its Dᵢ. */
export type SegmentRequest = LabelRequest & { text: string; label: DecayLabel };

/**
 * The requests and obstacles of the segment labels (pure): each label anchored at its
 * segment's middle (t = ½) on the curve drawn (`q`; a magnified segment out of the figure: on
 * the true after-curve `fallback` instead), kept off everything the P/Q pass kept off and off
 * the labels that pass placed, and off `extra` (the magnified marks and curve).
 */
export function segmentRequests(
  model: Model,
  scene: Scene,
  q: Float64Array,
  labelScene: LabelScene | null,
  percent: (value: string) => string,
  extra: Obstacle[] = [],
  fallback: Float64Array = q,
): { labels: SegmentRequest[]; obstacles: Obstacle[] } {
  const items = decayLabels(model);
  const inside = (x: number, y: number) =>
    x >= 0 && y >= 0 && x <= scene.width && y <= scene.height;
  const labels = items.map((label, rank): SegmentRequest => {
    let p = evaluate(q, model.curve, label.segment, 0.5);
    if (!inside(scene.sx(p.x), scene.sy(p.y)))
      p = evaluate(fallback, model.curve, label.segment, 0.5);
    const text = percent(percentText(100 * label.ratio));
    return {
      x: scene.sx(p.x),
      y: scene.sy(p.y),
      ...textSize(text, SEG_SIZE),
      clear: 3,
      priority: 100 - rank,
      text,
      label,
    };
  });
  const obstacles: Obstacle[] = [...(labelScene?.obstacles ?? []), ...extra];
  if (labelScene)
    labelScene.labels.forEach((l, j) => {
      const p = labelScene.placed[j];
      if (p?.shown) obstacles.push({ ...boxAt(l, p.cx, p.cy), hard: true });
      // The moved knot's label keeps its offset through a drag and is placed afresh when the
      // gesture ends: its nearest places stay free, so a segment label need not jump away then.
      if (l.kind === 'P' && l.index === model.k)
        for (let c = 0; c < 8; c++)
          obstacles.push({ ...boxAt(l, ...candidateCentre(l, c)), hard: true });
    });
  return { labels, obstacles };
}

/**
 * The decay drawn in the figure itself (issue 12 §3): each segment near the moved knot labelled
 * with its Dᵢ as a percentage of the move's largest, and, magnified ×M, the after-curve, its
 * polygon and the other control points' + marks at before + M·(after − before), in a layer of
 * its own; the figure's true after-curve and marks keep their hooks and data, hidden by a class
 * on the figure's box (magnify.css), its knots stay true (the dragged one under the pointer).
 */
export class DecayLayer {
  private readonly box: HTMLElement | null;
  private readonly mag: Selection<SVGGElement, unknown, null, undefined>;
  private readonly segs: Selection<SVGGElement, unknown, null, undefined>;
  private factor = 1;
  private model: Model | null = null;
  /** The magnified control points, and what they were computed from (a new move: afresh). */
  private points: Float64Array | null = null;
  private pointsOf: { before: Float64Array; k: number; factor: number } | null = null;
  /** The last placement's candidate of each segment, so labels keep their places in a drag. */
  private prefer = new Map<number, number>();
  /**
   * The scales (Scene.version) `prefer` was placed with: as the figure's own labels, the segment
   * labels keep their places across moves, not across a refit, zoom or resize, so a figure drawn
   * at a size (an export's fitted view) places them as any other drawing of it does.
   */
  private preferVersion = -1;
  /** Control mode's dragged handle, kept visible while the other + marks are magnified. */
  private kept: SVGElement | null = null;

  constructor(
    private readonly figure: DecayFigure,
    private readonly strings: TeachMessages['decay'],
  ) {
    const svg = figure.element;
    this.box = svg.parentElement;
    /** A group of its own in the figure's svg, before its layer `before` (on top without one). */
    const group = (cls: string, before: string) => {
      const g = svg.ownerDocument.createElementNS('http://www.w3.org/2000/svg', 'g');
      g.setAttribute('class', cls);
      svg.insertBefore(g, svg.querySelector(`:scope > ${before}`));
      return select(g);
    };
    // Under the figure's marks and knots (which stay on top and take the pointer); the labels
    // under the knots but over the curves and marks.
    this.mag = group('ks-mag', '.ks-marks').attr('aria-hidden', 'true');
    for (const cls of ['ks-mag-rest', 'ks-mag-curve', 'ks-mag-polygon'])
      this.mag.append('path').attr('class', cls);
    this.mag.append('g').attr('class', 'ks-mag-marks');
    this.mag
      .append('text')
      .attr('class', 'ks-mag-badge')
      .attr('data-testid', 'magnify-badge')
      .attr('x', 10)
      .attr('y', 20);
    this.segs = group('ks-seg-labels', '.ks-knots');
  }

  /** Draws the change ×M from now on (and at once, on the last model drawn). */
  setFactor(factor: number): void {
    this.factor = factor;
    if (this.model) this.draw(this.model, false);
  }

  /** After each render of the figure (step false) and drag frame (step true). */
  draw(model: Model, step: boolean): void {
    this.model = model;
    const on = this.factor !== 1 && model.k !== null;
    this.box?.classList.toggle('ks-magnified', on);
    // ×1 draws nothing of its own: hidden, so an export (which drops what is hidden) has no
    // empty paths of it.
    this.mag.attr('visibility', on ? null : 'hidden');
    this.keep(on && model.mode === 'control' ? model.k : null);
    const q = on ? this.drawMagnified(model, step) : model.controlAfter;
    if (!on) this.clearMagnified();
    this.lift(step);
    this.drawLabels(model, q, on);
  }

  /**
   * A drag frame draws the moved window in the figure's overlay svg, over the figure: the labels
   * go there too (under its knots) so the curve does not cross them mid-drag and the frame looks
   * as the figure the gesture's end draws; a render puts them back in the figure.
   */
  private lift(step: boolean): void {
    const g = this.segs.node()!;
    const overlay = this.box?.querySelector<SVGSVGElement>(':scope > .ks-figure-overlay');
    const host = step && overlay ? overlay : this.figure.element;
    if (g.parentNode !== host) host.insertBefore(g, host.querySelector(':scope > .ks-knots'));
  }

  /** Removes the layer and the figure box's class. */
  destroy(): void {
    this.keep(null);
    this.box?.classList.remove('ks-magnified');
    this.mag.remove();
    this.segs.remove();
    this.model = null;
  }

  /** The magnified control points now (null when the change is drawn true), for tests. */
  get magnified(): Float64Array | null {
    return this.factor !== 1 && this.model?.k != null ? this.points : null;
  }

  /** Control mode: the dragged Q_k's true handle stays shown (the others are magnified). */
  private keep(k: number | null): void {
    const el =
      k === null
        ? null
        : this.figure.element.querySelector<SVGElement>(`[data-testid="ctrl-after-${k}"]`);
    if (el === this.kept) return;
    this.kept?.style.removeProperty('visibility');
    el?.style.setProperty('visibility', 'visible');
    this.kept = el;
  }

  private clearMagnified(): void {
    this.mag.selectAll('path').attr('d', null);
    this.mag.select('.ks-mag-marks').selectAll('*').remove();
    this.mag.select('.ks-mag-badge').text('');
    this.points = null;
    this.pointsOf = null;
  }

  /**
   * The magnified curve, polygon and marks. A render (or a new move) computes every control
   * point and draws the part of the curve away from k once; a drag frame only the window of
   * MAGNIFY_WINDOW each side of k: O(window) a frame.
   */
  private drawMagnified(model: Model, step: boolean): Float64Array {
    const k = model.k!;
    const { scene } = this.figure;
    const total = model.n + 1;
    const closed = model.curve === 'closed';
    const was = this.pointsOf;
    const fresh =
      !step ||
      !this.points ||
      !was ||
      was.before !== model.controlBefore ||
      was.k !== k ||
      was.factor !== this.factor ||
      this.points.length !== model.controlAfter.length;
    const W = MAGNIFY_WINDOW;
    const from = closed ? (((k - W) % total) + total) % total : Math.max(0, k - W);
    const count = closed ? Math.min(2 * W + 1, total) : Math.min(total - 1, k + W) - from + 1;
    const window = Array.from({ length: count }, (_, c) => (from + c) % total);
    const pieces = dragPieces(total, model.curve, from, count);
    if (fresh) {
      this.points = magnify(
        model.controlBefore,
        model.controlAfter,
        this.factor,
        this.points?.length === model.controlAfter.length ? this.points : undefined,
      );
      this.pointsOf = { before: model.controlBefore, k, factor: this.factor };
    } else magnify(model.controlBefore, model.controlAfter, this.factor, this.points!, window);
    const q = this.points!;
    const path = (p: number[] | 'closed', spline: boolean) =>
      p === 'closed'
        ? wholePath(scene, q, 'closed', spline)
        : controlPath(scene, q, p, spline ? curveBasisOpen : curveLinear);
    const m = model.exact?.m;
    // Control mode: Q_k is the dragged handle, drawn true by the figure.
    const skip = model.mode === 'control' ? k : -1;
    const marksOf = (idx: Iterable<number>) => {
      const d = CLASSES.map(() => '');
      for (const i of idx)
        if (i !== skip)
          d[classOf(m?.[i] ?? 0).index] += plusAt(scene.sx(q[2 * i]!), scene.sy(q[2 * i + 1]!));
      return d;
    };
    if (fresh) {
      this.mag
        .select('.ks-mag-rest')
        .attr(
          'd',
          [
            ...pieces.restCurve.map((r) => path(r, true)),
            ...pieces.restPolygon.map((r) => path(r, false)),
          ].join(''),
        );
      const inWindow = new Set(window);
      const rest = marksOf(
        Array.from({ length: total }, (_, i) => i).filter((i) => !inWindow.has(i)),
      );
      this.markPaths('rest', rest);
      this.mag.select('.ks-mag-badge').text(this.strings.badge(this.factor));
    }
    this.mag.select('.ks-mag-curve').attr('d', path(pieces.localCurve, true));
    this.mag.select('.ks-mag-polygon').attr('d', path(pieces.localPolygon, false));
    this.markPaths('local', marksOf(window));
    return q;
  }

  /** One path of + marks per encoding class (`which`: the window's or the rest's). */
  private markPaths(which: 'local' | 'rest', d: string[]): void {
    this.mag
      .select('.ks-mag-marks')
      .selectAll<SVGPathElement, string>(`path.ks-mag-${which}`)
      .data(d)
      .join('path')
      .attr('class', (_, c) => `ks-mag-mark ks-mag-${which} ${classNameOf(CLASSES[c]!)}`)
      .attr('stroke', (_, c) => markStyle(CLASSES[c]!).stroke)
      .attr('stroke-width', (_, c) => markStyle(CLASSES[c]!)['stroke-width'])
      .attr('d', (s) => s || null);
  }

  /** The segment labels, placed off the P/Q labels and every mark (issue 7's placement). */
  private drawLabels(model: Model, q: Float64Array, on: boolean): void {
    const { scene } = this.figure;
    const extra: Obstacle[] = [];
    const items = decayLabels(model);
    if (on && items.length) {
      // The magnified + marks and curve near the labelled segments: hard and soft obstacles.
      const total = model.n + 1;
      const near = new Set<number>();
      for (const { segment } of items)
        for (let c = segment - 1; c <= segment + 2; c++)
          near.add(model.curve === 'closed' ? ((c % total) + total) % total : c);
      for (const i of near)
        if (i >= 0 && i < total)
          extra.push(pointObstacle(scene.sx(q[2 * i]!), scene.sy(q[2 * i + 1]!), 7.5));
      for (const { segment } of items)
        for (let t = 0; t < 8; t++) {
          const p = evaluate(q, model.curve, segment, t / 8);
          extra.push(pointObstacle(scene.sx(p.x), scene.sy(p.y), 1.5, false));
        }
    }
    const { labels, obstacles } = segmentRequests(
      model,
      scene,
      q,
      this.figure.labelScene,
      this.strings.percent,
      extra,
      model.controlAfter,
    );
    if (this.preferVersion !== scene.version) this.prefer.clear();
    this.preferVersion = scene.version;
    const placed: Placement[] = placeLabels(labels, obstacles, {
      bounds: { x0: 0, y0: 0, x1: scene.width, y1: scene.height },
      prefer: labels.map((l) => this.prefer.get(l.label.segment)),
      rounds: 2,
    });
    this.prefer = new Map(labels.map((l, j) => [l.label.segment, placed[j]!.candidate]));
    const rows = labels.map((l, j) => ({ l, p: placed[j]! }));
    this.segs
      .selectAll<SVGTextElement, (typeof rows)[number]>('text')
      .data(rows, (d) => d.l.label.segment)
      .join('text')
      .attr('class', 'ks-seg-label')
      .attr('text-anchor', 'middle')
      .attr('data-testid', (d) => `segment-label-${d.l.label.segment}`)
      .attr('data-value', (d) => String(d.l.label.value))
      .attr('data-ratio', (d) => String(d.l.label.ratio))
      .attr('data-shown', (d) => String(d.p.shown))
      .attr('visibility', (d) => (d.p.shown ? null : 'hidden'))
      .attr('x', (d) => round(d.p.cx))
      .attr('y', (d) => round(d.p.cy + 0.3 * SEG_SIZE))
      .text((d) => d.l.text);
  }
}
