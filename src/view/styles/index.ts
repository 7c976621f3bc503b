import { windowOf } from '../dom.ts';
import app from './app.css?inline';
import figure from './figure.css?inline';
import legend from './legend.css?inline';
import print from './print.css?inline';
import tokens from './tokens.css?inline';
import toolbar from './toolbar.css?inline';

/**
 * The widget's own stylesheets (the figure and its toolbar), as text, in cascade order, tokens
 * first. Each other part brings its sheet with its chunk (adoptPartStyles); print's rules come
 * after every part's (they override the screen's). The page and each element adopt the same.
 */
export const WIDGET_CSS = [tokens, app, toolbar, figure, legend].join('\n');

// One sheet per document: a constructed sheet may only be adopted in the document it was made for.
const shared = new WeakMap<Document, CSSStyleSheet>();

/**
 * Adopts the widget's styles into a document or a shadow root as a constructable stylesheet, which
 * a strict `style-src 'self'` does not block (unlike `<style>` elements or style attributes). One
 * sheet object is shared by every root of the document.
 */
export function adoptStyles(target: Document | ShadowRoot, extra = ''): void {
  // A document has no owner document; a shadow root's is the document it lives in.
  const doc = target.ownerDocument ?? (target as Document);
  const { CSSStyleSheet } = windowOf(doc);
  let widget = shared.get(doc);
  if (!widget) {
    widget = new CSSStyleSheet();
    widget.replaceSync(WIDGET_CSS);
    shared.set(doc, widget);
  }
  const sheets = [widget];
  if (extra) {
    const sheet = new CSSStyleSheet();
    sheet.replaceSync(extra);
    sheets.push(sheet);
  }
  target.adoptedStyleSheets = [
    ...target.adoptedStyleSheets.filter((s) => !sheets.includes(s)),
    ...sheets,
  ];
  adoptPartStyles(target, print, PRINT_ORDER);
}

/** Print's place among the part sheets: after all of them. */
const PRINT_ORDER = 1000;

// A part's sheets, per document: one object per text, adopted by every root that shows the part.
const partSheets = new WeakMap<Document, Map<string, CSSStyleSheet>>();
/** Each part sheet's place in the part list. */
const sheetOrder = new WeakMap<CSSStyleSheet, number>();

/**
 * Adopts a part's stylesheet into the document or shadow root that holds `node`, after the
 * widget's sheet and before those of parts later in the list (`order`, the part's place in it):
 * a later part's rules win a tie, whatever order the chunks arrived in.
 */
export function adoptPartStyles(node: Node, css: string, order: number): void {
  const target = node.getRootNode() as Document | ShadowRoot;
  if (!('adoptedStyleSheets' in target)) return;
  const doc = target.ownerDocument ?? (target as Document);
  const { CSSStyleSheet } = windowOf(doc);
  let sheets = partSheets.get(doc);
  if (!sheets) {
    sheets = new Map();
    partSheets.set(doc, sheets);
  }
  let sheet = sheets.get(css);
  if (!sheet) {
    sheet = new CSSStyleSheet();
    sheet.replaceSync(css);
    sheets.set(css, sheet);
  }
  if (target.adoptedStyleSheets.includes(sheet)) return;
  sheetOrder.set(sheet, order);
  const list = [...target.adoptedStyleSheets];
  // Before the first part sheet of a later part; the others (widget, host) keep their places.
  const at = list.findIndex((s) => (sheetOrder.get(s) ?? -1) > order);
  list.splice(at < 0 ? list.length : at, 0, sheet);
  target.adoptedStyleSheets = list;
}
