/**
 * Every listener and observer a mounted widget adds outside its own elements, kept so that
 * `dispose` removes them all: a widget taken off a page leaves nothing behind.
 */
export class Listeners {
  private readonly cleanup: (() => void)[] = [];

  /** Adds `fn` for `type` events on `target` until dispose. */
  listen(target: EventTarget, type: string, fn: (e: Event) => void): void {
    target.addEventListener(type, fn);
    this.cleanup.push(() => target.removeEventListener(type, fn));
  }

  /** Calls `fn` whenever `element` changes size (and once now, if `now`), until dispose. */
  resize(element: Element, fn: () => void, now = false): void {
    const win = element.ownerDocument.defaultView;
    const Observer = win?.ResizeObserver;
    if (Observer) {
      const ro = new Observer(fn);
      ro.observe(element);
      this.cleanup.push(() => ro.disconnect());
    }
    if (now) fn();
  }

  /** Runs `fn` at dispose (a panel's destroy, a cancelled frame). */
  add(fn: () => void): void {
    this.cleanup.push(fn);
  }

  /** Removes every listener and observer, last added first. */
  dispose(): void {
    for (const fn of this.cleanup.splice(0).reverse()) fn();
  }
}

/**
 * Ends a shift however the pointer goes away: a pointercancel in `figure` (the figure's box, with
 * the drag overlays, where knot-{k} is drawn mid-drag), the window losing focus, the page hidden.
 * `end` is the controller's endShift (the one owner of a gesture).
 */
export function endShiftOnLeave(on: Listeners, figure: Element, end: () => void): void {
  const doc = figure.ownerDocument;
  const win = doc.defaultView;
  on.listen(figure, 'pointercancel', end);
  if (win) on.listen(win, 'blur', end);
  on.listen(doc, 'visibilitychange', () => {
    if (doc.visibilityState === 'hidden') end();
  });
}
