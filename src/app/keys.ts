import type { Controller } from '../model/controller.ts';
import { hasMove } from '../model/model.ts';
import type { Listeners } from './listeners.ts';

/** Arrow keys move a focused knot this far (model units); with Shift ten times as far. */
export const STEP = 1;
export const BIG_STEP = 10;

/**
 * Keys on a focused knot: arrows move it (one whole move each), Enter commits, Escape resets.
 * A handled key goes no further than the knot: a host that acts on keys at the document (a
 * reveal.js deck turns the slide on arrows and opens its overview on Escape, ignoring
 * preventDefault) must not act on it too. `refocus` puts the focus back on the knot after the redraw.
 */
export function knotKeyHandler(
  controller: Controller,
  refocus: (k: number) => void,
  clearAlert: () => void,
): (k: number, event: KeyboardEvent) => void {
  return (k, event) => {
    const step = event.shiftKey ? BIG_STEP : STEP;
    const moves: Record<string, [number, number]> = {
      ArrowLeft: [-step, 0],
      ArrowRight: [step, 0],
      ArrowUp: [0, step],
      ArrowDown: [0, -step],
    };
    const mv = moves[event.key];
    if (mv && !event.ctrlKey && !event.metaKey && !event.altKey) {
      clearAlert();
      controller.shiftOnce(k, mv[0], mv[1]);
    } else if (event.key === 'Enter') controller.commit();
    else if (event.key === 'Escape' && hasMove(controller.model)) controller.reset();
    else return;
    event.preventDefault();
    event.stopPropagation();
    refocus(k);
  };
}

/** Ctrl+Z / Ctrl+Shift+Z / Ctrl+Y (⌘ on macOS), except in text fields, which have their own undo. */
export function shortcutHandler(
  controller: Controller,
  after: () => void = () => {},
): (event: KeyboardEvent) => void {
  return (event) => {
    const target = event.target as HTMLElement;
    if (target.closest?.('input, select, textarea')) return;
    if (!(event.ctrlKey || event.metaKey) || event.altKey) return;
    const key = event.key.toLowerCase();
    if (key === 'z' && !event.shiftKey) controller.undo();
    else if ((key === 'z' && event.shiftKey) || key === 'y') controller.redo();
    else return;
    after();
    event.preventDefault();
  };
}

/**
 * Undo and redo by keys on the widget's root; on the teaching page (`page`) also with nothing
 * focused, since the widget is the page. `after` runs after each (the figure refits if away).
 */
export function listenShortcuts(
  on: Listeners,
  root: HTMLElement,
  page: boolean,
  controller: Controller,
  after: () => void,
): void {
  const onShortcut = shortcutHandler(controller, after);
  const doc = root.ownerDocument;
  on.listen(root, 'keydown', (e) => onShortcut(e as KeyboardEvent));
  if (page)
    on.listen(doc, 'keydown', (e) => {
      if (e.target === doc.body || e.target === doc.documentElement) onShortcut(e as KeyboardEvent);
    });
}
