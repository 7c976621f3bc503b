import { describe, expect, it } from 'vitest';
import { Redraw } from '../../src/app/redraw.ts';

/** A window whose animation frames run only when the test says so. */
function frames() {
  const queue = new Map<number, FrameRequestCallback>();
  let id = 0;
  const win = {
    requestAnimationFrame: (fn: FrameRequestCallback) => {
      queue.set(++id, fn);
      return id;
    },
    cancelAnimationFrame: (n: number) => queue.delete(n),
  } as unknown as Window;
  const run = () => {
    const due = [...queue.values()];
    queue.clear();
    for (const fn of due) fn(0);
  };
  return { win, run, waiting: () => queue.size };
}

function setup(total = 13) {
  const f = frames();
  const drawn: string[] = [];
  const redraw = new Redraw(
    f.win,
    { full: () => drawn.push('full'), frame: (from, count) => drawn.push(`${from}+${count}`) },
    () => total,
  );
  return { ...f, drawn, redraw };
}

describe('Redraw', () => {
  it('draws a full change at once and a run of shift steps once a frame', () => {
    const { redraw, drawn, run, waiting } = setup();
    redraw.change({ kind: 'full' });
    expect(drawn).toEqual(['full']);
    for (let i = 0; i < 5; i++) redraw.change({ kind: 'shift', from: 2, count: 8 });
    expect(waiting()).toBe(1);
    expect(drawn).toEqual(['full']);
    run();
    expect(drawn).toEqual(['full', '2+8']);
  });

  it('draws the whole curve when one frame saw two different windows', () => {
    const { redraw, drawn, run } = setup(13);
    redraw.change({ kind: 'shift', from: 0, count: 4 });
    redraw.change({ kind: 'shift', from: 5, count: 4 });
    run();
    expect(drawn).toEqual(['0+13']);
  });

  it('drops a pending frame when a full change (the end of a gesture) comes first, or on cancel', () => {
    const { redraw, drawn, run, waiting } = setup();
    redraw.change({ kind: 'shift', from: 1, count: 3 });
    redraw.change({ kind: 'full' });
    expect(waiting()).toBe(0);
    run();
    expect(drawn).toEqual(['full']);
    redraw.change({ kind: 'shift', from: 1, count: 3 });
    redraw.cancel();
    run();
    expect(drawn).toEqual(['full']);
  });
});
