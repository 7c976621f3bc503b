import { describe, expect, it } from 'vitest';
import { IDLE_TIMEOUT, idleWriter } from '../../src/view/idleWrite.ts';

/** A window whose idle callbacks run when the test says the page is idle. */
function idleWindow() {
  const queue = new Map<number, { fn: () => void; timeout: number | undefined }>();
  let id = 0;
  const win = {
    requestIdleCallback(fn: () => void, o?: { timeout?: number }) {
      queue.set(++id, { fn, timeout: o?.timeout });
      return id;
    },
    cancelIdleCallback(i: number) {
      queue.delete(i);
    },
  } as unknown as Window;
  const idle = () => {
    const due = [...queue.values()];
    queue.clear();
    for (const q of due) q.fn();
  };
  return {
    win,
    idle,
    queued: () => queue.size,
    timeouts: () => [...queue.values()].map((q) => q.timeout),
  };
}

describe('idleWriter: writes that wait for the page to be idle', () => {
  it('runs nothing at once, then only the newest of several writes', () => {
    const { win, idle, queued, timeouts } = idleWindow();
    const w = idleWriter(win, () => false);
    const done: number[] = [];
    for (const i of [1, 2, 3]) w.schedule(() => done.push(i));
    expect(done).toEqual([]);
    expect(queued()).toBe(1); // one callback for the three
    expect(timeouts()).toEqual([IDLE_TIMEOUT]);
    idle();
    expect(done).toEqual([3]);
    expect(w.pending).toBe(false);
    idle();
    expect(done).toEqual([3]);
  });

  it('waits while a gesture is on, and writes once it is over', () => {
    const { win, idle } = idleWindow();
    let busy = true;
    const w = idleWriter(win, () => busy);
    const done: string[] = [];
    w.schedule(() => done.push('a'));
    idle();
    idle();
    expect(done).toEqual([]);
    expect(w.pending).toBe(true);
    busy = false;
    idle();
    expect(done).toEqual(['a']);
  });

  it('flush writes what waits at once (the page goes away); cancel drops it', () => {
    const { win, idle, queued } = idleWindow();
    const w = idleWriter(win, () => true);
    const done: string[] = [];
    w.schedule(() => done.push('a'));
    w.flush();
    expect(done).toEqual(['a']);
    expect(queued()).toBe(0);
    w.schedule(() => done.push('b'));
    w.cancel();
    idle();
    w.flush();
    expect(done).toEqual(['a']);
  });
});
