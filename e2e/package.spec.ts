import { existsSync, readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { expect, test } from '@playwright/test';
import * as src from '../src/spline/index.ts';

// The built package (npm test builds dist/ before these run), used as a consumer would.
const raw = JSON.parse(readFileSync('package.json', 'utf8')) as {
  exports: Record<string, { types: string; import?: string; default?: string }>;
  sideEffects: string[];
};
// The file a browser's bundler gets (`import`, or the root's `default`: the element).
const pkg = {
  ...raw,
  exports: Object.fromEntries(
    Object.entries(raw.exports).map(([k, e]) => [k, { ...e, import: (e.import ?? e.default)! }]),
  ),
};

test('every package export resolves to a built file with its types', () => {
  for (const [name, entry] of Object.entries(pkg.exports)) {
    expect(existsSync(entry.import), `${name} → ${entry.import}`).toBe(true);
    expect(existsSync(entry.types), `${name} types → ${entry.types}`).toBe(true);
    // The declarations import each other with .js specifiers, which resolve next to them.
    expect(readFileSync(entry.types, 'utf8')).not.toMatch(/from '\.[^']*\.ts'/);
  }
});

test('./spline is the math alone: no d3, no DOM, and it computes what the sources compute', async () => {
  const file = resolve(pkg.exports['./spline']!.import);
  const text = readFileSync(file, 'utf8');
  expect(text).not.toMatch(/d3-|document\.|window\./);
  const built = (await import(pathToFileURL(file).href)) as typeof src;
  expect(Array.from(built.shiftMultipliers(12, 6, 'open'))).toEqual(
    Array.from(src.shiftMultipliers(12, 6, 'open')),
  );
  const knots = Float64Array.from([0, 0, 3, 4, 8, 1, 9, 7]);
  expect(Array.from(built.controlFromKnots(knots, 'closed'))).toEqual(
    Array.from(src.controlFromKnots(knots, 'closed')),
  );
  const paper = (await import(
    pathToFileURL(resolve(pkg.exports['./spline/paper']!.import)).href
  )) as typeof src;
  expect(paper.errata.map((e) => e.id)).toEqual(src.errata.map((e) => e.id));
  expect(paper.printedTable(12, 6, 'open')).toEqual(src.printedTable(12, 6, 'open'));
  const cr = (await import(
    pathToFileURL(resolve(pkg.exports['./spline/catmull-rom']!.import)).href
  )) as typeof src;
  expect(Array.from(cr.catmullRomDifferences(12, 6, 'open'))).toEqual(
    Array.from(src.catmullRomDifferences(12, 6, 'open')),
  );
});

test('the element bundle defines <knot-shift-demo> and loads only its own chunks, beside it', () => {
  const text = readFileSync(pkg.exports['.']!.import, 'utf8');
  // The entry and everything it imports, statically or when a part is shown.
  const files = [text];
  for (let i = 0; i < files.length; i++)
    for (const m of files[i]!.matchAll(
      /\bimport\s*\(?\s*["']([^"']+)["']|from\s*["']([^"']+)["']/g,
    )) {
      const spec = m[1] ?? m[2]!;
      // Relative to the entry's own URL (a CDN or a course site serves them as plain files).
      expect(spec).toMatch(/^\.\/chunks\/[\w.-]+\.js$|^\.\/[\w.-]+\.js$/);
      const file = resolve(
        dirname(pkg.exports['.']!.import),
        spec.replace(/^\.\/(chunks\/)?/, 'chunks/'),
      );
      const body = readFileSync(file, 'utf8');
      if (!files.includes(body)) files.push(body);
    }
  const all = files.join('\n');
  expect(all).toContain('knot-shift-demo');
  expect(all).not.toMatch(/\beval\(|new Function\(/);
  expect(all).not.toMatch(/https?:\/\/(?!www\.w3\.org)/); // no network addresses but XML namespaces
  expect(pkg.sideEffects).toContain('./dist/knotshift-embed.js');
});
