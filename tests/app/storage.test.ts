import { describe, expect, it } from 'vitest';
import {
  CHECK_PAPER_KEY,
  DRAWN_KEY,
  loadCheckPaper,
  loadDrawTime,
  loadState,
  markOpening,
  OPENING_KEY,
  restorePlan,
  STORAGE_KEY,
  saveCheckPaper,
  saveDrawTime,
  saveState,
  unfinishedOpening,
} from '../../src/app/storage.ts';
import { stateToJson } from '../../src/formats/stateFile.ts';
import { STEP_KNOTS, TASK_BUDGET } from '../../src/model/limits.ts';
import { presetState } from '../../src/model/presets.ts';

/** A window with an in-memory localStorage; `fail` makes one of its operations throw. */
function fakeWindow(fail: 'none' | 'access' | 'set' | 'all' = 'none') {
  const data = new Map<string, string>();
  const refuse = () => {
    throw new DOMException('refused', fail === 'set' ? 'QuotaExceededError' : 'SecurityError');
  };
  const storage = {
    getItem: (k: string) => (fail === 'all' ? refuse() : (data.get(k) ?? null)),
    setItem: (k: string, v: string) =>
      fail === 'set' || fail === 'all' ? refuse() : data.set(k, v),
    removeItem: (k: string) => (fail === 'all' ? refuse() : data.delete(k)),
  };
  const win = {
    get localStorage() {
      if (fail === 'access') refuse();
      return storage;
    },
  } as unknown as Window;
  return { win, data };
}

describe('the page’s saved state', () => {
  it('round-trips a state exactly', () => {
    const { win } = fakeWindow();
    const s = presetState('fig3')!;
    expect(saveState(win, s)).toBe('saved');
    expect(loadState(win)).toEqual(s);
  });

  it('is absent, not an error, where storage is not allowed (a sandboxed iframe)', () => {
    for (const fail of ['access', 'all'] as const) {
      const { win } = fakeWindow(fail);
      expect(saveState(win, presetState('fig2')!)).toBe('unavailable');
      expect(loadState(win)).toBeNull();
    }
  });

  it('keeps the last state that fitted when the new one does not (storage full)', () => {
    const { win, data } = fakeWindow();
    saveState(win, presetState('fig2')!);
    const full = fakeWindow('set');
    full.data.set(STORAGE_KEY, data.get(STORAGE_KEY)!);
    expect(saveState(full.win, presetState('fig3')!)).toBe('full');
    expect(full.data.get(STORAGE_KEY)).toBe(data.get(STORAGE_KEY));
    expect(loadState(full.win)).toEqual(presetState('fig2'));
  });

  it('ignores what is stored when it is not a valid, drawable state, and leaves it', () => {
    const huge = {
      ...presetState('fig2')!,
      knots: presetState('fig2')!.knots.map((v) => v * 1e306),
    };
    for (const bad of [
      'not json',
      '{"__proto__":{"k":1},"format":"knotshift-state"}',
      stateToJson(presetState('fig2')!).replace('"version": 3', '"version": 99'),
      stateToJson(huge),
    ]) {
      const { win, data } = fakeWindow();
      data.set(STORAGE_KEY, bad);
      expect(loadState(win), bad.slice(0, 40)).toBeNull();
      expect(data.get(STORAGE_KEY)).toBe(bad);
      saveState(win, presetState('fig2')!); // the next save replaces it
      expect(loadState(win)).toEqual(presetState('fig2'));
    }
  });
});

describe('a big stored figure is drawn unasked only when it will be drawn in time', () => {
  it('small figures always; a big one after a finished, fast enough opening', () => {
    const fast = { knots: 100_000, ms: 300 };
    expect(restorePlan(STEP_KNOTS - 1, null, null)).toEqual({ ask: false });
    expect(restorePlan(STEP_KNOTS - 1, null, 50_000)).toEqual({ ask: false });
    expect(restorePlan(100_000, fast, null)).toEqual({ ask: false });
    expect(restorePlan(100_000, null, null)).toEqual({ ask: true, why: 'big' });
    expect(restorePlan(100_000, fast, 100_000)).toEqual({ ask: true, why: 'unfinished' });
    // The kept time scales with the knot count: 300 ms at 20,000 knots is 1.5 s at 100,000.
    expect(restorePlan(100_000, { knots: 20_000, ms: 300 }, null)).toEqual({
      ask: true,
      why: 'slow',
      ms: 1500,
    });
    expect(restorePlan(100_000, { knots: 100_000, ms: 0.75 * TASK_BUDGET }, null)).toEqual({
      ask: false,
    });
  });

  it('keeps the draw time of big figures and the mark of an opening, where storage allows', () => {
    const { win, data } = fakeWindow();
    saveDrawTime(win, { knots: 10, ms: 5 });
    expect(loadDrawTime(win)).toBeNull(); // small figures say little about big ones
    saveDrawTime(win, { knots: 100_000, ms: 812.5 });
    expect(loadDrawTime(win)).toEqual({ knots: 100_000, ms: 812.5 });
    expect(unfinishedOpening(win)).toBeNull();
    markOpening(win, 100_000);
    expect(unfinishedOpening(win)).toBe(100_000);
    markOpening(win, null);
    expect(unfinishedOpening(win)).toBeNull();
    for (const bad of ['nope', '{"knots": -1, "ms": 5}', '{"knots": 9, "ms": "5"}', 'null']) {
      data.set(DRAWN_KEY, bad);
      expect(loadDrawTime(win), bad).toBeNull();
    }
    data.set(OPENING_KEY, '1.5');
    expect(unfinishedOpening(win)).toBeNull();
    for (const fail of ['access', 'all', 'set'] as const) {
      const refused = fakeWindow(fail);
      saveDrawTime(refused.win, { knots: 100_000, ms: 1 });
      markOpening(refused.win, 100_000);
      expect(unfinishedOpening(refused.win)).toBeNull();
    }
  });
});

describe('the tables’ “check the paper” switch', () => {
  it('is off until turned on, remembered on, and removed when turned off', () => {
    const { win, data } = fakeWindow();
    expect(loadCheckPaper(win)).toBe(false);
    saveCheckPaper(win, true);
    expect(data.get(CHECK_PAPER_KEY)).toBe('1');
    expect(loadCheckPaper(win)).toBe(true);
    saveCheckPaper(win, false);
    expect(data.has(CHECK_PAPER_KEY)).toBe(false);
    expect(loadCheckPaper(win)).toBe(false);
  });

  it('is off, without throwing, where storage is refused', () => {
    for (const fail of ['access', 'set', 'all'] as const) {
      const { win } = fakeWindow(fail);
      expect(() => saveCheckPaper(win, true)).not.toThrow();
      expect(loadCheckPaper(win)).toBe(false);
    }
  });
});
