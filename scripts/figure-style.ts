// Writes src/view/export/figureStyle.ts: the figure's rules of the widget CSS (figure.css, and
// what the figure inherits from .ks-app in app.css) with every var() resolved against the token
// defaults of tokens.css, so the exported SVG and the CLI, which cannot run a browser's cascade,
// style by the same rules as the page. `npm run styles` writes it; `--check` (run by the build)
// and tests/scripts/figure-style.test.ts fail when it is stale.
import { spawnSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

/** One rule of a stylesheet: its selectors and its declarations in order. */
export interface Rule {
  selectors: string[];
  declarations: [property: string, value: string][];
  /** The enclosing at-rules (`@media print`, `@container (…)`), outermost first. */
  conditions: string[];
}

/** The rules of a stylesheet, comments dropped, at-rule blocks flattened into `conditions`. */
export function parseRules(css: string, conditions: string[] = []): Rule[] {
  const text = css.replace(/\/\*[\s\S]*?\*\//g, '');
  const rules: Rule[] = [];
  let i = 0;
  while (i < text.length) {
    const open = text.indexOf('{', i);
    const semi = text.indexOf(';', i);
    if (open < 0) break;
    // A statement at-rule (`@import "x";`) before the next block.
    if (semi >= 0 && semi < open && text.slice(i, semi).trim().startsWith('@')) {
      i = semi + 1;
      continue;
    }
    const prelude = text.slice(i, open).trim();
    let depth = 1;
    let close = open + 1;
    for (; close < text.length && depth; close++) {
      if (text[close] === '{') depth++;
      else if (text[close] === '}') depth--;
    }
    const body = text.slice(open + 1, close - 1);
    if (prelude.startsWith('@')) {
      rules.push(...parseRules(body, [...conditions, prelude.replace(/\s+/g, ' ')]));
    } else {
      rules.push({
        selectors: splitTop(prelude, ',').map((s) => s.replace(/\s+/g, ' ').trim()),
        declarations: splitTop(body, ';')
          .map((d) => d.trim())
          .filter(Boolean)
          .map((d) => {
            const colon = d.indexOf(':');
            return [d.slice(0, colon).trim(), d.slice(colon + 1).trim()] as [string, string];
          }),
        conditions,
      });
    }
    i = close;
  }
  return rules;
}

/** Splits at `sep` outside parentheses and quotes. */
function splitTop(text: string, sep: string): string[] {
  const parts: string[] = [];
  let depth = 0;
  let quote = '';
  let start = 0;
  for (let i = 0; i < text.length; i++) {
    const c = text[i]!;
    if (quote) quote = c === quote ? '' : quote;
    else if (c === '"' || c === "'") quote = c;
    else if (c === '(') depth++;
    else if (c === ')') depth--;
    else if (c === sep && !depth) {
      parts.push(text.slice(start, i));
      start = i + 1;
    }
  }
  parts.push(text.slice(start));
  return parts.filter((p) => p.trim());
}

/** Replaces every `var(--name[, fallback])` by the variable's value, else its fallback. */
export function resolveVars(value: string, vars: ReadonlyMap<string, string>): string {
  const at = value.indexOf('var(');
  if (at < 0) return value;
  let depth = 0;
  let end = at + 3;
  for (; end < value.length; end++) {
    if (value[end] === '(') depth++;
    else if (value[end] === ')' && !--depth) break;
  }
  const inner = value.slice(at + 4, end);
  const comma = inner.indexOf(',');
  const name = (comma < 0 ? inner : inner.slice(0, comma)).trim();
  const fallback = comma < 0 ? undefined : inner.slice(comma + 1).trim();
  const got = vars.get(name) ?? fallback;
  if (got === undefined) throw new Error(`figure-style: ${name} has no value and no fallback`);
  return resolveVars(value.slice(0, at) + resolveVars(got, vars) + value.slice(end + 1), vars);
}

/** The theme tokens of tokens.css: each `--_x: var(--ks-x, default)` as `--ks-x` → default. */
export function tokenDefaults(tokensCss: string): Map<string, string> {
  const out = new Map<string, string>();
  for (const rule of parseRules(tokensCss))
    for (const [prop, value] of rule.declarations) {
      // A long default is wrapped over lines (the formatter does so): one space between items.
      const m = /^var\(\s*(--ks-[\w-]+),\s*([\s\S]+?)\s*\)$/.exec(value);
      if (!prop.startsWith('--_') || !m) throw new Error(`tokens.css: ${prop}: ${value}`);
      out.set(m[1]!, m[2]!.replace(/\s+/g, ' '));
    }
  return out;
}

/** The private copies of tokens.css (`--_x`), resolved to the token defaults. */
function privateVars(tokensCss: string): Map<string, string> {
  const vars = new Map<string, string>();
  for (const rule of parseRules(tokensCss))
    for (const [prop, value] of rule.declarations) vars.set(prop, resolveVars(value, new Map()));
  return vars;
}

/** The SVG properties the export writes out (see PROPS in src/view/export/svg.ts). */
const INHERITED = [
  'fill',
  'fill-opacity',
  'stroke',
  'stroke-width',
  'stroke-dasharray',
  'stroke-linecap',
  'stroke-linejoin',
  'stroke-opacity',
  'paint-order',
  'font-family',
  'font-size',
  'font-style',
  'font-weight',
  'text-anchor',
  'visibility',
];
const PROPS = [...INHERITED, 'opacity', 'display'];

/** `font: [style] [weight] size[/line-height] family` as longhands (the shorthand resets them). */
function expandFont(font: string): [string, string][] {
  const value = font.replace(/\s+/g, ' ').trim();
  const m =
    /^((?:(?:normal|italic|oblique|bold|bolder|lighter|\d{3})\s+)*)([\d.]+[a-z%]*)(?:\s*\/\s*[\d.]+[a-z%]*)?\s+(.+)$/.exec(
      value,
    );
  if (!m) throw new Error(`figure-style: cannot read font: ${value}`);
  const words = m[1]!.trim().split(/\s+/).filter(Boolean);
  const style = words.find((w) => /^(italic|oblique)$/.test(w)) ?? 'normal';
  const weight = words.find((w) => /^(bold|bolder|lighter|\d{3})$/.test(w)) ?? '400';
  return [
    ['font-style', style],
    ['font-weight', weight],
    ['font-size', m[2]!],
    ['font-family', m[3]!],
  ];
}

/** A rule's SVG declarations, var() resolved and `font` expanded, or null if it has none. */
function svgStyle(
  declarations: Rule['declarations'],
  vars: ReadonlyMap<string, string>,
  keep: readonly string[],
): Record<string, string> | null {
  const style: Record<string, string> = {};
  for (const [prop, raw] of declarations) {
    const value = resolveVars(raw, vars);
    for (const [p, v] of prop === 'font' ? expandFont(value) : [[prop, value]])
      if (keep.includes(p!)) style[p!] = v!;
  }
  return Object.keys(style).length ? style : null;
}

/** Specificity (ids, classes, types) of a selector without pseudo-classes. */
function specificity(selector: string): number {
  const ids = selector.match(/#[\w-]+/g)?.length ?? 0;
  const classes = selector.match(/[.[][\w-]/g)?.length ?? 0;
  const types = selector.match(/(?:^|[\s>+~])[a-z][\w-]*/gi)?.length ?? 0;
  return ids * 1e4 + classes * 1e2 + types;
}

/** One entry of the figure's style table: a selector and its resolved SVG properties. */
export type Entry = [selector: string, style: Record<string, string>];

/**
 * The figure's style table in cascade order (later wins): what the figure inherits from
 * `.ks-app`, then every unconditional rule of figure.css that sets an SVG property, by specificity
 * and then source order. Rules that depend on interaction (`:hover`, `:focus-visible`, …) are
 * left out: an exported figure has no pointer or focus.
 */
export function figureStyle(css: { tokens: string; app: string; figure: string }): Entry[] {
  const vars = privateVars(css.tokens);
  const inherited: Record<string, string> = {};
  for (const rule of parseRules(css.app))
    if (!rule.conditions.length && rule.selectors.includes('.ks-app'))
      Object.assign(inherited, svgStyle(rule.declarations, vars, INHERITED));
  const entries: [number, number, Entry][] = [];
  for (const rule of parseRules(css.figure)) {
    if (rule.conditions.length) continue;
    const style = svgStyle(rule.declarations, vars, PROPS);
    if (!style) continue;
    for (const s of rule.selectors)
      if (!s.includes(':')) entries.push([specificity(s), entries.length, [s, style]]);
  }
  entries.sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  return [['.ks-figure', inherited], ...entries.map((e) => e[2])];
}

const quote = (s: string) => `'${s.replace(/\\/g, '\\\\').replace(/'/g, "\\'")}'`;
const object = (o: Record<string, string>) =>
  `{ ${Object.entries(o)
    .map(([k, v]) => `${quote(k)}: ${quote(v)}`)
    .join(', ')} }`;

/** The text of src/view/export/figureStyle.ts (before formatting). */
export function renderModule(tokens: ReadonlyMap<string, string>, entries: Entry[]): string {
  return `// Generated by scripts/figure-style.ts from src/view/styles/tokens.css, app.css and figure.css:
// do not edit; run \`npm run styles\` after changing them.

/** The default of every theme token (--ks-*) in tokens.css. */
export const TOKENS: Readonly<Record<string, string>> = ${object(Object.fromEntries(tokens))};

/**
 * The figure's rules of the widget CSS with the tokens resolved to their defaults, in cascade
 * order (later wins; CSS beats presentation attributes): what it inherits from .ks-app first,
 * then figure.css by specificity. The CLI styles by it (happy-dom has no trustworthy cascade);
 * e2e/export.spec.ts checks it gives the same file as the browser's computed style.
 */
export const FIGURE_STYLE: readonly (readonly [
  selector: string,
  style: Readonly<Record<string, string>>,
])[] = [
${entries.map(([s, o]) => `  [${quote(s)}, ${object(o)}],`).join('\n')}
];
`;
}

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
/** Where the generated module lives. */
export const OUTPUT = path.join(root, 'src/view/export/figureStyle.ts');

/** Reads the three stylesheets and returns the tokens and the figure's style table. */
export function fromSources(dir = path.join(root, 'src/view/styles')) {
  const read = (f: string) => readFileSync(path.join(dir, f), 'utf8');
  const css = { tokens: read('tokens.css'), app: read('app.css'), figure: read('figure.css') };
  return { tokens: tokenDefaults(css.tokens), entries: figureStyle(css) };
}

/** The module's text as written: rendered, then formatted by Biome like every source file. */
export function generate(): string {
  const { tokens, entries } = fromSources();
  const biome = path.join(root, 'node_modules/.bin/biome');
  const out = spawnSync(biome, ['format', `--stdin-file-path=${OUTPUT}`], {
    input: renderModule(tokens, entries),
    encoding: 'utf8',
  });
  if (out.status !== 0) throw new Error(`figure-style: biome format failed: ${out.stderr}`);
  return out.stdout;
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const text = generate();
  const old = (() => {
    try {
      return readFileSync(OUTPUT, 'utf8');
    } catch {
      return '';
    }
  })();
  if (process.argv.includes('--check')) {
    if (old !== text) {
      console.error(`${path.relative(root, OUTPUT)} is stale: run npm run styles`);
      process.exit(1);
    }
  } else if (old !== text) {
    writeFileSync(OUTPUT, text);
    console.log(`wrote ${path.relative(root, OUTPUT)}`);
  }
}
