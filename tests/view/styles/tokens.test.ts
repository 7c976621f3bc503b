import { readdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseRules, tokenDefaults } from '../../../scripts/figure-style.ts';

const ROOT = path.resolve(import.meta.dirname, '../../..');
const TOKENS_FILE = 'src/view/styles/tokens.css';

/** Every file under `dir` (relative to the repository) whose name ends with one of `exts`. */
function files(dir: string, exts: string[]): string[] {
  return readdirSync(path.join(ROOT, dir), { withFileTypes: true, recursive: true })
    .filter((e) => e.isFile() && exts.some((x) => e.name.endsWith(x)))
    .map((e) => path.relative(ROOT, path.join(e.parentPath, e.name)));
}
const read = (f: string) => readFileSync(path.join(ROOT, f), 'utf8');

const css = [...files('src', ['.css']), ...files('public', ['.css'])];
// Everything that could carry a style: stylesheets, HTML, and sources with CSS in strings.
const sources = [
  ...css,
  'index.html',
  ...files('public', ['.html', '.js']),
  ...files('src', ['.ts']),
];
const tokensCss = read(TOKENS_FILE);
const tokens = tokenDefaults(tokensCss);
const privates = new Set(parseRules(tokensCss).flatMap((r) => r.declarations.map((d) => d[0])));

describe('design tokens (tokens.css)', () => {
  it('declares each token once, as a private copy of the same name with its default', () => {
    const rules = parseRules(tokensCss);
    expect(rules.length).toBe(1);
    const names = rules[0]!.declarations.map(([p, v]) => [
      p,
      /^var\(\s*(--ks-[\w-]+),/.exec(v)?.[1],
    ]);
    for (const [p, ks] of names) expect(ks, p).toBe(`--ks-${p!.slice(3)}`);
    expect(new Set(names.map((n) => n[1])).size).toBe(names.length);
    expect(tokens.size).toBeGreaterThanOrEqual(16);
  });

  it('every var(--ks-…) and var(--_…) used anywhere is a token', () => {
    for (const f of sources) {
      for (const m of read(f).matchAll(/var\(\s*(--ks-[\w-]+)/g))
        expect(tokens.has(m[1]!), `${f}: ${m[1]}`).toBe(true);
      for (const m of read(f).matchAll(/var\(\s*(--_[\w-]+)/g))
        expect(privates.has(m[1]!), `${f}: ${m[1]}`).toBe(true);
    }
  });

  it('no other file declares a --ks-* default; the widget overrides only the private copies', () => {
    for (const f of sources.filter((s) => s !== TOKENS_FILE)) {
      const text = read(f).replace(/\/\*[\s\S]*?\*\//g, '');
      expect(text, `${f}: a fallback is a second default`).not.toMatch(/var\(\s*--ks-[\w-]+\s*,/);
      for (const m of text.matchAll(/(--ks-[\w-]+)\s*:\s*([^;}]+)/g)) {
        // A host page (public/) may theme the widget, never restate what it already is.
        expect(f.startsWith('public/'), `${f}: declares ${m[1]}`).toBe(true);
        expect(tokens.has(m[1]!), `${f}: ${m[1]}`).toBe(true);
        expect(m[2]!.trim(), `${f}: ${m[1]} is its default`).not.toBe(tokens.get(m[1]!));
      }
      for (const m of text.matchAll(/(--_[\w-]+)\s*:/g))
        expect(privates.has(m[1]!), `${f}: ${m[1]} is no token`).toBe(true);
    }
  });

  it('has every variable docs/theme.md tells a host page to theme', () => {
    const readme = read('docs/theme.md');
    const documented = [...readme.matchAll(/`(--ks-[\w-]+)`/g)].map((m) => m[1]!);
    expect(documented.length).toBeGreaterThan(0);
    for (const d of documented) expect(tokens.has(d), d).toBe(true);
  });
});
