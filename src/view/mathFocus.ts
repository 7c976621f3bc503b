// Kept apart from math.ts, whose MathML table only the parts that show formulas load.

/**
 * Formulas too wide for their column scroll sideways; a scrollable region must be reachable by
 * keyboard, so those (and only those) get a tab stop. Call after layout changes.
 */
export function focusOverflowingMath(root: ParentNode): void {
  // Every width read first, then only the changed tab stops written: a write between two reads
  // makes the next read lay the page out again (on Fig. 2's first frame, three or four forced
  // layouts of the whole page in one animation frame).
  const all = [...root.querySelectorAll<HTMLElement>('.ks-math')];
  const wide = all.map((el) => el.scrollWidth > el.clientWidth + 1);
  all.forEach((el, i) => {
    if (wide[i] === el.hasAttribute('tabindex')) return;
    if (wide[i]) el.setAttribute('tabindex', '0');
    else el.removeAttribute('tabindex');
  });
}

/**
 * Checks `root`'s formulas once a frame at most: which overflow needs a layout, read in the next
 * frame, where the browser lays out anyway, not forced in the task that rendered (100,000 knots:
 * about 0.6 s). Returns the trigger, with `cancel` for a frame still waiting.
 */
export function mathChecker(win: Window, root: ParentNode): (() => void) & { cancel(): void } {
  let frame = 0;
  const check = () => {
    if (frame) return;
    frame = win.requestAnimationFrame(() => {
      frame = 0;
      focusOverflowingMath(root);
    });
  };
  return Object.assign(check, { cancel: () => win.cancelAnimationFrame(frame) });
}
