// Kept apart from math.ts, whose MathML table only the parts that show formulas load.

/**
 * Formulas too wide for their column scroll sideways; a scrollable region must be reachable by
 * keyboard, so those (and only those) get a tab stop. Call after layout changes.
 */
export function focusOverflowingMath(root: ParentNode): void {
  for (const el of root.querySelectorAll<HTMLElement>('.ks-math')) {
    if (el.scrollWidth > el.clientWidth + 1) el.setAttribute('tabindex', '0');
    else el.removeAttribute('tabindex');
  }
}
