/**
 * Sets an attribute only when its value changes (null removes it). Writing the same value again
 * still queues a mutation record and invalidates the element: a drag frame writes only what moved.
 */
export function setAttr(el: Element, name: string, value: string | number | null): void {
  const v = value === null ? null : String(value);
  if (el.getAttribute(name) === v) return;
  if (v === null) el.removeAttribute(name);
  else el.setAttribute(name, v);
}
