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

let shared: CSSStyleSheet | null = null;

/**
 * Adopts the widget's styles into a document or a shadow root as a constructable stylesheet, which
 * a strict `style-src 'self'` does not block (unlike `<style>` elements or style attributes). One
 * sheet object is shared by every root of the document.
 */
export function adoptStyles(target: Document | ShadowRoot, extra = ''): void {
  if (!shared) {
    shared = new CSSStyleSheet();
    shared.replaceSync(WIDGET_CSS);
  }
  const sheets = [shared];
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
