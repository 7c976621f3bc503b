import { describe, expect, it } from 'vitest';
import {
  controlMove,
  controlRange,
  knotWeights,
  unitControlMove,
} from '../../src/model/controlMove.ts';
import { buildModel, setMovedKnot, shiftKnot, unsolvable } from '../../src/model/model.ts';
import { presetState } from '../../src/model/presets.ts';
import { type AppState, knotsAfter } from '../../src/model/state.ts';
import {
  type Curve,
  controlFromKnots,
  evaluate,
  knotsFromControl,
  nFromKnotCount,
  segmentDifferences,
} from '../../src/spline/index.ts';
import { expectClose, rng } from '../helpers.ts';

/** A control-mode state of random knots: n + 1 control points, Q_k moved by d. */
function state(curve: Curve, n: number, k: number, d: [number, number], seed = 1): AppState {
  const r = rng(seed);
  const count = curve === 'open' ? n - 1 : n + 1;
  const knots = Float64Array.from({ length: 2 * count }, (_, i) =>
    i % 2 === 0 ? 10 * (i >> 1) + 3 * r() : 20 * r(),
  );
  return { curve, knots, k, d, mode: 'control' };
}

/** The oracle for D: the segment's change sampled densely, max over t of |P'(t) − P(t)| / |d|. */
function sampledD(q0: Float64Array, q1: Float64Array, curve: Curve, d: [number, number]) {
  const n = q0.length / 2 - 1;
  const segments = curve === 'open' ? n - 2 : n + 1;
  const first = curve === 'open' ? 1 : 0;
  const len = Math.hypot(d[0], d[1]);
  return Float64Array.from({ length: segments }, (_, j) => {
    let best = 0;
    for (let s = 0; s <= 2000; s++) {
      const a = evaluate(q0, curve, j + first, s / 2000);
      const b = evaluate(q1, curve, j + first, s / 2000);
      best = Math.max(best, Math.hypot(b.x - a.x, b.y - a.y) / len);
    }
    return best;
  });
}

describe('control mode: the move of Q_k', () => {
  it('has the handles open Q_1…Q_{n−1}, closed Q_0…Q_n', () => {
    expect(controlRange(12, 'open')).toEqual([1, 11]);
    expect(controlRange(11, 'closed')).toEqual([0, 11]);
    expect(() => unitControlMove(12, 0, 'open')).toThrow(/Q_1…Q_11/);
    expect(() => unitControlMove(12, 12, 'open')).toThrow(RangeError);
  });

  it('moves Q_k alone away from the ends; the paper’s end copy follows Q_1 and Q_{n−1}', () => {
    expect(Array.from(unitControlMove(8, 4, 'open'))).toEqual([0, 0, 0, 0, 1, 0, 0, 0, 0]);
    expect(Array.from(unitControlMove(8, 1, 'open'))).toEqual([1, 1, 0, 0, 0, 0, 0, 0, 0]);
    expect(Array.from(unitControlMove(8, 7, 'open'))).toEqual([0, 0, 0, 0, 0, 0, 0, 1, 1]);
    expect(Array.from(unitControlMove(5, 0, 'closed'))).toEqual([1, 0, 0, 0, 0, 0]);
  });

  it('takes the open ends’ copies from the end rows (Q_0 from Q_1…Q_4), none when closed', () => {
    expect(Array.from(unitControlMove(6, 1, 'open', 'natural'))).toEqual([2, 1, 0, 0, 0, 0, 0]);
    expect(Array.from(unitControlMove(6, 2, 'open', 'natural'))).toEqual([-1, 0, 1, 0, 0, 0, 0]);
    // n = 6: Q_2 is in both ends' rows (Q_n = 4Q_5 − 6Q_4 + 4Q_3 − Q_2).
    expect(Array.from(unitControlMove(6, 2, 'open', 'not-a-knot'))).toEqual([
      -6, 0, 1, 0, 0, 0, -1,
    ]);
    expect(Array.from(unitControlMove(6, 2, 'closed', 'natural'))).toEqual([0, 0, 1, 0, 0, 0, 0]);
  });

  it('moves P_{k−1}, P_k, P_{k+1} by (1, 4, 1)/6 away from the ends, P_1 by 5/6 at the paper end', () => {
    const w = knotWeights(unitControlMove(12, 4, 'open'), 'open');
    // Knot slot j holds P_{j+1}: P_3, P_4, P_5.
    expect(Array.from(w)).toEqual([0, 0, 1 / 6, 4 / 6, 1 / 6, 0, 0, 0, 0, 0, 0]);
    const w1 = knotWeights(unitControlMove(12, 1, 'open'), 'open');
    expect(w1[0]).toBe(5 / 6);
    expect(w1[1]).toBe(1 / 6);
    expect(Array.from(w1.subarray(2)).every((v) => v === 0)).toBe(true);
    const wc = knotWeights(unitControlMove(11, 0, 'closed'), 'closed');
    expect([wc[11], wc[0], wc[1]]).toEqual([1 / 6, 4 / 6, 1 / 6]); // cyclic: P_11, P_0, P_1
  });

  it('changes exactly the four segments that use Q_k, by 1/6, 2/3, 2/3, 1/6; every other D_i is 0', () => {
    const c = controlMove(12, 6, 'open');
    // Segments 1…10 at array index i − 1; Q_6 is used by segments 4…7.
    const want = [0, 0, 0, 1 / 6, 2 / 3, 2 / 3, 1 / 6, 0, 0, 0];
    expectClose(c.D, want, 1e-15);
    for (const [j, v] of want.entries()) if (v === 0) expect(c.D[j]).toBe(0);
    const cc = controlMove(11, 3, 'closed');
    // Closed segments 0…11; Q_3 is used by segments 1…4.
    expectClose(cc.D, [0, 1 / 6, 2 / 3, 2 / 3, 1 / 6, 0, 0, 0, 0, 0, 0, 0], 1e-15);
  });

  it('at the paper end: moving Q_1 changes segments 1–2 only, by 5/6 and 1/6; Q_2 changes 1–3', () => {
    expectClose(controlMove(12, 1, 'open').D, [5 / 6, 1 / 6, 0, 0, 0, 0, 0, 0, 0, 0], 1e-15);
    expectClose(controlMove(12, 11, 'open').D, [0, 0, 0, 0, 0, 0, 0, 0, 1 / 6, 5 / 6], 1e-15);
    expectClose(controlMove(12, 2, 'open').D, [2 / 3, 2 / 3, 1 / 6, 0, 0, 0, 0, 0, 0, 0], 1e-15);
  });

  it('compares with the knot move of P_k as far as it moved: segmentDifferences, scale 4/6 or 5/6', () => {
    const c = controlMove(12, 6, 'open');
    expect(c.knot.scale).toBe(4 / 6);
    expect(Array.from(c.knot.D)).toEqual(Array.from(segmentDifferences(12, 6, 'open')));
    // The knot move changes every segment (never exactly 0), the third away from P_6 by ~3.7 %.
    expect(Array.from(c.knot.D).every((v) => v > 0)).toBe(true);
    expect(c.knot.D[8 - 1]).toBeCloseTo(0.037, 3);
    expect(controlMove(12, 1, 'open').knot.scale).toBe(5 / 6);
  });

  it('agrees with a dense oracle: the forward transform re-run and D sampled, for many n and k', () => {
    for (const curve of ['open', 'closed'] as const) {
      for (const n of [3, 4, 5, 9]) {
        const [lo, hi] = controlRange(n, curve);
        for (let k = lo; k <= hi; k++) {
          const s = state(curve, n, k, [2.5, -1.5], n * 31 + k);
          const model = buildModel(s);
          // Control points: before + d at k and its end copy.
          const q = controlFromKnots(s.knots, curve);
          q[2 * k] = q[2 * k]! + 2.5;
          q[2 * k + 1] = q[2 * k + 1]! - 1.5;
          if (curve === 'open') {
            q.set([q[2]!, q[3]!], 0);
            q.set([q[2 * n - 2]!, q[2 * n - 1]!], 2 * n);
          }
          expectClose(model.controlAfter, q, 1e-12);
          // Knots: the forward transform of the whole after-polygon.
          expectClose(model.knotsAfter, knotsFromControl(model.controlAfter, curve), 1e-12);
          expectClose(knotsAfter(s), model.knotsAfter, 1e-12);
          // D: sampled from the two curves.
          const sampled = sampledD(model.controlBefore, model.controlAfter, curve, s.d);
          expectClose(model.exact!.D, sampled, 1e-6);
          expect(model.paper).toBeNull();
          expect(model.printed).toBeNull();
          expect(model.fromPrinted).toBeNull();
        }
      }
    }
  });
});

describe('control mode in the model', () => {
  it('shifts in O(1): only Q_k (and its copy) and P_{k−1}, P_k, P_{k+1} change, as the full rebuild', () => {
    const s = { ...presetState('fig2')!, k: null, d: [0, 0] as [number, number] };
    const model = buildModel({ ...s, mode: 'control' });
    const before = model.knotsAfter.slice();
    setMovedKnot(model, 4);
    expect(shiftKnot(model, 3, 0)).toEqual({ from: 4, count: 1 });
    shiftKnot(model, 0, 6);
    const changed = [...before.keys()].filter((i) => before[i] !== model.knotsAfter[i]);
    expect(changed).toEqual([4, 5, 6, 7, 8, 9]); // x, y of P_3, P_4, P_5 (slots 2, 3, 4)
    const full = buildModel({ ...s, mode: 'control', k: 4, d: [3, 6] });
    expectClose(model.knotsAfter, full.knotsAfter, 1e-12);
    expectClose(model.controlAfter, full.controlAfter, 1e-12);
    expect(full.knotsAfter[2 * 3 + 1]).toBeCloseTo(before[2 * 3 + 1]! + 4, 12); // 4/6 · 6
    setMovedKnot(model, 1);
    expect(shiftKnot(model, 1, 0)).toEqual({ from: 0, count: 2 });
  });

  it('knotsAfter(s) is mode-aware: the knot mode adds d to P_k, control mode spreads it (1, 4, 1)/6', () => {
    const s = presetState('fig2')!;
    const knot = knotsAfter({ ...s, k: 4, d: [0, 6] });
    const control = knotsAfter({ ...s, k: 4, d: [0, 6], mode: 'control' });
    expect(knot[2 * 3 + 1]! - s.knots[2 * 3 + 1]!).toBeCloseTo(6, 12);
    expect(knot[2 * 2 + 1]).toBe(s.knots[2 * 2 + 1]);
    expect(control[2 * 2 + 1]! - s.knots[2 * 2 + 1]!).toBeCloseTo(1, 12);
    expect(control[2 * 3 + 1]! - s.knots[2 * 3 + 1]!).toBeCloseTo(4, 12);
    expect(control[2 * 4 + 1]! - s.knots[2 * 4 + 1]!).toBeCloseTo(1, 12);
    expect(control[2 * 5 + 1]).toBe(s.knots[2 * 5 + 1]);
    expect(unsolvable({ ...s, k: 4, d: [0, 6], mode: 'control' })).toBeNull();
    expect(nFromKnotCount(s.knots.length / 2, 'open')).toBe(12);
  });
});
