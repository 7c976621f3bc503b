// Kept apart from math.ts, whose MathML table only the parts that show formulas load.

/**
 * Formulas too wide for their column scroll sideways; a scrollable region must be reachable by
 * keyboard, so those (and only those) get a tab stop. Call after layout changes.
 */
export function focusOverflowingMath(root: ParentNode): void {
  setStops([...root.querySelectorAll<HTMLElement>('.ks-math')]);
}

/**
 * The formulas' tab stops from their widths: every width read first, then only the changed tab
 * stops written (a write between two reads makes the next read lay the page out again: on
 * Fig. 2's first frame, three or four forced layouts of the whole page in one animation frame).
 */
function setStops(all: HTMLElement[]): void {
  const wide = all.map((el) => el.scrollWidth > el.clientWidth + 1);
  all.forEach((el, i) => {
    if (wide[i] === el.hasAttribute('tabindex')) return;
    if (wide[i]) el.setAttribute('tabindex', '0');
    else el.removeAttribute('tabindex');
  });
}

/**
 * Keeps `root`'s formulas' tab stops true. The trigger (call it after a render or a resize) has a
 * ResizeObserver look at every formula after the next layout, where the widths are known: no
 * layout forced for them (Fig. 2's first frame laid the page out once more for them, 19–40 ms),
 * and a formula's size changes are seen too. `cancel` stops.
 */
export function mathChecker(win: Window, root: ParentNode): (() => void) & { cancel(): void } {
  const RO = (win as Window & typeof globalThis).ResizeObserver;
  // No ResizeObserver (a DOM without layout): no widths to read.
  if (!RO) return Object.assign(() => {}, { cancel() {} });
  const observer = new RO((entries) => {
    setStops(entries.map((e) => e.target as HTMLElement).filter((el) => el.isConnected));
  });
  // Observing a formula anew gives one notification after the next layout, whatever changed in
  // it (its content rewritten, its column resized): every formula once a render, no layout forced.
  // In an animation frame, so a trigger from another ResizeObserver's callback (the page's
  // resize) does not observe within that delivery, which would wait for a frame that may not come.
  let frame = 0;
  const check = () => {
    if (frame) return;
    frame = win.requestAnimationFrame(() => {
      frame = 0;
      for (const el of root.querySelectorAll<HTMLElement>('.ks-math')) {
        observer.unobserve(el);
        observer.observe(el);
      }
    });
  };
  return Object.assign(check, {
    cancel: () => {
      win.cancelAnimationFrame(frame);
      observer.disconnect();
    },
  });
}
