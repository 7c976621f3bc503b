import { describe, expect, it } from 'vitest';
import { knotKeyHandler, STEP } from '../../src/app/keys.ts';
import { Controller } from '../../src/model/controller.ts';
import { presetState } from '../../src/model/presets.ts';

/** A keydown as the knot sees it, recording what the handler did with it. */
function key(k: string) {
  const seen = { prevented: false, stopped: false };
  const event = {
    key: k,
    shiftKey: false,
    ctrlKey: false,
    metaKey: false,
    altKey: false,
    preventDefault: () => {
      seen.prevented = true;
    },
    stopPropagation: () => {
      seen.stopped = true;
    },
  } as unknown as KeyboardEvent;
  return { event, seen };
}

describe('knotKeyHandler', () => {
  const setup = () => {
    const c = new Controller(presetState('fig2')!);
    c.reset();
    const focused: number[] = [];
    return {
      c,
      focused,
      onKey: knotKeyHandler(
        c,
        (k) => focused.push(k),
        () => {},
      ),
    };
  };

  it('moves the knot on an arrow and keeps the key from the host (a slide deck turns slides on arrows)', () => {
    const { c, focused, onKey } = setup();
    const y0 = c.state.knots[2 * 6 + 1]!;
    for (const name of ['ArrowUp', 'ArrowRight', 'Escape', 'Enter']) {
      const { event, seen } = key(name);
      onKey(6, event);
      expect(seen, name).toEqual({ prevented: true, stopped: true });
      if (name === 'ArrowUp') expect(c.state.d).toEqual([0, STEP]);
      if (name === 'Escape') expect(c.state.d).toEqual([0, 0]);
    }
    expect(c.state.knots[2 * 6 + 1]).toBe(y0);
    expect(focused).toEqual([6, 6, 6, 6]);
  });

  it('lets every other key through to the host untouched', () => {
    const { c, focused, onKey } = setup();
    for (const name of ['a', 'Tab', 'PageDown', ' ']) {
      const { event, seen } = key(name);
      onKey(6, event);
      expect(seen, name).toEqual({ prevented: false, stopped: false });
    }
    expect(c.state.d).toEqual([0, 0]);
    expect(focused).toEqual([]);
  });
});
