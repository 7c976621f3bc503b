/**
 * The window of the document the view draws into: an iframe's, an embedding page's or the CLI's
 * happy-dom window, never the global one (which may be another realm's, or absent in Node).
 */
export function windowOf(doc: Document): Window & typeof globalThis {
  const win = doc.defaultView;
  if (!win) throw new Error('The view needs a document with a window (defaultView) to draw in.');
  return win;
}

/**
 * A new `tag` element of `doc`, typed by its tag, with a class (a string) or attributes (a
 * record) and its text when given: the view's one DOM builder.
 */
export function el<K extends keyof HTMLElementTagNameMap>(
  doc: Document,
  tag: K,
  attrs?: string | Readonly<Record<string, string>>,
  text?: string,
): HTMLElementTagNameMap[K] {
  const e = doc.createElement(tag);
  if (typeof attrs === 'string') {
    if (attrs) e.className = attrs;
  } else if (attrs) for (const [name, value] of Object.entries(attrs)) e.setAttribute(name, value);
  if (text) e.textContent = text;
  return e;
}
