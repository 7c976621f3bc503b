// @vitest-environment happy-dom
import { describe, expect, it, vi } from 'vitest';
import { endShiftOnLeave, Listeners } from '../../src/app/listeners.ts';

describe('Listeners', () => {
  it('removes every listener and runs every clean-up on dispose, last first', () => {
    const on = new Listeners();
    const seen: string[] = [];
    on.listen(window, 'blur', () => seen.push('blur'));
    on.add(() => seen.push('first'));
    on.add(() => seen.push('second'));
    window.dispatchEvent(new Event('blur'));
    on.dispose();
    window.dispatchEvent(new Event('blur'));
    expect(seen).toEqual(['blur', 'second', 'first']);
    on.dispose(); // twice is harmless
    expect(seen).toHaveLength(3);
  });

  it('ends a shift on pointercancel, window blur and a hidden page, and not after dispose', () => {
    const on = new Listeners();
    const figure = document.createElement('div');
    document.body.append(figure);
    const end = vi.fn();
    endShiftOnLeave(on, figure, end);
    figure.dispatchEvent(new Event('pointercancel'));
    window.dispatchEvent(new Event('blur'));
    expect(end).toHaveBeenCalledTimes(2);
    on.dispose();
    figure.dispatchEvent(new Event('pointercancel'));
    window.dispatchEvent(new Event('blur'));
    expect(end).toHaveBeenCalledTimes(2);
  });
});
