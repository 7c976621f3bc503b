// @vitest-environment happy-dom
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { buildModel } from '../../../src/model/model.ts';
import { presetState, presets } from '../../../src/model/presets.ts';
import {
  boxAt,
  candidateCentre,
  countOverlaps,
  type LabelRequest,
  type Obstacle,
  ObstacleGrid,
  overlapArea,
  placeLabels,
  pointObstacle,
} from '../../../src/view/figure/labels.ts';
import { mountFigure } from './mount.ts';

describe('placeLabels on the figure', () => {
  for (const p of presets.filter((p) => !p.stress))
    for (const width of [720, 360]) {
      it(`${p.id} at ${width} px: no label box overlaps a mark, the ΔP arrow or another label`, () => {
        const state = presetState(p.id)!;
        const { figure } = mountFigure(undefined, width);
        figure.render(buildModel(state), state.k, { arrows: false, labels: true });
        const { labels, obstacles, placed } = figure.labelScene!;
        const shown = placed.flatMap((pl, j) =>
          pl.shown ? [boxAt(labels[j]!, pl.cx, pl.cy)] : [],
        );
        const hard = obstacles.filter((o) => o.hard);
        for (const b of shown) {
          for (const o of hard) expect(overlapArea(b, o)).toBe(0);
          expect(b.x0 >= 0 && b.y0 >= 0 && b.x1 <= width).toBe(true);
        }
        for (let a = 0; a < shown.length; a++)
          for (let b = a + 1; b < shown.length; b++)
            expect(overlapArea(shown[a]!, shown[b]!)).toBe(0);
        // Every knot and every control point (or group of coinciding ones) keeps its label.
        expect(placed.every((pl) => pl.shown)).toBe(true);
        figure.destroy();
      });
    }
});

/** Seeded random scenes: anchors with labels, and obstacles, in a 300 × 200 px drawing. */
const scene = fc.record({
  labels: fc.array(
    fc.record({
      x: fc.double({ min: 0, max: 300, noNaN: true }),
      y: fc.double({ min: 0, max: 200, noNaN: true }),
      w: fc.double({ min: 8, max: 40, noNaN: true }),
      h: fc.double({ min: 8, max: 16, noNaN: true }),
      priority: fc.integer({ min: 0, max: 10 }),
      clear: fc.double({ min: 0, max: 8, noNaN: true }),
    }),
    { maxLength: 25 },
  ),
  obstacles: fc.array(
    fc.record({
      x: fc.double({ min: 0, max: 300, noNaN: true }),
      y: fc.double({ min: 0, max: 200, noNaN: true }),
      r: fc.double({ min: 0.5, max: 10, noNaN: true }),
      hard: fc.boolean(),
    }),
    { maxLength: 60 },
  ),
});

const bounds = { x0: 0, y0: 0, x1: 300, y1: 200 };

describe('placeLabels', () => {
  it('never has more overlaps than every label at its fixed offset (dropping none)', () => {
    fc.assert(
      fc.property(scene, ({ labels, obstacles }) => {
        const obs: Obstacle[] = obstacles.map((o) => pointObstacle(o.x, o.y, o.r, o.hard));
        const placed = placeLabels(labels, obs, { bounds, drop: false });
        expect(placed.every((p) => p.shown)).toBe(true);
        const fixed = labels.map((l: LabelRequest) => {
          const [cx, cy] = candidateCentre(l, 0);
          return { cx, cy, candidate: 0, shown: true };
        });
        const [after, before] = [placed, fixed].map((p) => countOverlaps(labels, p, obs, bounds));
        expect(after!).toBeLessThanOrEqual(before!);
      }),
      { seed: 20261215, numRuns: 300 },
    );
  });

  it('with dropping, the labels it shows overlap nothing hard', () => {
    fc.assert(
      fc.property(scene, ({ labels, obstacles }) => {
        const obs: Obstacle[] = obstacles.map((o) => pointObstacle(o.x, o.y, o.r, o.hard));
        const placed = placeLabels(labels, obs, { bounds });
        expect(countOverlaps(labels, placed, obs, bounds)).toBe(0);
      }),
      { seed: 20261215, numRuns: 300 },
    );
  });

  it('finds the free side of a mark: a label above a knot with a mark above it goes elsewhere', () => {
    const label: LabelRequest = { x: 100, y: 100, w: 20, h: 12, priority: 1, clear: 6 };
    const [ax, ay] = candidateCentre(label, 0);
    const [p] = placeLabels([label], [pointObstacle(ax, ay, 6)], { bounds });
    expect(p!.shown).toBe(true);
    expect(p!.candidate).not.toBe(0);
    expect(overlapArea(boxAt(label, p!.cx, p!.cy), pointObstacle(ax, ay, 6))).toBe(0);
  });
});

describe('ObstacleGrid', () => {
  const box = fc
    .record({
      x: fc.double({ min: -100, max: 900, noNaN: true }),
      y: fc.double({ min: -100, max: 600, noNaN: true }),
      w: fc.double({ min: 0, max: 120, noNaN: true }),
      h: fc.double({ min: 0, max: 80, noNaN: true }),
    })
    .map(({ x, y, w, h }) => ({ x0: x, y0: y, x1: x + w, y1: y + h }));
  const obstacle = fc.tuple(box, fc.boolean()).map(([b, hard]) => ({ ...b, hard }));

  it('finds every obstacle a box overlaps, each once, in ascending order', () => {
    fc.assert(
      fc.property(
        fc.array(obstacle, { maxLength: 200 }),
        fc.array(box, { maxLength: 20 }),
        (obs, queries) => {
          const grid = new ObstacleGrid(obs);
          for (const q of queries) {
            const near = [...grid.near(q)];
            expect(near).toEqual([...new Set(near)].sort((a, b) => a - b));
            obs.forEach((o, i) => {
              if (overlapArea(q, o) > 0) expect(near).toContain(i);
            });
          }
        },
      ),
      { numRuns: 300 },
    );
  });

  it('places labels exactly as a scan of every obstacle does', () => {
    const label = fc.record({
      x: fc.double({ min: 0, max: 700, noNaN: true }),
      y: fc.double({ min: 0, max: 400, noNaN: true }),
      w: fc.double({ min: 8, max: 60, noNaN: true }),
      h: fc.double({ min: 8, max: 20, noNaN: true }),
      priority: fc.integer({ min: 0, max: 5 }),
    });
    fc.assert(
      fc.property(
        fc.array(label, { maxLength: 30 }),
        fc.array(obstacle, { maxLength: 150 }),
        (ls, obs) => {
          const bounds = { x0: 0, y0: 0, x1: 720, y1: 480 };
          expect(placeLabels(ls, obs, { bounds, grid: true })).toEqual(
            placeLabels(ls, obs, { bounds, grid: false }),
          );
        },
      ),
      { numRuns: 200 },
    );
  });

  it('meets obstacles and boxes too wide for its cells, or not finite, as a scan does (and ends)', () => {
    const obs: Obstacle[] = [
      { x0: 10, y0: 10, x1: 20, y1: 20, hard: true },
      { x0: -1e9, y0: 0, x1: 1e9, y1: 5, hard: false },
      { x0: 0, y0: 0, x1: Number.POSITIVE_INFINITY, y1: 30, hard: true },
      { x0: Number.NaN, y0: 0, x1: 5, y1: 5, hard: true },
      { x0: 1e300, y0: 1e300, x1: 1e300, y1: 1e300, hard: true },
    ];
    const grid = new ObstacleGrid(obs);
    // The wide, infinite, NaN and far obstacles are met by every query (a scan meets them too).
    expect([...grid.near({ x0: 12, y0: 2, x1: 18, y1: 12 })]).toEqual([0, 1, 2, 3, 4]);
    expect([...grid.near({ x0: 300, y0: 300, x1: 310, y1: 310 })]).toEqual([1, 2, 3, 4]);
    expect([...grid.near({ x0: -5e8, y0: 0, x1: 5e8, y1: 1 })]).toEqual([0, 1, 2, 3, 4]);
    expect([...grid.near({ x0: 0, y0: 0, x1: Number.POSITIVE_INFINITY, y1: 1 })]).toEqual([
      0, 1, 2, 3, 4,
    ]);
    const labels = [{ x: 15, y: 40, w: 20, h: 12, priority: 1 }];
    expect(placeLabels(labels, obs, { grid: true })).toEqual(
      placeLabels(labels, obs, { grid: false }),
    );
  });
});
