import type { Model } from '../../model/model.ts';
import { evaluate, segmentCount } from '../../spline/index.ts';
import { setAttr } from './attr.ts';
import type { G } from './draw.ts';
import {
  candidateCentre,
  type LabelRequest,
  type Obstacle,
  type Placement,
  placeLabels,
  pointObstacle,
  segmentObstacles,
  settleLabels,
  textSize,
} from './labels.ts';
import type { Scene } from './scene.ts';
import { work } from './work.ts';

/** Up to this many knots every knot and control point is labelled; above it, a window around k. */
export const LABEL_ALL = 40;
/** The window's half-width (knots and control points each side of k) on a bigger curve. */
export const LABEL_WINDOW = 3;
/** Font sizes in px of a knot's label (`.ks-knot-label`) and a control point's (`.ks-q-label`). */
export const P_SIZE = 12;
export const Q_SIZE = 11;

const SUB = '₀₁₂₃₄₅₆₇₈₉';
/** A paper index as subscript digits: 12 → ₁₂. */
export const subscript = (i: number) => [...String(i)].map((d) => SUB[Number(d)]).join('');

/** What the label pass drew: its requests, obstacles and placements (the segment labels keep off them). */
export interface LabelScene {
  labels: (LabelRequest & { text: string; kind: 'P' | 'Q'; index: number })[];
  obstacles: Obstacle[];
  placed: Placement[];
}

/** Which of the layers the labels are wanted for. */
export interface LabelOptions {
  labels: boolean;
  qLabels: boolean;
  arrows: boolean;
}

/**
 * The figure's label pass: gathers the anchors (knots, control points) and what their labels
 * must keep off (every ×, +, knot dot, the ghost, the ΔP arrow and its head, the ΔQ arrows when
 * shown, samples of both curves) in px, places them with `placeLabels`, and writes the result:
 * each knot's own `<text>` (in its handle, so it moves with a drag) gets its text and offset, and
 * the control points' labels are drawn in `layer`. A curve of more than LABEL_ALL knots labels
 * only the window of LABEL_WINDOW around k (or the selected knot), and gathers obstacles only
 * there: O(window), not O(n).
 */
export function drawLabels(
  model: Model,
  scene: Scene,
  layer: G,
  knotText: (k: number) => SVGTextElement | null,
  selected: number | null,
  options: LabelOptions,
  previous: LabelScene | null = null,
): LabelScene {
  const scene2 = place(model, scene, selected, options, previous);
  const { placed } = scene2;
  const q: { text: string; x: number; y: number; index: number }[] = [];
  scene2.labels.forEach((l, j) => {
    const p = placed[j]!;
    if (l.kind === 'P') {
      const t = knotText(l.index);
      if (t) writeP(t, l, p);
    } else if (p.shown)
      q.push({ text: l.text, x: round(p.cx), y: round(p.cy + 0.3 * Q_SIZE), index: l.index });
  });
  layer
    .selectAll<SVGTextElement, (typeof q)[number]>('text')
    .data(q, (d) => d.text)
    .join('text')
    .attr('class', 'ks-q-label')
    .attr('visibility', null)
    .attr('text-anchor', 'middle')
    .attr('data-testid', (d) => `q-label-${d.index}`)
    .attr('x', (d) => d.x)
    .attr('y', (d) => d.y)
    .text((d) => d.text);
  return scene2;
}

/** Gathers and places the labels, each preferring its place in `previous`. */
function place(
  model: Model,
  scene: Scene,
  selected: number | null,
  options: LabelOptions,
  previous: LabelScene | null,
): LabelScene {
  const scene2 = gather(model, scene, selected, options);
  const last = new Map(previous?.labels.map((l, j) => [l.text, previous.placed[j]!.candidate]));
  const placed = placeLabels(scene2.labels, scene2.obstacles, {
    bounds: { x0: 0, y0: 0, x1: scene.width, y1: scene.height },
    prefer: scene2.labels.map((l) => last.get(l.text)),
  });
  return { ...scene2, placed };
}

const round = (v: number) => Math.round(v * 100) / 100;

/** Writes a knot's label: its text (none when dropped) and its offset from the knot. */
function writeP(t: SVGTextElement, l: LabelRequest & { text: string }, p: Placement): void {
  t.textContent = p.shown ? l.text : '';
  t.setAttribute('dx', String(round(p.cx - l.x)));
  // The box's vertical centre sits 0.3 em above the baseline (ascent 0.9 em, descent 0.3 em).
  t.setAttribute('dy', String(round(p.cy + 0.3 * P_SIZE - l.y)));
}

/**
 * The requests and obstacles of the label pass (see drawLabels), without drawing; with `samples`
 * false, without the curves' samples (soft obstacles: a drag frame checks the hard ones only).
 */
export function gather(
  model: Model,
  scene: Scene,
  selected: number | null,
  options: LabelOptions,
  samples = true,
): Omit<LabelScene, 'placed'> {
  const { sx, sy } = scene;
  const count = model.knotsAfter.length / 2;
  const total = model.n + 1;
  const closed = model.curve === 'closed';
  const centre = model.k ?? selected ?? model.first;
  const all = count <= LABEL_ALL;
  // Distance between two paper indices (around the loop on a closed curve).
  const dist = (a: number, b: number) => {
    const d = Math.abs(a - b);
    return closed ? Math.min(d, total - d) : d;
  };
  // On a bigger curve only the window around the centre: its indices directly, O(window).
  const reach = LABEL_WINDOW + 4;
  const controls = all
    ? Array.from({ length: total }, (_, i) => i)
    : [
        ...new Set(
          Array.from({ length: 2 * reach + 1 }, (_, d) => centre - reach + d)
            .map((i) => (closed ? ((i % total) + total) % total : i))
            .filter((i) => i >= 0 && i < total),
        ),
      ];
  // The knots among those indices (paper indices first … first + count − 1), O(window).
  const knots = all
    ? Array.from({ length: count }, (_, j) => j + model.first)
    : controls.filter((k) => k >= model.first && k < model.first + count).sort((a, b) => a - b);
  const qb = model.controlBefore;
  const qa = model.k === null ? model.controlBefore : model.controlAfter;
  const obstacles: Obstacle[] = [];
  for (const i of controls) {
    obstacles.push(pointObstacle(sx(qb[2 * i]!), sy(qb[2 * i + 1]!), 5.5)); // × (4.5 + stroke)
    if (model.k !== null) obstacles.push(pointObstacle(sx(qa[2 * i]!), sy(qa[2 * i + 1]!), 7.5)); // +
  }
  for (const k of knots) {
    const j = k - model.first;
    obstacles.push(
      pointObstacle(sx(model.knotsAfter[2 * j]!), sy(model.knotsAfter[2 * j + 1]!), 6.5),
    );
  }
  if (model.k !== null) {
    const j = model.k - model.first;
    const [x0, y0] = [sx(model.knotsBefore[2 * j]!), sy(model.knotsBefore[2 * j + 1]!)];
    const [x1, y1] = [sx(model.knotsAfter[2 * j]!), sy(model.knotsAfter[2 * j + 1]!)];
    obstacles.push(pointObstacle(x0, y0, 7.5)); // the ghost
    obstacles.push(...segmentObstacles(x0, y0, x1, y1, 2));
    // The ΔP arrowhead: 7 stroke widths (2 px) long, at the arrow's end 9 px short of the knot.
    const len = Math.hypot(x1 - x0, y1 - y0);
    if (len > 1) {
      const back = Math.min(len, 9) / len;
      obstacles.push(pointObstacle(x1 - (x1 - x0) * back, y1 - (y1 - y0) * back, 8));
    }
    if (options.arrows)
      for (const i of controls) {
        const [ax, ay, bx, by] = [
          sx(qb[2 * i]!),
          sy(qb[2 * i + 1]!),
          sx(qa[2 * i]!),
          sy(qa[2 * i + 1]!),
        ];
        if (Math.hypot(bx - ax, by - ay) <= 1) continue;
        obstacles.push(...segmentObstacles(ax, ay, bx, by, 1.5));
        obstacles.push(pointObstacle(bx, by, 5));
      }
  }
  // Samples of both curves, on the segments near the labelled control points: soft obstacles.
  const segments = segmentCount(model.n, model.curve);
  const segs = new Set<number>();
  for (const i of controls)
    for (const s of [i - 2, i - 1, i, i + 1]) {
      const w = closed ? ((s % total) + total) % total : s;
      if (w >= model.first && w < model.first + segments) segs.add(w);
    }
  for (const q of !samples ? [] : model.k === null ? [qb] : [qb, qa])
    for (const s of segs)
      for (let t = 0; t < 8; t++) {
        const p = evaluate(q, model.curve, s, t / 8);
        work.values++;
        obstacles.push(pointObstacle(sx(p.x), sy(p.y), 1.5, false));
      }

  // How many knots each side of the centre get labels on a bigger curve: as many as are far
  // enough apart on screen to tell which label is whose (none beside the centre's on a curve
  // whose knots are a pixel apart).
  let window = LABEL_WINDOW;
  if (!all) {
    const at = (k: number) => {
      const j = closed ? (((k - model.first) % count) + count) % count : k - model.first;
      return j < 0 || j >= count
        ? null
        : [sx(model.knotsAfter[2 * j]!), sy(model.knotsAfter[2 * j + 1]!)];
    };
    const [a, b] = [at(centre - 1) ?? at(centre), at(centre + 1) ?? at(centre)];
    const gap = Math.hypot(a![0]! - b![0]!, a![1]! - b![1]!) / 2;
    window = gap >= 28 ? LABEL_WINDOW : gap >= 14 ? 1 : 0;
  }
  const labels: LabelScene['labels'] = [];
  if (options.labels)
    for (const k of knots) {
      if (!all && dist(k, centre) > window) continue;
      const j = k - model.first;
      const text = `P${k}`;
      labels.push({
        x: sx(model.knotsAfter[2 * j]!),
        y: sy(model.knotsAfter[2 * j + 1]!),
        ...textSize(text, P_SIZE),
        clear: 6.5,
        priority: k === model.k ? 1000 : 500 - dist(k, centre),
        text,
        kind: 'P',
        index: k,
      });
    }
  if (options.qLabels) {
    // Control points drawn on one place (an open curve's doubled ends, Q₀ = Q₁) share one label.
    const shown = controls.filter((i) => all || dist(i, centre) <= window).sort((a, b) => a - b);
    // Within a pixel before and after (the + is drawn over the ×, both within its box).
    const same = (a: number, b: number) =>
      [qa, qb].every(
        (q) => Math.hypot(sx(q[2 * a]!) - sx(q[2 * b]!), sy(q[2 * a + 1]!) - sy(q[2 * b + 1]!)) < 1,
      );
    for (let s = 0; s < shown.length; s++) {
      const i = shown[s]!;
      const group = [i];
      while (s + 1 < shown.length && shown[s + 1] === group.at(-1)! + 1 && same(i, shown[s + 1]!))
        group.push(shown[++s]!);
      const text = group.map((g) => `Q${subscript(g)}`).join(' = ');
      labels.push({
        x: sx(qa[2 * i]!),
        y: sy(qa[2 * i + 1]!),
        ...textSize(text, Q_SIZE),
        clear: 7.5,
        priority: 300 - 5 * Math.min(...group.map((g) => dist(g, centre))),
        text,
        kind: 'Q',
        index: i,
      });
    }
  }
  return { labels, obstacles };
}

/**
 * A drag frame. No label is placed afresh: the labels whose anchors the move carries, the moved
 * knot's and those of control points `from…from+count−1` (cyclic), keep their candidate, so their
 * offset from the anchor, and follow it; every other label stays where it is. A follower that now
 * overlaps a mark or another label is placed again among its own candidates (settleLabels), the
 * moved knot's excepted (it travels with the knot under the pointer). O(window) a frame: the
 * anchors and hard obstacles near the centre, one check per follower. The gesture's end places
 * them all afresh (render), each preferring its candidate here, so the figure it leaves matches
 * the last frame but where the curves' samples (soft obstacles, not checked here) decide.
 *
 * A following Q label's `<text>` is `qText(i)`, written only where it moved; the moved knot's
 * label is its knot's `<text>`, whose offset does not change.
 */
export function followLabels(
  model: Model,
  scene: Scene,
  previous: LabelScene,
  selected: number | null,
  options: LabelOptions,
  from: number,
  count: number,
  qText: (i: number) => SVGTextElement | null,
): LabelScene {
  const next = gather(model, scene, selected, options, false);
  const last = new Map(previous.labels.map((l, j) => [l.text, previous.placed[j]!]));
  const total = model.n + 1;
  const moved: number[] = [];
  const placed = next.labels.map((l, j): Placement => {
    const p = last.get(l.text);
    const follows =
      l.kind === 'P' ? l.index === model.k : (((l.index - from) % total) + total) % total < count;
    if (p && !follows) return p;
    if (!(l.kind === 'P' && p)) moved.push(j);
    const c = p?.candidate ?? 0;
    const [cx, cy] = candidateCentre(l, c);
    return { cx, cy, candidate: c, shown: p?.shown ?? true };
  });
  const settled = settleLabels(next.labels, placed, moved, next.obstacles, {
    bounds: { x0: 0, y0: 0, x1: scene.width, y1: scene.height },
  });
  for (const j of moved) {
    const [l, p] = [next.labels[j]!, settled[j]!];
    const t = l.kind === 'Q' ? qText(l.index) : null;
    if (!t) continue;
    setAttr(t, 'visibility', p.shown ? null : 'hidden');
    setAttr(t, 'x', round(p.cx));
    setAttr(t, 'y', round(p.cy + 0.3 * Q_SIZE));
  }
  return { ...next, placed: settled };
}
