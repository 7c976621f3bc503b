/**
 * Label placement: a pure function from anchors, label sizes and obstacles (all in px) to label
 * positions, no DOM. Each label tries candidate boxes around its anchor (8 directions at a few
 * radii, nearest first); a label's cost is how much it overlaps hard obstacles (marks, dots,
 * arrows), other labels and soft ones (curve samples), plus a small price for a farther or less
 * usual candidate. Labels are placed greedily by priority, then a few rounds move each one to its
 * best candidate given all the others, the point-feature labelling of Christensen, Marks & Shieber
 * (1995, "An empirical study of algorithms for point-feature label placement", ACM TOG 14(3))
 * with its simplest optimiser. A label that still overlaps a hard obstacle or a label can be
 * dropped (`drop`), lowest priority first; the result never has more overlaps than every label at
 * its first candidate (the fixed offset), which it falls back to if need be.
 */

import { work } from './work.ts';

/** An axis-aligned box in px: left, top, right, bottom. */
export interface Box {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/** Something labels keep off. `hard`: a mark, dot or arrow (an overlap counts); else a curve sample. */
export interface Obstacle extends Box {
  hard: boolean;
}

/** One label to place: its anchor (px), its text box's size (px) and how much it matters. */
export interface LabelRequest {
  x: number;
  y: number;
  w: number;
  h: number;
  /** Higher is placed first and dropped last. */
  priority: number;
  /** The anchor's own clearance in px: candidates start this far from it (its mark's radius). */
  clear?: number;
}

/** Where a label went: its box's centre, the candidate it took, whether it is shown. */
export interface Placement {
  cx: number;
  cy: number;
  candidate: number;
  shown: boolean;
}

/** Options of placeLabels. */
export interface PlaceOptions {
  /** The drawing's box: a label must stay inside it (a hard limit). */
  bounds?: Box;
  /** Drop labels that still overlap a hard obstacle or another label (default true). */
  drop?: boolean;
  /** Improvement rounds after the greedy pass (default 4). */
  rounds?: number;
  /** Radii added to each label's clearance, in px (default 2, 8, 16). */
  radii?: readonly number[];
  /**
   * Each label's candidate from the last pass, if any: kept unless another is clearly better, so
   * labels do not jump about after every move (and a drag's frames match its end).
   */
  prefer?: readonly (number | undefined)[];
  /** Look obstacles up in a grid (ObstacleGrid): default, when there are many; false scans all. */
  grid?: boolean;
}

/** The 8 directions, in the order a reader expects a label: above, right, below, left, then diagonals. */
const DIRECTIONS: readonly [number, number][] = [
  [0, -1],
  [1, 0],
  [0, 1],
  [-1, 0],
  [1, -1],
  [1, 1],
  [-1, 1],
  [-1, -1],
];

/** The centre of candidate c (direction c mod 8, radius ⌊c / 8⌋) of a label. */
export function candidateCentre(
  label: LabelRequest,
  c: number,
  radii: readonly number[] = [2, 8, 16],
): [number, number] {
  const [dx, dy] = DIRECTIONS[c % 8]!;
  const r = (label.clear ?? 6) + radii[Math.floor(c / 8)]!;
  const s = dx !== 0 && dy !== 0 ? Math.SQRT1_2 : 1;
  return [label.x + dx * (r * s + label.w / 2), label.y + dy * (r * s + label.h / 2)];
}

/** A label's box centred on (cx, cy). */
export function boxAt(label: LabelRequest, cx: number, cy: number): Box {
  return { x0: cx - label.w / 2, y0: cy - label.h / 2, x1: cx + label.w / 2, y1: cy + label.h / 2 };
}

/** The overlap area of two boxes (0 when they only touch). */
export function overlapArea(a: Box, b: Box): number {
  const w = Math.min(a.x1, b.x1) - Math.max(a.x0, b.x0);
  const h = Math.min(a.y1, b.y1) - Math.max(a.y0, b.y0);
  return w > 0 && h > 0 ? w * h : 0;
}

/** A square obstacle of half-size r around (x, y). */
export function pointObstacle(x: number, y: number, r: number, hard = true): Obstacle {
  return { x0: x - r, y0: y - r, x1: x + r, y1: y + r, hard };
}

/** A segment as squares of half-size r every ≤ r px along it (so no gap between them). */
export function segmentObstacles(
  x1: number,
  y1: number,
  x2: number,
  y2: number,
  r: number,
  hard = true,
): Obstacle[] {
  const steps = Math.max(1, Math.ceil(Math.hypot(x2 - x1, y2 - y1) / Math.max(r, 0.5)));
  return Array.from({ length: steps + 1 }, (_, s) =>
    pointObstacle(x1 + ((x2 - x1) * s) / steps, y1 + ((y2 - y1) * s) / steps, r, hard),
  );
}

/**
 * The obstacles in columns CELL px wide, so a candidate box meets only those of the columns it
 * spans, not all of them (Fig. 2's first placement: 24 candidates × 34 labels × 5 rounds against
 * every curve sample was most of its first render). `near` gives their indices in ascending
 * order, each once: the same obstacles, summed in the same order, as a full scan. An obstacle
 * over many columns, far out or not finite is met by every query; a box like it meets them all.
 */
export class ObstacleGrid {
  private readonly cols = new Map<number, number[]>();
  private readonly wide: number[] = [];

  constructor(readonly obstacles: readonly Obstacle[]) {
    obstacles.forEach((o, i) => {
      const [a, z] = span(o);
      if (!(z - a < 8)) this.wide.push(i);
      else
        for (let c = a; c <= z; c++) {
          const list = this.cols.get(c);
          if (list) list.push(i);
          else this.cols.set(c, [i]);
        }
    });
  }

  /** The indices of the obstacles in the columns `b` spans (a superset of those it overlaps), ascending. */
  near(b: Box): number[] {
    const [a, z] = span(b);
    if (!(z - a < 64)) return this.obstacles.map((_, i) => i);
    const found = new Set(this.wide);
    for (let c = a; c <= z; c++) for (const i of this.cols.get(c) ?? []) found.add(i);
    return [...found].sort((x, y) => x - y);
  }
}

const CELL = 32;
/** A box's first and last column; NaN for one not finite or beyond ±2²⁰ columns (met by all). */
const span = (b: Box): [number, number] => {
  const [a, z] = [Math.floor(b.x0 / CELL), Math.floor(b.x1 / CELL)];
  return Math.abs(a) < 2 ** 20 && Math.abs(z) < 2 ** 20 ? [a, z] : [Number.NaN, Number.NaN];
};
/** Below this many obstacles × labels a full scan is as quick as building the grid. */
const GRID_FROM = 2000;

/** Costs: a hard overlap outweighs any area, so a placement with fewer overlaps always wins. */
const OVERLAP = 1e6;
const SOFT = 0.3;
const STEP = 2; // per candidate rank: nearer, and above before right before below before left
const STICK = 60; // the bonus of a label's last candidate

/**
 * How many hard overlaps a set of label boxes has: label × hard obstacle pairs, label × label
 * pairs, and labels outside the bounds. Shown labels only.
 */
export function countOverlaps(
  labels: readonly LabelRequest[],
  placed: readonly Placement[],
  obstacles: readonly Obstacle[],
  bounds?: Box,
): number {
  let count = 0;
  const boxes = placed.map((p, i) => boxAt(labels[i]!, p.cx, p.cy));
  boxes.forEach((b, i) => {
    if (!placed[i]!.shown) return;
    if (bounds && (b.x0 < bounds.x0 || b.y0 < bounds.y0 || b.x1 > bounds.x1 || b.y1 > bounds.y1))
      count++;
    for (const o of obstacles) if (o.hard && overlapArea(b, o) > 0) count++;
    for (let j = i + 1; j < boxes.length; j++)
      if (placed[j]!.shown && overlapArea(b, boxes[j]!) > 0) count++;
  });
  return count;
}

/** Places every label (see the module's comment); returns one Placement per request, in order. */
export function placeLabels(
  labels: readonly LabelRequest[],
  obstacles: readonly Obstacle[],
  options: PlaceOptions = {},
): Placement[] {
  const radii = options.radii ?? [2, 8, 16];
  const count = 8 * radii.length;
  const { bounds } = options;
  const order = labels.map((_, i) => i).sort((a, b) => labels[b]!.priority - labels[a]!.priority);
  const out: (Placement | null)[] = labels.map(() => null);
  const boxes: (Box | null)[] = labels.map(() => null);

  const grid =
    (options.grid ?? obstacles.length * labels.length >= GRID_FROM)
      ? new ObstacleGrid(obstacles)
      : null;

  /** The cost of label i at candidate c, and its hard overlaps, against what is placed now. */
  const cost = (i: number, c: number): [number, number] => {
    work.candidates++;
    const label = labels[i]!;
    const [cx, cy] = candidateCentre(label, c, radii);
    const b = boxAt(label, cx, cy);
    let hard = 0;
    let area = 0;
    if (bounds && (b.x0 < bounds.x0 || b.y0 < bounds.y0 || b.x1 > bounds.x1 || b.y1 > bounds.y1))
      hard++;
    const meet = (o: Obstacle) => {
      const a = overlapArea(b, o);
      if (a <= 0) return;
      if (o.hard) hard++;
      area += o.hard ? a : SOFT * a;
    };
    if (grid) for (const j of grid.near(b)) meet(obstacles[j]!);
    else for (const o of obstacles) meet(o);
    boxes.forEach((other, j) => {
      if (j === i || !other || !out[j]?.shown) return;
      const a = overlapArea(b, other);
      if (a > 0) {
        hard++;
        area += a;
      }
    });
    const rank = c === options.prefer?.[i] ? -STICK : STEP * c;
    return [hard * OVERLAP + area + rank, hard];
  };

  const best = (i: number): { c: number; hard: number } => {
    let pick = { c: 0, hard: 0, cost: Number.POSITIVE_INFINITY };
    for (let c = 0; c < count; c++) {
      const [v, hard] = cost(i, c);
      if (v < pick.cost) pick = { c, hard, cost: v };
    }
    return pick;
  };

  const put = (i: number, c: number, shown: boolean) => {
    const [cx, cy] = candidateCentre(labels[i]!, c, radii);
    out[i] = { cx, cy, candidate: c, shown };
    boxes[i] = boxAt(labels[i]!, cx, cy);
  };

  for (const i of order) put(i, best(i).c, true);
  for (let round = 0; round < (options.rounds ?? 4); round++) {
    let moved = false;
    for (const i of order) {
      const { c } = best(i);
      if (c !== out[i]!.candidate) {
        put(i, c, true);
        moved = true;
      }
    }
    if (!moved) break;
  }
  if (options.drop ?? true) {
    // Lowest priority first: dropping a label may free the ones above it.
    for (const i of [...order].reverse())
      if (cost(i, out[i]!.candidate)[1] > 0) out[i]!.shown = false;
  }
  const placed = out as Placement[];
  const fixed = labels.map((l) => {
    const [cx, cy] = candidateCentre(l, 0, radii);
    return { cx, cy, candidate: 0, shown: true };
  });
  return countOverlaps(labels, placed, obstacles, bounds) <=
    countOverlaps(labels, fixed, obstacles, bounds)
    ? placed
    : fixed;
}

/**
 * A text's box size in px without a DOM: per-character widths of a serif at `size` px (wide for
 * capitals, narrow for subscripts), a little generous so the box covers the glyphs drawn.
 */
export function textSize(text: string, size: number): { w: number; h: number } {
  let em = 0;
  for (const ch of text) {
    if (/[A-Z]/.test(ch)) em += 0.72;
    else if (/[0-9]/.test(ch)) em += 0.52;
    else if (/[₀-₉]/.test(ch)) em += 0.4;
    else if (ch === ' ') em += 0.28;
    else em += 0.6;
  }
  return { w: em * size + 2, h: 1.2 * size };
}

/**
 * A drag frame's labels: each of `moved` (indices of labels whose anchor moved, at their last
 * candidate) keeps its place unless its box now overlaps a hard obstacle, another shown label or
 * the bounds; only those are placed again, among their own candidates, with every other label
 * fixed, and dropped if none is free. A dropped one among them is shown again once its place is
 * free. One check per moved label, and a label's candidates only where it collides: bounded by
 * the labels drawn, never by n. Returns one Placement per label, in order.
 */
export function settleLabels(
  labels: readonly LabelRequest[],
  placed: readonly Placement[],
  moved: readonly number[],
  obstacles: readonly Obstacle[],
  options: Pick<PlaceOptions, 'bounds' | 'radii'> = {},
): Placement[] {
  const out = placed.slice();
  const { bounds } = options;
  const boxes = placed.map((p, i) => (p.shown ? boxAt(labels[i]!, p.cx, p.cy) : null));
  const collides = (i: number): boolean => {
    work.candidates++;
    const b = boxes[i]!;
    if (bounds && (b.x0 < bounds.x0 || b.y0 < bounds.y0 || b.x1 > bounds.x1 || b.y1 > bounds.y1))
      return true;
    for (const o of obstacles) if (o.hard && overlapArea(b, o) > 0) return true;
    return boxes.some((other, j) => j !== i && other !== null && overlapArea(b, other) > 0);
  };
  const bad: number[] = [];
  const dropped: number[] = [];
  for (const i of moved) {
    const p = out[i]!;
    if (!p.shown) dropped.push(i);
    else if (collides(i)) bad.push(i);
  }
  /** Places labels `which` again among `radii`'s candidates, every other shown label fixed. */
  const again = (which: number[], radii: readonly number[], drop: boolean) => {
    if (which.length === 0) return;
    const placing = new Set(which);
    const fixed: Obstacle[] = [...obstacles];
    boxes.forEach((b, j) => {
      if (b && !placing.has(j)) fixed.push({ ...b, hard: true });
    });
    const next = placeLabels(
      which.map((i) => labels[i]!),
      fixed,
      { bounds, radii, prefer: which.map((i) => out[i]!.candidate), rounds: 1, drop },
    );
    // The first ring's candidates have the same indices in the full set (c mod 8, radius 0).
    which.forEach((i, j) => {
      const p = next[j]!;
      out[i] = p;
      boxes[i] = p.shown ? boxAt(labels[i]!, p.cx, p.cy) : null;
    });
  };
  // A label that now collides is placed again, and stays shown (it was shown at the move's start).
  again(bad, options.radii ?? [2, 8, 16], false);
  // A dropped label shows again where a place beside its anchor is free, as the gesture's end
  // would show it: its nearest ring of candidates only, so a frame scores 8 a label, not 24.
  again(dropped, [(options.radii ?? [2, 8, 16])[0]!], true);
  return out;
}
