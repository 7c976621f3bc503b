import { describe, expect, it } from 'vitest';
import { Controller, type Notice } from '../../src/model/controller.ts';
import { presetState } from '../../src/model/presets.ts';
import { cloneState, knotsAfter } from '../../src/model/state.ts';

// Issue 25 §1: while an exercise's question is open the state is held. Every edit of the person
// would change the hidden move or start from the moved curve (making the hidden Q′ the new "before"
// ×): each is refused with the hold's one sentence and leaves the state, and the history, as it was.

const REASON = 'Held: reveal or leave first.';

function held() {
  const c = new Controller(presetState('fig2')!);
  c.shiftOnce(3, 1, 0); // something to undo: Fig. 2's move kept, knot 3 moved
  c.setState(presetState('fig2')!); // the question's load (a state from outside)
  const notices: Notice[] = [];
  c.onNotice((n) => notices.push(n));
  let changes = 0;
  c.onChange(() => changes++);
  c.selected = 6;
  c.hold(REASON);
  return { c, notices, changes: () => changes };
}

const snapshot = (c: Controller) =>
  JSON.stringify({ ...cloneState(c.state), knots: [...c.state.knots] });

describe('Controller.hold', () => {
  const actions: [string, (c: Controller) => unknown][] = [
    ['commit (Keep this move, Enter)', (c) => c.commit()],
    ['reset (Escape)', (c) => c.reset()],
    ['undo (Ctrl+Z)', (c) => c.undo()],
    ['redo (Ctrl+Y)', (c) => c.redo()],
    ['a drag or an arrow key on the moved knot', (c) => c.shiftOnce(6, 0, 5)],
    ['a drag of another knot (would keep the move)', (c) => c.shiftOnce(2, 0, 5)],
    ['Curve: closed', (c) => c.setCurve('closed')],
    ['Drag: control points', (c) => c.setMode('control')],
    ['the knot count', (c) => c.setKnotCount(20)],
    ['Add knot', (c) => c.addKnot()],
    ['Add at end', (c) => c.addKnot('end')],
    ['a double click on the curve', (c) => c.insertOnSegment(3, 0.5)],
    ['Remove knot', (c) => c.removeSelected()],
    ['the end condition', (c) => c.setEnd('natural')],
    ['an example', (c) => c.loadPreset('circle')],
  ];
  for (const [name, act] of actions)
    it(`refuses ${name} with its sentence and changes nothing`, () => {
      const { c, notices, changes } = held();
      const before = snapshot(c);
      const hidden = knotsAfter(c.state);
      const canUndo = c.canUndo;
      act(c);
      expect(snapshot(c)).toBe(before);
      expect(c.shifting).toBeNull();
      expect(changes()).toBe(0);
      expect(c.canUndo).toBe(canUndo);
      expect(notices.at(-1)).toEqual({ kind: 'error', text: REASON });
      // The hidden after-curve is still only the after-curve: the before knots are not it.
      expect([...c.state.knots]).not.toEqual([...hidden]);
    });

  it('lets a state from outside through (the next question’s load), and lets go with null', () => {
    const { c } = held();
    expect(c.held).toBe(REASON);
    expect(c.setState(presetState('circle')!)).toBe(true);
    expect(c.state.curve).toBe('closed');
    c.hold(null);
    expect(c.held).toBeNull();
    c.commit();
    expect(c.state.k).toBeNull();
    c.undo();
    expect(c.state.k).toBe(2);
  });
});
