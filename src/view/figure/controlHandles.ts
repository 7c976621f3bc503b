import { select } from 'd3-selection';
import type { Messages } from '../../i18n/index.ts';
import type { Model } from '../../model/model.ts';
import type { Marks } from './draw.ts';
import type { FigureHandlers } from './handlers.ts';

const fmt = (v: number) => v.toFixed(2);

/**
 * Control mode's keyboard handles: the hooked + marks `ctrl-after-{i}` of Q_1…Q_{n−1} (open) or
 * Q_0…Q_n (closed) are focusable buttons with the knots' keys (arrows move Q_i, Enter keeps,
 * Escape resets); the drag itself is the figure's one drag behaviour (Knots, nearestControl).
 * In knot mode, or read-only, the marks are plain marks again.
 */
export function drawControlHandles(
  marks: Marks,
  model: Model,
  hooked: number[],
  handlers: FigureHandlers,
  strings: Messages['figure'],
  helpId: string,
  interactive: boolean,
): void {
  const on = interactive && model.mode === 'control';
  const [lo, hi] = model.curve === 'open' ? [1, model.n - 1] : [0, model.n];
  const q = model.controlAfter;
  for (const i of hooked) {
    const el = marks.node('after', i);
    if (!el) continue;
    const handle = on && i >= lo && i <= hi;
    el.classList.toggle('ks-ctrl-handle', handle);
    const s = select(el);
    if (!handle) {
      if (el.hasAttribute('tabindex'))
        for (const a of [
          'tabindex',
          'role',
          'aria-roledescription',
          'aria-describedby',
          'aria-label',
        ])
          el.removeAttribute(a);
      s.on('keydown.ctrl', null).on('focus.ctrl', null);
      continue;
    }
    el.setAttribute('tabindex', '0');
    el.setAttribute('role', 'button');
    el.setAttribute('aria-roledescription', strings.controlRole);
    el.setAttribute('aria-describedby', helpId);
    el.setAttribute('aria-label', strings.control(i, fmt(q[2 * i]!), fmt(q[2 * i + 1]!)));
    s.on('keydown.ctrl', (event: KeyboardEvent) => handlers.keydown(i, event)).on(
      'focus.ctrl',
      () => handlers.focusKnot(i),
    );
  }
}
