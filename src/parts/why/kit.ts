import type { TeachMessages } from '../../i18n/index.ts';
import type { WhyNumbers } from '../../model/why.ts';
import { el } from '../../view/dom.ts';
import { type MathWriter, mathWriter } from './mathml.ts';

/** The panel's sentences (the `why` part of the teaching catalogue). */
export type WhyStrings = TeachMessages['why'];

/** A table cell: plain text, or [text, data-testid, data-value] for the tests to read. */
export type WhyCell = string | [string, string, number];

/** The little builders every step shares, bound to one document and one catalogue. */
export interface WhyKit {
  readonly doc: Document;
  readonly s: WhyStrings;
  readonly M: MathWriter;
  /** Appends a new `tag` (with class and text, if given) to `parent`. */
  add<K extends keyof HTMLElementTagNameMap>(
    parent: Element,
    tag: K,
    cls?: string,
    text?: string,
  ): HTMLElementTagNameMap[K];
  /** Appends a display formula built from MathML parts. */
  formula(parent: Element, ...parts: (Element | string | number)[]): void;
  /** A table with a caption, a header row and rows of cells (strings or [text, testid, value]). */
  table(
    parent: Element,
    caption: string,
    head: string[],
    rows: WhyCell[][],
    rowHooks?: [string, number][],
  ): HTMLTableElement;
  /** The curve line (closed or open, n, k) and its notes, above a step's numbers. */
  head(box: Element, w: WhyNumbers): void;
}

/** Binds the builders to `doc` (never the global document) and the strings `s`. */
export function whyKit(doc: Document, s: WhyStrings): WhyKit {
  const M = mathWriter(doc);
  const add = <K extends keyof HTMLElementTagNameMap>(
    parent: Element,
    tag: K,
    cls?: string,
    text?: string,
  ): HTMLElementTagNameMap[K] => {
    const e = el(doc, tag, cls, text);
    parent.append(e);
    return e;
  };
  return {
    doc,
    s,
    M,
    add,
    formula(parent, ...parts) {
      const box = add(parent, 'div', 'ks-why-math ks-math');
      box.append(M.math(parts, true));
    },
    table(parent, caption, head, rows, rowHooks) {
      const t = add(parent, 'table', 'ks-why-table');
      // It scrolls sideways where its column is narrow (a phone, beside the figure): the keys
      // scroll it once it has the focus.
      t.tabIndex = 0;
      add(t, 'caption', undefined, caption);
      const hr = add(add(t, 'thead'), 'tr');
      for (const h of head) add(hr, 'th', undefined, h).setAttribute('scope', 'col');
      const body = add(t, 'tbody');
      rows.forEach((r, j) => {
        const tr = add(body, 'tr');
        const hook = rowHooks?.[j];
        if (hook) {
          tr.setAttribute('data-testid', hook[0]);
          tr.setAttribute('data-value', String(hook[1]));
        }
        r.forEach((c, ci) => {
          const cell = add(tr, ci === 0 ? 'th' : 'td');
          if (ci === 0) cell.setAttribute('scope', 'row');
          if (typeof c === 'string') cell.textContent = c;
          else {
            cell.textContent = c[0];
            cell.setAttribute('data-testid', c[1]);
            cell.setAttribute('data-value', String(c[2]));
          }
        });
      });
      return t;
    },
    head(box, w) {
      add(box, 'p', 'ks-why-head', s.head(w.curve, w.n, w.k));
      if (w.assumedK) add(box, 'p', 'ks-why-note', s.assumedK(w.k));
      if (w.otherEnds) add(box, 'p', 'ks-why-note', s.otherEnds);
    },
  };
}

/** One step's live part: redrawn from the current curve's numbers on every render. */
export interface WhyStep {
  /** Replaces the step's numbers with those of `w`. */
  draw(w: WhyNumbers): void;
}
