import { windowOf } from '../dom.ts';
import app from './app.css?inline';
import figure from './figure.css?inline';
import legend from './legend.css?inline';
import panels from './panels.css?inline';
import plots from './plots.css?inline';
import print from './print.css?inline';
import tables from './tables.css?inline';
import tokens from './tokens.css?inline';
import toolbar from './toolbar.css?inline';

/**
 * Every stylesheet of the widget, as text, in cascade order: the tokens first, print last (its
 * rules override the screen's). The page and each element adopt the same rules.
 */
export const WIDGET_CSS = [tokens, app, toolbar, figure, legend, tables, plots, panels, print].join(
  '\n',
);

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
}
