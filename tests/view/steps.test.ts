import { performance } from 'node:perf_hooks';
import { afterEach, describe, expect, it } from 'vitest';
import { measure } from '../../src/view/steps.ts';

// Node's User Timing (the same Level 3 API as a browser's), as the window the widget is given.
const win = { performance } as unknown as Window;
const entries = (type: 'mark' | 'measure') =>
  performance.getEntriesByType(type).filter((e) => e.name.startsWith('knotshift:'));

afterEach(() => {
  performance.clearMeasures();
  performance.clearMarks();
});

// Issue 25, item 24: every mount added three measures that were never cleared (6,066 after
// 2,000 mounts).
describe('the load phases’ measures', () => {
  it('keep one entry per phase, the latest, however many loads there were', () => {
    for (let i = 0; i < 2000; i++) {
      const start = performance.now();
      for (const phase of ['parse', 'solve', 'draw'] as const) measure(win, phase, start);
    }
    const last = performance.now();
    const ms = measure(win, 'draw', last);
    expect(entries('measure').map((e) => e.name)).toEqual([
      'knotshift:parse',
      'knotshift:solve',
      'knotshift:draw',
    ]);
    const draw = performance.getEntriesByName('knotshift:draw', 'measure')[0]!;
    expect(draw.startTime).toBe(last);
    expect(draw.duration).toBeCloseTo(ms, 6);
    expect(entries('mark')).toEqual([]);
  });

  it('leave another page’s entries alone', () => {
    performance.mark('host:start');
    performance.measure('host:load', { start: 0, end: 1 });
    measure(win, 'parse', performance.now());
    measure(win, 'parse', performance.now());
    expect(performance.getEntriesByName('host:start', 'mark')).toHaveLength(1);
    expect(performance.getEntriesByName('host:load', 'measure')).toHaveLength(1);
    expect(performance.getEntriesByName('knotshift:parse', 'measure')).toHaveLength(1);
  });
});
