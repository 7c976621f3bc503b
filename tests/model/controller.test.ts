import { describe, expect, it } from 'vitest';
import { describeMove } from '../../src/model/announce.ts';
import { Controller } from '../../src/model/controller.ts';
import { presetState } from '../../src/model/presets.ts';
import { controlFromKnots, shiftMultipliers } from '../../src/spline/index.ts';
import { expectClose } from '../helpers.ts';

const fig2 = () => presetState('fig2')!;

describe('Controller', () => {
  it('builds the Fig. 2 move: after = before + m ΔP', () => {
    const c = new Controller(fig2());
    const m = shiftMultipliers(12, 6, 'open');
    const want = c.model.controlBefore.map((v, j) => v + m[j >> 1]! * (j % 2 === 0 ? 0 : 14));
    expectClose(c.model.controlAfter, want, 1e-12);
  });

  it('continues a move on the same knot and commits it when another knot is dragged', () => {
    const c = new Controller(fig2());
    const base = c.state.knots.slice();
    c.beginShift(6);
    c.shiftBy(1, 0);
    c.endShift();
    expect(c.state.d).toEqual([1, 14]);
    expect(Array.from(c.state.knots)).toEqual(Array.from(base)); // "before" unchanged
    c.beginShift(3);
    expect(c.state.k).toBe(6); // a press is no move: nothing is committed yet
    c.shiftBy(0, 2);
    expect(c.state.k).toBe(3);
    expect(c.state.knots[2 * 5 + 1]).toBe(base[2 * 5 + 1]! + 14); // knot 6 committed
    c.endShift();
    expectClose(c.model.controlAfter, controlFromKnots(c.model.knotsAfter, 'open'), 1e-12);
  });

  it('a press on a knot that never moves changes no state and records no undo step (issue 25)', () => {
    // Tap P_3 of Fig. 2: the paper's move of knot 6 must stay the move shown, not become "before".
    const c = new Controller(fig2());
    const changes: string[] = [];
    c.onChange((ch) => changes.push(ch.kind));
    const snapshot = () => JSON.stringify([...c.state.knots, c.state.k, ...c.state.d]);
    const s0 = snapshot();
    const after0 = c.model.controlAfter.slice();
    for (const k of [3, 6, 1]) {
      c.beginShift(k);
      expect(c.shifting).toBe(k);
      c.shiftBy(0, 0); // a pointer event that did not move
      c.endShift();
      expect(c.selected).toBe(k); // selected, as a click selects
      expect(snapshot()).toBe(s0);
      expect(c.state).toMatchObject({ k: 6, d: [0, 14] });
      expect(Array.from(c.model.controlAfter)).toEqual(Array.from(after0));
      expect(c.canUndo).toBe(false);
      expect(c.canRedo).toBe(false);
    }
    expect(changes.every((kind) => kind === 'full')).toBe(true);
    // A real move afterwards is one undo step back to the paper's move.
    c.beginShift(3);
    c.shiftBy(0, 1);
    c.endShift();
    expect(c.state.k).toBe(3);
    c.undo();
    expect(snapshot()).toBe(s0);
  });

  it('selecting a knot (focus, keyboard) changes no state; a reset move stays reset on a press', () => {
    const c = new Controller(fig2());
    const s0 = JSON.stringify(c.state, (_, v) => (v instanceof Float64Array ? [...v] : v));
    c.selected = 4; // what a focus does
    expect(JSON.stringify(c.state, (_, v) => (v instanceof Float64Array ? [...v] : v))).toBe(s0);
    c.reset();
    const undoable = c.canUndo;
    c.beginShift(8);
    c.endShift();
    expect(c.state).toMatchObject({ k: 6, d: [0, 0] });
    expect(c.canUndo).toBe(undoable);
  });

  it('undoes and redoes gestures, commits and resets', () => {
    const c = new Controller(fig2());
    const s0 = JSON.stringify([...c.state.knots, c.state.k, ...c.state.d]);
    c.shiftOnce(6, 0, 5);
    expect(c.state.d).toEqual([0, 19]);
    c.reset();
    expect(c.state.d).toEqual([0, 0]);
    c.undo();
    expect(c.state.d).toEqual([0, 19]);
    c.undo();
    expect(JSON.stringify([...c.state.knots, c.state.k, ...c.state.d])).toBe(s0);
    expect(c.canUndo).toBe(false);
    c.redo();
    c.redo();
    expect(c.state.d).toEqual([0, 0]);
    c.commit(); // nothing moved: no commit, no empty undo step
    expect(c.state.k).toBe(6);
    c.shiftOnce(6, 1, 0);
    c.commit();
    expect(c.state.k).toBeNull();
  });

  it('adds, removes and resamples knots, enforcing the minimum with a message', () => {
    const c = new Controller(fig2());
    const notes: string[] = [];
    c.onNotice((n) => notes.push(n.text));
    c.selected = 3;
    c.addKnot();
    expect(c.state.knots.length / 2).toBe(12);
    expect(c.selected).toBe(4);
    c.removeSelected();
    expect(c.state.knots.length / 2).toBe(11);
    c.setKnotCount(2);
    c.selected = 1;
    expect(c.removeSelected()).toBe(false);
    expect(notes.at(-1)).toMatch(/at least 2 knots/);
    expect(c.setCurve('closed')).toBe(false);
    expect(notes.at(-1)).toMatch(/closed curve needs at least 3 knots/);
    expect(c.setKnotCount(1.5)).toBe(false);
  });

  it('switches open and closed with the same knots', () => {
    const c = new Controller(fig2());
    c.setCurve('closed');
    expect(c.state.curve).toBe('closed');
    expect(c.model.n).toBe(10);
    expect(c.state.k).toBeNull();
  });

  it('rejects an invalid state and keeps the current one', () => {
    const c = new Controller(fig2());
    const before = c.state;
    const model = c.model;
    const notes: string[] = [];
    c.onNotice((n) => notes.push(n.text));
    expect(
      c.setState({
        curve: 'open',
        knots: Float64Array.from([0, Number.NaN, 1, 1]),
        k: null,
        d: [0, 0],
      }),
    ).toBe(false);
    expect(c.model).toBe(model);
    expect(c.state).toEqual(before);
    expect(notes[0]).toMatch(/finite numbers/);
  });

  it('claims only what this curve shows: no √3 at an end, no wrap, no missing third segment', () => {
    const end = new Controller({
      curve: 'open',
      knots: Float64Array.from([0, 0, 10, 5, 20, 0]),
      k: 1,
      d: [0, 10],
    });
    const text = describeMove(end.model);
    expect(text).not.toContain('√3');
    expect(text).toMatch(/1\.2\d\d times as far/);
    expect(text).not.toMatch(/\+1\.2/); // Q_0 only copies Q_1: not a neighbour
    expect(text).not.toContain('third segment');
    const tri = new Controller({
      curve: 'closed',
      knots: Float64Array.from([0, 0, 10, 0, 5, 8]),
      k: 0,
      d: [1, 0],
    });
    const t = describeMove(tri.model);
    expect(t).toMatch(/Neighbours: −0\.333 —/); // one step: the loop meets itself after that
    expect(t).not.toContain('third segment');
  });

  it('describes the move in words and numbers', () => {
    const c = new Controller(fig2());
    expect(describeMove(c.model)).toMatch(
      /^Knot 6 moved 14\.00 units; its control point moved 24\.25 units, about √3 times \(1\.732\)\. Neighbours: −0\.464, \+0\.124, −0\.033 — each about −0\.268 times the last\./,
    );
    expect(describeMove(c.model)).toMatch(
      /third segment away \(segment 8\) the curve moved at most 3\.7%/,
    );
  });

  describe('says what it commits and never leaves stale words (issue 10, defects 4 and 7)', () => {
    /** The controller with its status line as the page shows it (the last status posted). */
    const withStatus = () => {
      const c = new Controller(fig2());
      const status = { text: '' };
      c.onNotice((n) => {
        if (n.kind === 'status') status.text = n.text;
      });
      return { c, status };
    };

    it('grabbing another knot keeps the move in words, and one Undo brings it back', () => {
      const { c, status } = withStatus();
      const pending = c.state;
      c.beginShift(3);
      expect(status.text).toBe(''); // a press only selects: nothing kept yet
      c.shiftBy(0, 2);
      expect(status.text).toBe(
        'Kept the move of knot 6 by (0, 14) as the new “before”; Undo brings it back.',
      );
      c.endShift();
      expect(status.text).toMatch(/^Kept the move of knot 6/); // the release does not wipe it
      c.undo();
      expect(c.state.k).toBe(6);
      expect(c.state.d).toEqual([0, 14]);
      expect(Array.from(c.state.knots)).toEqual(Array.from(pending.knots));
    });

    it('switching open/closed and adding a knot say they kept the move; Undo brings it back', () => {
      for (const act of [
        (c: Controller) => c.setCurve('closed'),
        (c: Controller) => c.addKnot(),
        (c: Controller) => c.setKnotCount(9),
        (c: Controller) => c.insertOnSegment(2, 0.5),
      ]) {
        const { c, status } = withStatus();
        act(c);
        expect(status.text).toMatch(/^Kept the move of knot 6 by \(0, 14\) as the new “before”/);
        c.undo();
        expect(c.state.k).toBe(6);
        expect(c.state.d).toEqual([0, 14]);
      }
    });

    it('keeps the same physical knot selected across open/closed', () => {
      const { c, status } = withStatus();
      c.commit();
      c.selected = 4; // P_4 of the open curve: the fourth knot, array slot 3
      const [x, y] = [c.state.knots[6], c.state.knots[7]];
      c.setCurve('closed');
      expect(c.selected).toBe(3); // the closed curve numbers the same knot P_3
      expect(status.text).toBe('Switched to a closed curve through the same knots.');
      const slot = c.selected! - 0;
      expect([c.state.knots[2 * slot], c.state.knots[2 * slot + 1]]).toEqual([x, y]);
      c.setCurve('open');
      expect(c.selected).toBe(4);
    });

    it('an edit replaces the last edit’s words: no “Removed knot 7” after a resample', () => {
      const { c, status } = withStatus();
      c.commit();
      c.selected = 7;
      c.removeSelected();
      expect(status.text).toBe('Removed knot 7.');
      for (const count of [5, 3, 2]) {
        c.setKnotCount(count);
        expect(status.text).toBe(`Resampled the curve with ${count} knots.`);
      }
      c.shiftOnce(1, 0, 1);
      c.undo();
      expect(status.text).toBe('');
    });
  });
});

describe('Controller in control mode', () => {
  it('switches the mode as a new state, committing the move in progress and saying so', () => {
    const c = new Controller(fig2());
    const said: string[] = [];
    c.onNotice((n) => said.push(n.text));
    const after = c.model.knotsAfter.slice();
    expect(c.setMode('control')).toBe(true);
    expect(c.state.mode).toBe('control');
    expect(c.state.k).toBeNull();
    expectClose(c.state.knots, after, 1e-12); // the knot move was kept
    expect(said.at(-1)).toMatch(/Kept the move of knot 6 .* Now dragging control points/);
    expect(c.setMode('control')).toBe(false);
    c.undo();
    expect(c.state.mode).toBeUndefined();
    expect(c.state.k).toBe(6);
    c.redo();
    expect(c.state.mode).toBe('control');
  });

  it('drags Q_k: the knots follow (1, 4, 1)/6, undo brings the knots back, edits keep the mode', () => {
    const c = new Controller({ ...fig2(), k: null, d: [0, 0], mode: 'control' });
    const base = c.state.knots.slice();
    c.beginShift(4);
    c.shiftBy(0, 3);
    c.shiftBy(0, 3);
    c.endShift();
    expect(c.state).toMatchObject({ k: 4, d: [0, 6], mode: 'control' });
    const dy = (slot: number) => c.model.knotsAfter[2 * slot + 1]! - base[2 * slot + 1]!;
    expect([dy(1), dy(2), dy(3), dy(4), dy(5)].map((v) => Math.round(v * 1e9) / 1e9)).toEqual([
      0, 1, 4, 1, 0,
    ]);
    // Another control point: the move of Q_4 is kept, in words of a control point.
    const said: string[] = [];
    c.onNotice((n) => said.push(n.text));
    c.shiftOnce(8, 1, 0);
    expect(said[0]).toMatch(/control point Q4 by \(0, 6\)/);
    expect(c.state.knots[2 * 3 + 1]).toBeCloseTo(base[2 * 3 + 1]! + 4, 12);
    c.undo();
    expect(c.state).toMatchObject({ k: 4, d: [0, 6], mode: 'control' });
    c.addKnot('end');
    expect(c.state.mode).toBe('control');
    c.setCurve('closed');
    expect(c.state.mode).toBe('control');
  });
});

describe('Controller: the end condition and the comparison (issue 11)', () => {
  it('setEnd keeps the knots and the move, solves with the new ends, and is one undo step', () => {
    const c = new Controller(fig2());
    const knots = Array.from(c.state.knots);
    expect(c.setEnd('natural')).toBe(true);
    expect(c.state).toMatchObject({ k: 6, d: [0, 14], end: 'natural' });
    expect(Array.from(c.state.knots)).toEqual(knots);
    expectClose(
      c.model.controlBefore,
      controlFromKnots(c.state.knots, 'open', undefined, 'natural'),
      1e-12,
    );
    expectClose(c.model.exact!.m, shiftMultipliers(12, 6, 'open', undefined, 'natural'), 1e-15);
    expect(c.model.paper).toBeNull(); // the paper's formulas are for its own ends
    expect(c.model.printed).toBeNull();
    c.undo();
    expect('end' in c.state).toBe(false);
    expect(c.model.printed).not.toBeNull();
  });

  it('edits, Reset, open ↔ closed and presets keep the end and the comparison', () => {
    const c = new Controller(fig2());
    c.setEnd('not-a-knot');
    c.setCompare('catmull-rom');
    c.reset();
    c.setKnotCount(9);
    c.addKnot('end');
    c.setCurve('closed');
    c.setCurve('open');
    c.loadPreset('fig2');
    expect(c.state).toMatchObject({ end: 'not-a-knot', compare: 'catmull-rom', k: 6 });
  });

  it('refuses not-a-knot below 4 knots, and edits that would go below, saying why', () => {
    const notes: string[] = [];
    const c = new Controller({
      curve: 'open',
      knots: Float64Array.from([0, 0, 10, 5, 20, 0]),
      k: null,
      d: [0, 0],
    });
    c.onNotice((n) => notes.push(n.text));
    expect(c.setEnd('not-a-knot')).toBe(false);
    expect(notes.at(-1)).toMatch(/not-a-knot end condition needs at least 4 knots/);
    expect('end' in c.state).toBe(false);
    c.addKnot('end');
    expect(c.setEnd('not-a-knot')).toBe(true);
    expect(c.removeSelected()).toBe(false); // nothing selected
    c.selected = 2;
    expect(c.removeSelected()).toBe(false);
    expect(c.state.knots.length / 2).toBe(4);
    expect(c.setKnotCount(3)).toBe(false);
  });
});

describe('Controller: closed → open with an end condition the curve is too short for', () => {
  it('switches with the paper’s ends and says so (the Ends menu is hidden on a closed curve)', () => {
    const notes: string[] = [];
    const c = new Controller({
      curve: 'closed',
      knots: Float64Array.from([0, 0, 10, 0, 0, 10]),
      k: null,
      d: [0, 0],
      end: 'not-a-knot',
    });
    c.onNotice((n) => notes.push(n.text));
    expect(c.setCurve('open')).toBe(true);
    expect(c.state.curve).toBe('open');
    expect('end' in c.state).toBe(false);
    expect(notes.at(-1)).toMatch(/End condition: paper's \(Q₀ = Q₁\)\./);
  });
});
