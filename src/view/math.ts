import mathml from 'virtual:knotshift-math';
import { windowOf } from './dom.ts';

const MATHML_NS = 'http://www.w3.org/1998/Math/MathML';

// Parsed once per TeX string; callers get deep clones, so a redraw never re-parses.
const parsed = new Map<string, Element>();

/** Whether the build-time table holds MathML for this TeX string. */
export function hasMath(tex: string): boolean {
  return Object.hasOwn(mathml, tex);
}

function parse(tex: string, doc: Document): Element {
  const cached = parsed.get(tex);
  if (cached) return cached;
  if (!hasMath(tex)) {
    throw new Error(
      `No MathML for TeX ${JSON.stringify(tex)}: add it to FORMULAS in src/model/formulas.ts ` +
        '(the build renders only the listed formulas and the errata).',
    );
  }
  // The table holds what is inside <semantics>; the TeX goes back in as its annotation (for copy,
  // and for screen readers that want it) as text, never parsed.
  const text = `<math xmlns="${MATHML_NS}"><semantics>${mathml[tex]!}<annotation encoding="application/x-tex"></annotation></semantics></math>`;
  // An XML parse keeps the MathML namespace without innerHTML and without an HTML sink.
  const xml = new (windowOf(doc).DOMParser)().parseFromString(text, 'application/xml');
  const root = xml.documentElement;
  if (
    xml.getElementsByTagName('parsererror').length > 0 ||
    root.namespaceURI !== MATHML_NS ||
    root.localName !== 'math'
  ) {
    throw new Error(`The MathML for TeX ${JSON.stringify(tex)} does not parse as one <math>`);
  }
  // The plugin strips them already; this keeps a strict CSP (no inline styles) whatever the table.
  for (const el of root.querySelectorAll('[style]')) el.removeAttribute('style');
  const annotation = root.querySelector('annotation');
  if (annotation) annotation.textContent = tex;
  parsed.set(tex, root);
  return root;
}

/** A new MathML `<math>` node for a TeX string from the build-time table; throws naming the TeX if absent. */
export function mathNode(tex: string, options: { display?: boolean; doc: Document }): Element {
  const { doc } = options;
  const node = doc.importNode(parse(tex, doc), true);
  if (options.display) node.setAttribute('display', 'block');
  return node;
}
