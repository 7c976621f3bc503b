/**
 * The window of the document the view draws into: an iframe's, an embedding page's or the CLI's
 * happy-dom window, never the global one (which may be another realm's, or absent in Node).
 */
export function windowOf(doc: Document): Window & typeof globalThis {
  const win = doc.defaultView;
  if (!win) throw new Error('The view needs a document with a window (defaultView) to draw in.');
  return win;
}
