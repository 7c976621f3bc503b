import type { BaseType, Selection } from 'd3-selection';

/**
 * Sets an attribute on each element of a selection only where its value changes. A drag frame
 * redraws the measured marks, which keep their places: unchanged attributes then cost nothing
 * (no style, layout or paint invalidation).
 */
export function setChanged<E extends BaseType, T>(
  sel: Selection<E, T, SVGGElement, unknown>,
  name: string,
  value: (d: T) => string,
): void {
  sel.each(function (d) {
    const el = this as Element;
    const v = value(d);
    if (el.getAttribute(name) !== v) el.setAttribute(name, v);
  });
}
