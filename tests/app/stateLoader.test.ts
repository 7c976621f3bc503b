// @vitest-environment happy-dom
import { beforeAll, describe, expect, it } from 'vitest';
import { mountApp } from '../../src/app/mount.ts';
import { parseStateJson, stateToJson } from '../../src/formats/stateFile.ts';
import { provideAllLangs } from '../../src/i18n/all.ts';
import { STEP_KNOTS } from '../../src/model/limits.ts';
import { presetState } from '../../src/model/presets.ts';
import { type AppState, sameState } from '../../src/model/state.ts';

beforeAll(() => provideAllLangs());

/** A closed wave of `count` knots with natural ends named (meaningless on a closed curve). */
function closedWave(count: number): AppState {
  const knots = new Float64Array(2 * count);
  for (let i = 0; i < count; i++) {
    knots[2 * i] = 100 * Math.cos((2 * Math.PI * i) / count);
    knots[2 * i + 1] = 100 * Math.sin((2 * Math.PI * i) / count);
  }
  return { curve: 'closed', knots, k: null, d: [0, 0] };
}

/** A state file of `s` with `"end": "natural"` written in, read back: the state and its note. */
function readWithEnd(s: AppState): { state: AppState; note: string } {
  const r = parseStateJson(stateToJson(s).replace('"end": "paper"', '"end": "natural"'));
  if (!r.ok || r.note === null) throw new Error('expected a state with a note');
  return { state: r.state, note: r.note };
}

// Issue 25, item 23: a state file of a closed curve with `end: natural` loaded silently and kept
// the meaningless end; now the end is dropped and its sentence is said once the figure is shown.
describe('a load with a note on what the reader left out', () => {
  const tick = () => new Promise((r) => setTimeout(r, 200));

  it('says it after the load, which clears the alert line (small state, at once)', () => {
    const root = document.createElement('div');
    document.body.append(root);
    const app = mountApp(root, presetState('fig2')!, { panels: new Set(['table1']) });
    const alert = () => root.querySelector('[data-testid="alert"]')?.textContent;
    app.alert('An older sentence.');
    const { state, note } = readWithEnd(presetState('fig3')!);
    app.load(state, null, note);
    expect(sameState(app.controller.state, presetState('fig3')!)).toBe(true);
    expect(app.controller.state.end).toBeUndefined();
    expect(alert()).toBe(note);
    // A load without a note says nothing, as before.
    app.load(presetState('fig2')!);
    expect(alert()).toBe('');
    app.destroy();
  });

  it('says it once a big state is shown, in its later task', async () => {
    const root = document.createElement('div');
    document.body.append(root);
    const app = mountApp(root, presetState('fig2')!, { panels: new Set(['table1']) });
    const alert = () => root.querySelector('[data-testid="alert"]')?.textContent;
    const { state, note } = readWithEnd(closedWave(STEP_KNOTS));
    app.load(state, null, note);
    expect(app.loading).toBe(state);
    await tick();
    expect(app.loading).toBeNull();
    expect(app.controller.state.curve).toBe('closed');
    expect(alert()).toBe(note);
    app.destroy();
  });
});
