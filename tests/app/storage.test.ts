import { describe, expect, it } from 'vitest';
import { loadState, STORAGE_KEY, saveState } from '../../src/app/storage.ts';
import { stateToJson } from '../../src/formats/stateFile.ts';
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
    expect(saveState(win, s)).toBe(true);
    expect(loadState(win)).toEqual(s);
  });

  it('is absent, not an error, where storage is not allowed (a sandboxed iframe)', () => {
    for (const fail of ['access', 'all'] as const) {
      const { win } = fakeWindow(fail);
      expect(saveState(win, presetState('fig2')!)).toBe(false);
      expect(loadState(win)).toBeNull();
    }
  });

  it('removes the older state when the new one does not fit', () => {
    const { win, data } = fakeWindow();
    saveState(win, presetState('fig2')!);
    const full = fakeWindow('set');
    full.data.set(STORAGE_KEY, data.get(STORAGE_KEY)!);
    expect(saveState(full.win, presetState('fig3')!)).toBe(false);
    expect(full.data.has(STORAGE_KEY)).toBe(false);
  });

  it('ignores what is stored when it is not a valid, drawable state, and leaves it', () => {
    const huge = {
      ...presetState('fig2')!,
      knots: presetState('fig2')!.knots.map((v) => v * 1e306),
    };
    for (const bad of [
      'not json',
      '{"__proto__":{"k":1},"format":"knotshift-state"}',
      stateToJson(presetState('fig2')!).replace('"version": 1', '"version": 99'),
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
