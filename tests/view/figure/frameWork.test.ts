// @vitest-environment happy-dom
import { beforeAll, describe, expect, it } from 'vitest';
import { enTeach } from '../../../src/i18n/all.ts';
import { buildModel, shiftKnot } from '../../../src/model/model.ts';
import type { AppState, Compare, Mode } from '../../../src/model/state.ts';
import { DecayLayer } from '../../../src/parts/magnify/decayLayer.ts';
import type { Curve } from '../../../src/spline/index.ts';
import { type FigureHandlers, loadCompare } from '../../../src/view/figure/figure.ts';
import { resetWork, work } from '../../../src/view/figure/work.ts';
import { NO_HANDLERS } from '../handlers.ts';
import { mountFigure } from './mount.ts';

// The work of a drag frame, counted, not timed (timings are noise on a shared machine): DOM
// mutations (a MutationObserver's records), label candidates scored, points written into path
// data and values the view computes, per frame, at 100, 10,000 and 100,000 knots. A frame must do
// what the move changed and no more, so no count may grow with n, and each stays within a budget
// set from the figure's best, with a little room. (Before these budgets a frame made 270–290
// mutations, scored 828 label candidates and computed 300–430 values, and the first frame of a
// gesture wrote the whole rest of the curve: 200,000 points at 100,000 knots.)

/** `count` knots on a wave (open) or a circle (closed), knot `k` moved by nothing yet. */
function wave(count: number, curve: Curve, k: number): AppState {
  const knots = new Float64Array(2 * count);
  for (let j = 0; j < count; j++) {
    const t = j / count;
    knots[2 * j] = curve === 'open' ? 100 * t : 50 + 40 * Math.cos(2 * Math.PI * t);
    knots[2 * j + 1] =
      curve === 'open' ? 50 + 18 * Math.sin(t * 60) : 50 + 40 * Math.sin(2 * Math.PI * t);
  }
  return { curve, knots, k, d: [0, 0] };
}

interface Counts {
  mutations: number;
  candidates: number;
  points: number;
  values: number;
}

/**
 * A gesture on a figure with the decay layer (×`factor`) drawn in it: the render its start draws,
 * then `frames` drag frames of knot k; the counts of the first frame (which lifts the window into
 * the overlays) and the largest of each count over the frames after it.
 */
function drag(
  count: number,
  curve: Curve,
  factor: number,
  mode: Mode = 'knot',
  compare: Compare = 'none',
  frames = 6,
) {
  const k = count >> 1;
  const gesture = { active: null as number | null };
  const handlers: FigureHandlers = { ...NO_HANDLERS, shifting: () => gesture.active };
  const { box, figure } = mountFigure(handlers, 720);
  const layer = new DecayLayer(figure, enTeach.decay);
  figure.drawn = (m, step) => layer.draw(m, step);
  layer.setFactor(factor);
  const model = buildModel({ ...wave(count, curve, k), mode });
  gesture.active = k;
  figure.render(model, k, { arrows: true, labels: true, compare });
  const observer = new MutationObserver(() => {});
  observer.observe(box, { subtree: true, attributes: true, childList: true, characterData: true });
  const per: Counts[] = [];
  for (let f = 0; f < frames; f++) {
    observer.takeRecords();
    resetWork();
    const { from, count: changed } = shiftKnot(model, 0.3, -0.2);
    figure.update(model, from, changed);
    per.push({ mutations: observer.takeRecords().length, ...work });
  }
  observer.disconnect();
  gesture.active = null;
  figure.render(model, k, { arrows: true, labels: true });
  layer.destroy();
  figure.destroy();
  box.remove();
  const most = (key: keyof Counts) => Math.max(...per.slice(1).map((c) => c[key]));
  const steady: Counts = {
    mutations: most('mutations'),
    candidates: most('candidates'),
    points: most('points'),
    values: most('values'),
  };
  return { first: per[0]!, steady };
}

/**
 * Budgets per frame after the first, from the best measured (at most 72, 171, 260 and 59): the
 * candidates are one check per label that follows the move, a collided label's own 24 again, and
 * a dropped one's nearest 8 (settleLabels).
 */
const STEADY: Counts = { mutations: 80, candidates: 200, points: 300, values: 80 };
/**
 * The first frame also lifts the window into the overlays (its marks and knots are copied); a
 * dense figure redraws the chunks of CHUNK segments the window reaches. Best: 620, 171, 8,322, 59
 * (points 4,226 with CHUNK = 2,048, before the figure's DOM was bounded at 100,000 knots).
 */
const FIRST: Counts = { mutations: 680, candidates: 200, points: 8700, values: 80 };

const SIZES = [100, 10_000, 100_000];

describe("a drag frame's work is bounded by a constant, not by n", () => {
  // The comparison's drawing is a chunk of its own: here before the first render asks for it.
  beforeAll(() => loadCompare());

  for (const [curve, factor, mode] of [
    ['open', 10, 'knot'],
    ['closed', 1, 'knot'],
    // Control mode: Q_k and the three knots it carries (the figure once drew everything).
    ['open', 1, 'control'],
    ['closed', 10, 'control'],
  ] as const)
    it(`${curve} curve, ${mode} drag, change ×${factor}: at ${SIZES.join(', ')} knots`, () => {
      const runs = SIZES.map((n) => ({ n, ...drag(n, curve, factor, mode) }));
      for (const r of runs)
        console.log(
          `${curve} ×${factor} ${r.n} knots: first ${JSON.stringify(r.first)} then ${JSON.stringify(r.steady)}`,
        );
      for (const r of runs)
        for (const key of Object.keys(STEADY) as (keyof Counts)[]) {
          expect(r.steady[key], `${r.n} knots, ${key} a frame`).toBeLessThanOrEqual(STEADY[key]);
          expect(r.first[key], `${r.n} knots, ${key} of the first frame`).toBeLessThanOrEqual(
            FIRST[key],
          );
        }
      // No count grows with n: 100,000 knots cost what 10,000 do (both dense; a little room for
      // where the window falls), and 100 knots are within the same budgets.
      const [, mid, big] = runs;
      for (const key of Object.keys(STEADY) as (keyof Counts)[])
        for (const which of ['first', 'steady'] as const)
          expect(big![which][key], `${which} ${key}: 100,000 vs 10,000 knots`).toBeLessThanOrEqual(
            mid![which][key] * 1.1 + 10,
          );
    }, 120_000);

  it(`the Catmull–Rom comparison's after-curve follows in O(1) a frame: at ${SIZES.join(', ')} knots`, () => {
    // Its first frame writes the segments the knot does not reach once (O(n), once a gesture);
    // every frame after it, the four it reaches. Before, every frame wrote the whole curve.
    const runs = SIZES.map((n) => ({ n, ...drag(n, 'open', 1, 'knot', 'catmull-rom') }));
    for (const r of runs) console.log(`catmull-rom ${r.n} knots: then ${JSON.stringify(r.steady)}`);
    for (const r of runs)
      for (const key of Object.keys(STEADY) as (keyof Counts)[])
        expect(r.steady[key], `${r.n} knots, ${key} a frame`).toBeLessThanOrEqual(STEADY[key]);
  }, 120_000);
});
