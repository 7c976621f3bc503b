import { describe, expect, it } from 'vitest';
import { Controller, type Notice } from '../../src/model/controller.ts';
import { presetState } from '../../src/model/presets.ts';
import { degreeOf, spacingOf } from '../../src/model/state.ts';

const fig2 = () => presetState('fig2')!;

/** A controller and the errors it said. */
function make(state = fig2()) {
  const c = new Controller(state);
  const errors: string[] = [];
  c.onNotice((n: Notice) => n.kind === 'error' && errors.push(n.text));
  return { c, errors };
}

// Issue 27: the degree and the spacing are choices of the controller's state, kept by edits
// and presets, recorded for undo.
describe('Controller: degree and spacing', () => {
  it('sets them keeping the knots and the move; undo and redo step through each change', () => {
    const { c } = make();
    const before = c.state;
    expect(c.setDegree(5)).toBe(true);
    expect(c.setSpacing('chord')).toBe(true);
    expect(c.state.degree).toBe(5);
    expect(c.state.spacing).toBe('chord');
    expect(c.state.k).toBe(before.k);
    expect(c.state.d).toEqual(before.d);
    expect(Array.from(c.state.knots)).toEqual(Array.from(before.knots));
    c.undo();
    expect(spacingOf(c.state)).toBe('uniform');
    expect(c.state.degree).toBe(5);
    c.undo();
    expect('degree' in c.state).toBe(false);
    c.redo();
    c.redo();
    expect(c.state.degree).toBe(5);
    expect(c.state.spacing).toBe('chord');
    // Back to the defaults: left out of the state again.
    c.setDegree(3);
    c.setSpacing('uniform');
    expect('degree' in c.state || 'spacing' in c.state).toBe(false);
  });

  it('edits, moves and presets keep them', () => {
    const { c } = make();
    c.setDegree(4);
    c.setSpacing('centripetal');
    c.shiftOnce(3, 1, 2);
    c.commit();
    c.addKnot('end');
    expect([c.state.degree, c.state.spacing]).toEqual([4, 'centripetal']);
    c.loadPreset('fig3');
    expect([c.state.degree, c.state.spacing]).toEqual([4, 'centripetal']);
  });

  it('refuses a degree the knots are too few for, and a count under it', () => {
    const { c, errors } = make();
    c.setKnotCount(5);
    expect(c.setDegree(5)).toBe(false);
    expect(errors.at(-1)).toBe('Degree 5 needs at least 6 knots; add a knot first.');
    expect(degreeOf(c.state)).toBe(3);
    c.setKnotCount(6);
    expect(c.setDegree(5)).toBe(true);
    expect(c.fewest).toBe(6);
    expect(c.setKnotCount(5)).toBe(false);
  });

  it('refuses chord spacing over equal neighbours, and control mode beyond the cubic', () => {
    const s = fig2();
    const knots = s.knots.slice();
    knots[2] = knots[0]!;
    knots[3] = knots[1]!;
    const { c, errors } = make({ curve: 'open', knots, k: null, d: [0, 0] });
    expect(c.setSpacing('chord')).toBe(false);
    expect(errors.at(-1)).toMatch(/P1 and P2 are the same point/);
    const m = make();
    m.c.setDegree(2);
    expect(m.c.setMode('control')).toBe(false);
    expect(m.errors.at(-1)).toMatch(/for the uniform cubic/);
    m.c.setDegree(3);
    expect(m.c.setMode('control')).toBe(true);
    expect(m.c.setDegree(4)).toBe(false);
  });
});
