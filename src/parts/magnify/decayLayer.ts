import { format } from 'd3-format';
import { type Selection, select } from 'd3-selection';
import { curveBasisOpen, curveLinear } from 'd3-shape';
import type { TeachMessages } from '../../i18n/index.ts';
import { type DecayLabel, decayLabels } from '../../model/decayLabels.ts';
import { magnifyMove } from '../../model/magnify.ts';
import { hasMove, type Model } from '../../model/model.ts';
import { evaluate } from '../../spline/index.ts';
import { CLASSES, classNameOf, classOf, markStyle } from '../../view/encoding.ts';
import { setAttr } from '../../view/figure/attr.ts';
import type { LabelScene } from '../../view/figure/labelLayer.ts';
import {
  boxAt,
  candidateCentre,
  type LabelRequest,
  type Obstacle,
  type Placement,
  placeLabels,
  pointObstacle,
  settleLabels,
  textSize,
} from '../../view/figure/labels.ts';
import { controlPath, wholePath } from '../../view/figure/paths.ts';
import { dragPieces } from '../../view/figure/pieces.ts';
import type { Scene } from '../../view/figure/scene.ts';
import { work } from '../../view/figure/work.ts';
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
 * Where segment `segment`'s label is anchored, in px: its middle (t = ½) on the curve drawn
 * (`q`: the true after-curve, or the magnified one), so a label stays on its own drawn segment.
 */
function segmentAnchor(
  model: Model,
  scene: Scene,
  q: Float64Array,
  segment: number,
): [number, number] {
  const p = evaluate(q, model.curve, segment, 0.5);
  work.values++;
  return [scene.sx(p.x), scene.sy(p.y)];
}

/**
 * The requests and obstacles of the segment labels (pure): each label anchored at its
 * segment's middle (t = ½) on the curve drawn (`q`), kept off everything the P/Q pass kept off
 * and off the labels that pass placed, and off `extra` (the magnified marks and curve).
 */
export function segmentRequests(
  model: Model,
  scene: Scene,
  q: Float64Array,
  labelScene: LabelScene | null,
  percent: (value: string) => string,
  extra: Obstacle[] = [],
): { labels: SegmentRequest[]; obstacles: Obstacle[] } {
  const items = decayLabels(model);
  const labels = items.map((label, rank): SegmentRequest => {
    const [x, y] = segmentAnchor(model, scene, q, label.segment);
    const text = percent(percentText(100 * label.ratio));
    return {
      x,
      y,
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
 * The decay drawn in the figure itself: each segment near the moved knot labelled with its Dᵢ as
 * a percentage of the move's largest, and, magnified ×M, the after-curve, its polygon and the
 * other control points' + marks at before + fᵢ·(after − before) (fᵢ = pointFactor: 1 for
 * Q_{k−1} … Q_{k+1}, M beyond, clamped to the largest true move), in a layer of its own; the
 * figure's true after-curve and marks keep their hooks and data, hidden by a class on the
 * figure's box (magnify.css), its knots stay true (the dragged one under the pointer).
 *
 * A drag frame's work is O(window), whatever n is: the magnified window (MAGNIFY_WINDOW each side
 * of k) and the DECAY_WINDOW segment labels, which follow their segments without being placed
 * again; both are drawn in the figure's overlay svg, so the figure itself is not repainted. The
 * gesture's end (a render) places the labels afresh and draws the rest.
 */
export class DecayLayer {
  private readonly box: HTMLElement | null;
  /** The magnified rest (drawn at render) and the badge, in the figure. */
  private readonly mag: Selection<SVGGElement, unknown, null, undefined>;
  /** The magnified window (curve, polygon, marks): in the overlay on a drag frame. */
  private readonly local: Selection<SVGGElement, unknown, null, undefined>;
  private readonly segs: Selection<SVGGElement, unknown, null, undefined>;
  private factor = 1;
  private model: Model | null = null;
  /** The magnified control points, and what they were computed from (a new move: afresh). */
  private points: Float64Array | null = null;
  private pointsOf: { before: Float64Array; k: number; factor: number } | null = null;
  /** The last placement of each segment's label (its anchor and box centre), by segment. */
  private placed = new Map<number, { x: number; y: number; p: Placement }>();
  /**
   * The scales (Scene.version) `placed` was placed with: as the figure's own labels, the segment
   * labels keep their places across moves, not across a refit, zoom or resize, so a figure drawn
   * at a size (an export's fitted view) places them as any other drawing of it does.
   */
  private placedVersion = -1;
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
    this.mag.append('path').attr('class', 'ks-mag-rest');
    this.mag.append('g').attr('class', 'ks-mag-marks');
    this.mag
      .append('text')
      .attr('class', 'ks-mag-badge')
      .attr('data-testid', 'magnify-badge')
      .attr('x', 10)
      .attr('y', 20);
    this.local = group('ks-mag ks-mag-local', '.ks-marks').attr('aria-hidden', 'true');
    for (const cls of ['ks-mag-curve', 'ks-mag-polygon'])
      this.local.append('path').attr('class', cls);
    this.local.append('g').attr('class', 'ks-mag-marks');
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
    if (this.box && this.box.classList.contains('ks-magnified') !== on)
      this.box.classList.toggle('ks-magnified', on);
    // ×1 draws nothing of its own: hidden, so an export (which drops what is hidden) has no
    // empty paths of it.
    for (const g of [this.mag, this.local]) setAttr(g.node()!, 'visibility', on ? null : 'hidden');
    this.keep(on && model.mode === 'control' ? model.k : null);
    // ΔP = 0 (a knot selected or reset): the labels are placed, ready for the first frame of a
    // drag, but none is shown: there is no move whose Dᵢ they could give.
    setAttr(this.segs.node()!, 'visibility', hasMove(model) ? null : 'hidden');
    const q = on ? this.drawMagnified(model, step) : model.controlAfter;
    if (!on) this.clearMagnified();
    this.lift(step);
    if (step && this.follow(model, q, on)) return;
    this.drawLabels(model, q, on);
  }

  /**
   * A drag frame draws the moved window in the figure's overlay svg, over the figure: the labels
   * and the magnified window go there too (under its knots) so the curve does not cross them
   * mid-drag, the frame looks as the figure the gesture's end draws, and the figure itself is not
   * repainted; a render puts them back in the figure.
   */
  private lift(step: boolean): void {
    const overlay = this.box?.querySelector<SVGSVGElement>(':scope > .ks-figure-overlay');
    const host = step && overlay ? overlay : this.figure.element;
    for (const [g, before] of [
      [this.local.node()!, '.ks-marks'],
      [this.segs.node()!, '.ks-knots'],
    ] as const)
      if (g.parentNode !== host) host.insertBefore(g, host.querySelector(`:scope > ${before}`));
  }

  /** Removes the layer and the figure box's class. */
  destroy(): void {
    this.keep(null);
    this.box?.classList.remove('ks-magnified');
    this.mag.remove();
    this.local.remove();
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
    if (!this.points && !this.pointsOf) return;
    for (const g of [this.mag, this.local]) {
      g.selectAll('path').attr('d', null);
      g.select('.ks-mag-marks').selectAll('*').remove();
    }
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
    // The rest pieces are O(n) lists: only when the rest is drawn.
    const pieces = dragPieces(total, model.curve, from, count, fresh);
    if (fresh) {
      this.points = magnifyMove(
        model,
        this.factor,
        this.points?.length === model.controlAfter.length ? this.points : undefined,
      );
      this.pointsOf = { before: model.controlBefore, k, factor: this.factor };
      work.values += total;
    } else {
      magnifyMove(model, this.factor, this.points!, window);
      work.values += count;
    }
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
      this.markPaths(this.mag, rest);
      this.mag.select('.ks-mag-badge').text(this.strings.badge(this.factor));
    }
    setAttr(
      this.local.select<SVGPathElement>('.ks-mag-curve').node()!,
      'd',
      path(pieces.localCurve, true),
    );
    setAttr(
      this.local.select<SVGPathElement>('.ks-mag-polygon').node()!,
      'd',
      path(pieces.localPolygon, false),
    );
    this.markPaths(this.local, marksOf(window));
    return q;
  }

  /** One path of + marks per encoding class, in `layer` (the window's or the rest's). */
  private markPaths(layer: Selection<SVGGElement, unknown, null, undefined>, d: string[]): void {
    const which = layer === this.local ? 'local' : 'rest';
    const paths = layer
      .select<SVGGElement>('.ks-mag-marks')
      .selectAll<SVGPathElement, string>('path')
      .data(d)
      .join((enter) =>
        enter
          .append('path')
          .attr('class', (_, c) => `ks-mag-mark ks-mag-${which} ${classNameOf(CLASSES[c]!)}`)
          .attr('stroke', (_, c) => markStyle(CLASSES[c]!).stroke)
          .attr('stroke-width', (_, c) => markStyle(CLASSES[c]!)['stroke-width']),
      );
    paths.each(function (s) {
      setAttr(this, 'd', s || null);
    });
  }

  /**
   * A drag frame's segment labels: each keeps its candidate and follows its segment's middle, and
   * one that now overlaps a mark or a label is placed again among its own candidates
   * (settleLabels): O(DECAY_WINDOW), against the P/Q labels as they are in this frame. False when
   * a label has no placement yet (a new move or scales): then they are placed (drawLabels).
   */
  private follow(model: Model, q: Float64Array, on: boolean): boolean {
    const { scene } = this.figure;
    if (this.placedVersion !== scene.version) return false;
    const nodes = new Map<number, SVGTextElement>();
    for (const t of this.segs.node()!.children as HTMLCollectionOf<SVGTextElement>)
      nodes.set(Number(t.getAttribute('data-testid')!.slice('segment-label-'.length)), t);
    const { labels, obstacles } = segmentRequests(
      model,
      scene,
      q,
      this.figure.labelScene,
      this.strings.percent,
      on ? this.markObstacles(model, q, false) : [],
    );
    if (labels.length !== nodes.size || !labels.every((l) => this.placed.has(l.label.segment)))
      return false;
    const placed = labels.map((l): Placement => {
      const { candidate, shown } = this.placed.get(l.label.segment)!.p;
      const [cx, cy] = candidateCentre(l, candidate);
      return { cx, cy, candidate, shown };
    });
    const settled = settleLabels(
      labels,
      placed,
      labels.map((_, j) => j),
      obstacles,
      { bounds: { x0: 0, y0: 0, x1: scene.width, y1: scene.height } },
    );
    labels.forEach((l, j) => {
      const p = settled[j]!;
      this.placed.set(l.label.segment, { x: l.x, y: l.y, p });
      const t = nodes.get(l.label.segment);
      if (!t) return;
      setAttr(t, 'data-shown', String(p.shown));
      setAttr(t, 'visibility', p.shown ? null : 'hidden');
      if (!p.shown) return;
      setAttr(t, 'x', round(p.cx));
      setAttr(t, 'y', round(p.cy + 0.3 * SEG_SIZE));
    });
    return true;
  }

  /**
   * The magnified + marks near the labelled segments (hard obstacles) and, with `samples`, the
   * magnified curve there (soft ones).
   */
  private markObstacles(model: Model, q: Float64Array, samples: boolean): Obstacle[] {
    const { scene } = this.figure;
    const extra: Obstacle[] = [];
    const items = decayLabels(model);
    const total = model.n + 1;
    const near = new Set<number>();
    for (const { segment } of items)
      for (let c = segment - 1; c <= segment + 2; c++)
        near.add(model.curve === 'closed' ? ((c % total) + total) % total : c);
    for (const i of near)
      if (i >= 0 && i < total)
        extra.push(pointObstacle(scene.sx(q[2 * i]!), scene.sy(q[2 * i + 1]!), 7.5));
    if (samples)
      for (const { segment } of items)
        for (let t = 0; t < 8; t++) {
          const p = evaluate(q, model.curve, segment, t / 8);
          work.values++;
          extra.push(pointObstacle(scene.sx(p.x), scene.sy(p.y), 1.5, false));
        }
    return extra;
  }

  /** The segment labels, placed off the P/Q labels and every mark. */
  private drawLabels(model: Model, q: Float64Array, on: boolean): void {
    const { scene } = this.figure;
    const extra = on ? this.markObstacles(model, q, true) : [];
    const { labels, obstacles } = segmentRequests(
      model,
      scene,
      q,
      this.figure.labelScene,
      this.strings.percent,
      extra,
    );
    if (this.placedVersion !== scene.version) this.placed.clear();
    this.placedVersion = scene.version;
    const placed: Placement[] = placeLabels(labels, obstacles, {
      bounds: { x0: 0, y0: 0, x1: scene.width, y1: scene.height },
      prefer: labels.map((l) => this.placed.get(l.label.segment)?.p.candidate),
      rounds: 2,
    });
    this.placed = new Map(
      labels.map((l, j) => [l.label.segment, { x: l.x, y: l.y, p: placed[j]! }]),
    );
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
      // Where the label is anchored on its drawn segment (px, at t = ½), as placed here (a
      // render); a drag frame moves the label with it and writes no more than its place.
      .attr('data-anchor-x', (d) => round(d.l.x))
      .attr('data-anchor-y', (d) => round(d.l.y))
      .attr('visibility', (d) => (d.p.shown ? null : 'hidden'))
      .attr('x', (d) => round(d.p.cx))
      .attr('y', (d) => round(d.p.cy + 0.3 * SEG_SIZE))
      .text((d) => d.l.text);
  }
}
