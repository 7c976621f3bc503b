import type { PartHost } from '../parts/part.ts';
import { MAX_HEIGHT } from '../view/figure/scene.ts';
import type { Listeners } from './listeners.ts';

/** The lesson bar's height (its min-height in lesson.css, with its margin): kept clear. */
const LESSON_ROOM = 72;

/**
 * Presentation mode: a class on the root (app.css: sizes from CSS variables) and a figure drawn
 * at 1/scale of its box's width, then stretched to it, so labels, marks and lines grow alike.
 * Escape leaves it (not an Escape that closes a dialog, a field or the Layers menu). Returns the
 * setter; `byPerson` tells `onPresent`.
 */
export function presentation(
  root: HTMLElement,
  host: PartHost,
  on: Listeners,
  keys: EventTarget,
  onPresent?: (on: boolean) => void,
  /** Every change, however it came (the lesson's bar comes and goes with it). */
  changed?: (on: boolean) => void,
  /**
   * The figure box's width read before the parts were built (mount.ts): the first size, so that
   * the task that opens the widget does not lay out every part's new DOM to read it (issue 23).
   */
  openWidth?: number,
): (on: boolean, byPerson?: boolean) => void {
  const win = host.win;
  let present = false;
  const figureScale = (): number => {
    if (!present) return 1;
    // Read on the figure's box: a phone's column sets a smaller scale there (app.css).
    const box = host.layout.figure ?? root;
    const v = Number.parseFloat(win.getComputedStyle(box).getPropertyValue('--_present-scale'));
    return Number.isFinite(v) && v >= 1 ? v : 1;
  };
  const resize = (width?: number) => {
    const box = host.layout.figure;
    if (!host.figure || !box) return;
    const scale = figureScale();
    // On a projector the whole figure is on the first screen: as tall as the room under its top,
    // above the lesson's bar, held at the screen's bottom (lesson.css).
    const room = present
      ? (win.innerHeight - (box.getBoundingClientRect().top + win.scrollY) - 8 - LESSON_ROOM) /
        scale
      : MAX_HEIGHT;
    host.figure.resize(((present ? undefined : width) ?? (box.clientWidth || 600)) / scale, room);
  };
  const set = (value: boolean, byPerson = false) => {
    if (value === present) return;
    present = value;
    root.classList.toggle('ks-present', value);
    resize();
    changed?.(value);
    if (byPerson) onPresent?.(value);
  };
  if (host.layout.figure) {
    on.resize(host.layout.figure, () => resize());
    resize(openWidth || undefined);
  }
  on.listen(keys, 'keydown', (e) => {
    const key = e as KeyboardEvent;
    const from = key.target as Element | null;
    if (from?.closest?.('dialog, input, textarea, select, details')) return;
    if (present && key.key === 'Escape' && !key.defaultPrevented) set(false, true);
  });
  return set;
}
