import panels from './panels.css?inline';
import plots from './plots.css?inline';
import print from './print.css?inline';
import base from './style.css?inline';

/** Every stylesheet of the widget, as text: the page and each element adopt the same rules. */
export const WIDGET_CSS = [base, plots, panels, print].join('\n');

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
