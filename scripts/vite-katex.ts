import { fileURLToPath } from 'node:url';
import katex from 'katex';
import type { Plugin } from 'vite';
import { TEX_SOURCES } from '../src/model/texSources.ts';

/** The id the page imports the MathML table from: `import mathml from 'virtual:knotshift-math'`. */
export const MATH_MODULE_ID = 'virtual:knotshift-math';

// The `\0` prefix is Rollup's convention for virtual modules: no other plugin tries to read it.
const RESOLVED_ID = `\0${MATH_MODULE_ID}`;

// KaTeX wraps its MathML in <span class="katex">; the page wants the bare <math> element.
const WRAPPED = /^<span class="katex">(<math[\s\S]*<\/math>)<\/span>$/;

// A minus right after an operator or an opening fence, as in `(-1/17)` or `\approx -0.268`.
const MINUS_AFTER_MO = /(<mo(?: [^>]*)?>([^<]*)<\/mo>)<mo>−<\/mo>/g;
const CLOSING = new Set([')', ']', '}', '|', '‖', '⟩']);

/**
 * Marks unary minus signs `form="prefix"`. KaTeX leaves them as plain `<mo>`, and MathML Core
 * spaces an `<mo>` that is not first in its row as a binary operator: "( − 1/17)". After a
 * closing fence the minus is binary, `(1 − t)` stays as it is.
 */
export function markPrefixMinus(mathml: string): string {
  return mathml.replace(MINUS_AFTER_MO, (all, previous: string, op: string) =>
    CLOSING.has(op) ? all : `${previous}<mo form="prefix">−</mo>`,
  );
}

/**
 * One TeX string as a bare MathML `<math>` element, rendered by KaTeX; throws naming the TeX if
 * KaTeX cannot parse it. Inline `style` attributes are dropped so the page runs under a strict CSP.
 */
export function renderMathML(tex: string): string {
  let html: string;
  try {
    html = katex.renderToString(tex, { output: 'mathml', throwOnError: true, strict: 'error' });
  } catch (error) {
    const why = error instanceof Error ? error.message : String(error);
    throw new Error(`KaTeX cannot render ${JSON.stringify(tex)}: ${why}`, { cause: error });
  }
  const math = WRAPPED.exec(html)?.[1];
  if (math === undefined) {
    throw new Error(`KaTeX output for ${JSON.stringify(tex)} is not a single <math> element`);
  }
  // KaTeX escapes `"` in attribute values, so a style value never contains one.
  return markPrefixMinus(math.replace(/\sstyle="[^"]*"/g, ''));
}

// What every rendered formula is wrapped in: the <math> and <semantics> elements, and the TeX
// itself as an annotation after the presentation MathML.
const OUTER =
  /^<math xmlns="http:\/\/www\.w3\.org\/1998\/Math\/MathML"><semantics>([\s\S]*)<annotation encoding="application\/x-tex">[\s\S]*<\/annotation><\/semantics><\/math>$/;

/**
 * The table the virtual module exports: each TeX string mapped to the inside of its MathML's
 * `<semantics>`, without the `<math>` and `<semantics>` around it and without the TeX annotation,
 * which src/view/math.ts puts back from the table's key (the TeX went into the bundle twice).
 */
export function renderTable(sources: readonly string[]): Record<string, string> {
  const table: Record<string, string> = {};
  for (const tex of sources) {
    const math = renderMathML(tex);
    const inner = OUTER.exec(math)?.[1];
    if (inner === undefined)
      throw new Error(`KaTeX output for ${JSON.stringify(tex)} is not <math><semantics>…`);
    table[tex] = inner;
  }
  return table;
}

const FORMULAS_MODULE = fileURLToPath(new URL('../src/model/texSources.ts', import.meta.url));

/**
 * The virtual module's code. For the page's own formulas (`fromFormulas`) the TeX keys are not
 * written out again: the module imports TEX_SOURCES, whose strings the bundle holds anyway (the
 * formulas and the errata), and pairs them with the MathML in the same order.
 */
export function tableModule(sources: readonly string[], fromFormulas: boolean): string {
  const table = renderTable(sources);
  if (!fromFormulas)
    return `export const mathml = ${JSON.stringify(table, null, 1)};\nexport default mathml;\n`;
  const inner = JSON.stringify(
    sources.map((tex) => table[tex]!),
    null,
    1,
  );
  return (
    `import { TEX_SOURCES } from ${JSON.stringify(FORMULAS_MODULE)};\n` +
    `const inner = ${inner};\n` +
    'export const mathml = Object.fromEntries(TEX_SOURCES.map((tex, i) => [tex, inner[i]]));\n' +
    'export default mathml;\n'
  );
}

/** Options of `knotshiftMath`. */
export interface KnotshiftMathOptions {
  /** The TeX strings to render; defaults to `TEX_SOURCES` (page formulas and errata). */
  sources?: readonly string[];
}

/**
 * Vite plugin serving `virtual:knotshift-math`, a TeX → MathML table rendered at build time, so
 * KaTeX runs in Node only and never reaches the browser bundle. Editing `src/model/formulas.ts`
 * restarts the dev server (it is a dependency of the config), which re-renders the table.
 */
export function knotshiftMath(options: KnotshiftMathOptions = {}): Plugin {
  const sources = options.sources ?? TEX_SOURCES;
  let code: string | undefined;
  return {
    name: 'knotshift-math',
    resolveId(id) {
      return id === MATH_MODULE_ID ? RESOLVED_ID : null;
    },
    load(id) {
      if (id !== RESOLVED_ID) return null;
      // Rendered once per build or server start; a bad formula fails the build here.
      // The whole table with its keys: importing TEX_SOURCES instead would bring the Japanese
      // errata texts (and the catalogue around them) into every chunk that shows a formula.
      code ??= tableModule(sources, false);
      return code;
    },
  };
}
