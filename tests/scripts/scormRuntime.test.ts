import { describe, expect, it } from 'vitest';
import { findApi } from '../../scripts/scorm/runtime.ts';

// The SCORM 1.2 API search of the package's launch page: the window and its parents (an LMS puts
// the SCO in a frame, often a few deep), then the opener and its parents (a popup).

type Win = { API?: object; parent: Win; opener: Win | null };
const win = (parent: Win | null, api?: object, opener: Win | null = null): Win => {
  const w = { opener } as Win;
  w.parent = parent ?? w;
  if (api) w.API = api;
  return w;
};
const find = (w: Win) => findApi(w as unknown as Window);

describe('findApi', () => {
  it('finds the API in this window or a parent, the nearest first', () => {
    const api = { name: 'lms' };
    const top = win(null, api);
    const sco = win(win(win(top)));
    expect(find(sco)).toBe(api);
    const near = { name: 'near' };
    expect(find(win(win(top, near)))).toBe(near);
  });

  it('then through the opener (a popup) and its parents; none: null', () => {
    const api = { name: 'lms' };
    const opener = win(win(null, api));
    expect(find(win(null, undefined, opener))).toBe(api);
    expect(find(win(win(null)))).toBe(null);
  });

  it('stops at a window it may not read (another origin) instead of throwing', () => {
    const foreign = {} as Win;
    Object.defineProperty(foreign, 'API', {
      get() {
        throw new DOMException('Blocked a frame', 'SecurityError');
      },
    });
    foreign.parent = foreign;
    expect(find(win(foreign))).toBe(null);
  });
});
