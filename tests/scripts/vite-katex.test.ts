import { fileURLToPath } from 'node:url';
import { Window } from 'happy-dom';
import { build, type Rolldown } from 'vite';
import { describe, expect, it } from 'vitest';
import {
  knotshiftMath,
  MATH_MODULE_ID,
  renderMathML,
  renderTable,
} from '../../scripts/vite-katex.ts';
import { FORMULAS } from '../../src/model/formulas.ts';
import { TEX_SOURCES } from '../../src/model/texSources.ts';
import { errata } from '../../src/spline/index.ts';

const MATHML_NS = 'http://www.w3.org/1998/Math/MathML';
const parser = new new Window().DOMParser();

/** Parses MathML as XML (as src/view/math.ts does) and returns its root. */
function parse(mathml: string): Element {
  return parser.parseFromString(mathml, 'application/xml').documentElement as unknown as Element;
}

const texts = (root: Element, tag: string) =>
  Array.from(root.getElementsByTagName(tag), (el) => el.textContent);

describe('renderMathML', () => {
  it('gives one bare <math> element with the right identifiers and numbers', () => {
    const root = parse(renderMathML(FORMULAS.basis0));
    expect(root.localName).toBe('math');
    expect(root.namespaceURI).toBe(MATHML_NS);
    expect(texts(root, 'mi')).toEqual(['x', 't', 't']);
    expect(texts(root, 'mn')).toEqual(['0', '1', '3', '6']);
    expect(root.getElementsByTagName('mfrac')).toHaveLength(1);
    // The TeX rides along as an annotation, for copy and for screen readers that want it.
    expect(texts(root, 'annotation')).toEqual([FORMULAS.basis0]);
  });

  it('keeps sub- and superscripts as MathML structure', () => {
    const root = parse(renderMathML(FORMULAS.shift));
    const subs = Array.from(root.getElementsByTagName('msub'), (el) => el.textContent);
    expect(subs).toEqual(['Qi', 'mi', 'Pk']);
    expect(texts(root, 'mo')).toContain('=');
  });

  it('drops the KaTeX wrapper and inline styles (strict CSP)', () => {
    const out = renderMathML('\\fcolorbox{red}{blue}{x}');
    expect(out.startsWith('<math xmlns=')).toBe(true);
    expect(out).not.toMatch(/katex|\sstyle=/i);
    expect(parse(out).getElementsByTagName('mpadded')).toHaveLength(1);
  });

  it('marks a unary minus as prefix, so it is not spaced like a binary one', () => {
    const forms = (tex: string) =>
      Array.from(parse(renderMathML(tex)).getElementsByTagName('mo'))
        .filter((mo) => mo.textContent === '−')
        .map((mo) => mo.getAttribute('form'));
    expect(forms('(-1/17)')).toEqual(['prefix']);
    expect(forms('\\approx -(2-\\sqrt{3})')).toEqual(['prefix', null]);
    expect(forms('(1-t)^3 - 2')).toEqual([null, null]);
  });

  it('fails loudly on bad TeX, naming it', () => {
    expect(() => renderMathML('\\frac{1}{')).toThrow(/KaTeX cannot render "\\\\frac\{1\}\{"/);
    expect(() => renderMathML('\\notAMacro x')).toThrow(/notAMacro/);
  });

  it('renders every page formula and every erratum', () => {
    const table = renderTable(TEX_SOURCES);
    for (const tex of Object.values(FORMULAS)) expect(table).toHaveProperty([tex]);
    // The table keeps what is inside <semantics>; with the wrapper and the TeX annotation that
    // src/view/math.ts puts back it is KaTeX's MathML exactly.
    const wrap = (tex: string) =>
      `<math xmlns="http://www.w3.org/1998/Math/MathML"><semantics>${table[tex]!}` +
      '<annotation encoding="application/x-tex"></annotation></semantics></math>';
    const withoutTex = (math: string) =>
      math.replace(/(<annotation[^>]*>)[\s\S]*(<\/annotation>)/, '$1$2');
    for (const tex of TEX_SOURCES) {
      expect(table[tex]).not.toMatch(/<annotation|<math|<semantics/);
      expect(wrap(tex)).toBe(withoutTex(renderMathML(tex)));
    }
    for (const e of errata) {
      expect(parse(wrap(e.printed)).localName).toBe('math');
      expect(parse(wrap(e.corrected)).localName).toBe('math');
    }
  });
});

describe('the plugin', () => {
  it('serves the table as a virtual module', async () => {
    const plugin = knotshiftMath({ sources: ['a^2', 'b_1'] });
    const resolve = plugin.resolveId as (id: string) => string | null;
    const load = plugin.load as (id: string) => string | null;
    const id = resolve(MATH_MODULE_ID)!;
    expect(resolve('./other.ts')).toBeNull();
    const code = load(id)!;
    const mod = await import(`data:text/javascript,${encodeURIComponent(code)}`);
    expect(Object.keys(mod.default)).toEqual(['a^2', 'b_1']);
    expect(mod.mathml).toBe(mod.default);
    expect(texts(parse(mod.default['a^2']), 'mn')).toEqual(['2']);
  });

  it('fails the load when a formula is bad', () => {
    const plugin = knotshiftMath({ sources: ['x^{'] });
    const load = plugin.load as (id: string) => string | null;
    expect(() => load(`\0${MATH_MODULE_ID}`)).toThrow(/"x\^\{"/);
  });

  it('bundles MathML but no KaTeX code into the browser build', async () => {
    const root = fileURLToPath(new URL('../..', import.meta.url));
    const out = (await build({
      root,
      configFile: false,
      logLevel: 'silent',
      plugins: [knotshiftMath()],
      build: {
        write: false,
        lib: {
          entry: ['src/view/panels/findingsPanel.ts', 'src/view/panels/errataPanel.ts'],
          formats: ['es'],
        },
      },
    })) as Rolldown.RolldownOutput[];
    const js = out
      .flatMap((o) => o.output)
      .filter((chunk) => chunk.type === 'chunk')
      .map((chunk) => chunk.code)
      .join('\n');
    expect(js).toContain('<math xmlns=');
    expect(js).not.toMatch(/katex/i);
  }, 30_000);
});
