// @vitest-environment happy-dom
import { describe, expect, it, vi } from 'vitest';
import { jumpTo } from '../../src/app/jumpTo.ts';

/** An element whose top moves by 10 px at every read (parts above it still being laid out). */
function drifting(): { el: HTMLElement; scrolls: () => number } {
  const el = document.createElement('section');
  document.body.append(el);
  let top = 0;
  el.getBoundingClientRect = () => {
    top += 10;
    return { top, bottom: top, left: 0, right: 0, width: 0, height: 0, x: 0, y: top } as DOMRect;
  };
  const scroll = vi.fn();
  el.scrollIntoView = scroll;
  return { el, scrolls: () => scroll.mock.calls.length };
}

const frames = (n: number) =>
  new Promise<void>((done) => {
    const next = (left: number) =>
      left === 0 ? done() : requestAnimationFrame(() => next(left - 1));
    next(n);
  });

describe('jumpTo', () => {
  it('scrolls again while its target moves, for the frames asked', async () => {
    const a = drifting();
    jumpTo(a.el, 3);
    await frames(6);
    expect(a.scrolls()).toBe(4);
  });

  it('stops when a later jump is asked for: the last one is the one that scrolls', async () => {
    const a = drifting();
    const b = drifting();
    jumpTo(a.el, 10);
    await frames(1);
    const soFar = a.scrolls();
    jumpTo(b.el, 10);
    await frames(12);
    expect(a.scrolls()).toBe(soFar);
    expect(b.scrolls()).toBe(11);
  });

  it('stops at the person’s next wheel, touch, press or key: it would pull the page back under them', async () => {
    for (const input of [
      new WheelEvent('wheel', { deltaY: -100 }),
      new Event('touchstart'),
      new Event('pointerdown'),
      new KeyboardEvent('keydown', { key: 'PageUp' }),
    ]) {
      const a = drifting();
      jumpTo(a.el, 10);
      await frames(2);
      const soFar = a.scrolls();
      window.dispatchEvent(input);
      await frames(12);
      expect(a.scrolls(), input.type).toBe(soFar);
    }
  });
});
