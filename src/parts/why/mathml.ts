// A small MathML writer for the why panel's formulas (page only). Not a TeX engine: formulas are
// written as calls, and plain strings are split into <mi>, <mn> and <mo> by character class only.

const NS = 'http://www.w3.org/1998/Math/MathML';

/** A formula part: a MathML element, or text to split into tokens. */
export type MPart = Element | string | number;

/** The MathML writer of one document. */
export interface MathWriter {
  /** A `<math>` element (display block when asked). */
  math(parts: MPart[], display?: boolean): Element;
  row(...parts: MPart[]): Element;
  /** `base` with a subscript. */
  sub(base: MPart, index: MPart): Element;
  /** `base` with a superscript. */
  sup(base: MPart, exp: MPart): Element;
  frac(top: MPart, bottom: MPart): Element;
  sqrt(...parts: MPart[]): Element;
  /** An operator (kept whole, e.g. '≈' or '⇒'). */
  op(text: string): Element;
  /** A number as written (a live value, with its true minus sign). */
  num(v: number | string): Element;
  /** An identifier kept whole (e.g. 'Δ' + 'Q' as one name). */
  id(text: string): Element;
  /** A matrix of parts, one array per row. */
  table(rows: MPart[][]): Element;
  /** Words inside a formula. */
  text(s: string): Element;
}

const DIGITS = /^[0-9.]+$/;
const LETTER = /^[\p{L}′]+$/u;

/** The MathML writer for `doc`. */
export function mathWriter(doc: Document): MathWriter {
  const el = (name: string, children: MPart[] = []) => {
    const e = doc.createElementNS(NS, name);
    for (const c of children) e.append(...tokens(c));
    return e;
  };
  const leaf = (name: string, text: string) => {
    const e = doc.createElementNS(NS, name);
    e.textContent = text;
    return e;
  };
  /** Splits text: runs of digits → <mn>, each letter (Δ with the next) → <mi>, the rest → <mo>. */
  function tokens(part: MPart): Element[] {
    if (typeof part === 'number') return [num(part)];
    if (typeof part !== 'string') return [part];
    const out: Element[] = [];
    const chars = [...part.replace(/ /g, '')];
    for (let j = 0; j < chars.length; j++) {
      const c = chars[j]!;
      if (DIGITS.test(c)) {
        let run = c;
        while (j + 1 < chars.length && DIGITS.test(chars[j + 1]!)) run += chars[++j]!;
        out.push(leaf('mn', run));
      } else if (LETTER.test(c)) {
        let name = c;
        if (c === 'Δ' && j + 1 < chars.length) name += chars[++j]!;
        while (j + 1 < chars.length && chars[j + 1] === '′') name += chars[++j]!;
        const mi = leaf('mi', name);
        if (name.startsWith('Δ')) mi.setAttribute('mathvariant', 'normal');
        out.push(mi);
      } else out.push(leaf('mo', c === '-' ? '−' : c));
    }
    return out;
  }
  function num(v: number | string): Element {
    const s = typeof v === 'number' ? String(v) : v;
    if (s.startsWith('-') || s.startsWith('−')) {
      const r = el('mrow');
      const minus = leaf('mo', '−');
      minus.setAttribute('form', 'prefix');
      r.append(minus, leaf('mn', s.slice(1)));
      return r;
    }
    return leaf('mn', s);
  }
  return {
    math(parts, display = false) {
      const m = el('math', [el('mrow', parts)]);
      if (display) m.setAttribute('display', 'block');
      return m;
    },
    row: (...parts) => el('mrow', parts),
    sub: (base, index) => el('msub', [el('mrow', [base]), el('mrow', [index])]),
    sup: (base, exp) => el('msup', [el('mrow', [base]), el('mrow', [exp])]),
    frac: (top, bottom) => el('mfrac', [el('mrow', [top]), el('mrow', [bottom])]),
    sqrt: (...parts) => el('msqrt', parts),
    op: (text) => leaf('mo', text),
    num,
    id: (text) => {
      const mi = leaf('mi', text);
      if ([...text].length > 1) mi.setAttribute('mathvariant', 'normal');
      return mi;
    },
    table: (rows) =>
      el(
        'mtable',
        rows.map((r) =>
          el(
            'mtr',
            r.map((c) => el('mtd', [c])),
          ),
        ),
      ),
    text: (s) => leaf('mtext', s),
  };
}
