import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { expect, test } from '@playwright/test';
import * as src from '../src/spline/index.ts';

// The built package (npm test builds dist/ before these run), used as a consumer would.
const pkg = JSON.parse(readFileSync('package.json', 'utf8')) as {
  exports: Record<string, { types: string; import: string }>;
  sideEffects: string[];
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

test('the element bundle is one self-contained module that defines <knot-shift-demo> and loads nothing else', () => {
  const text = readFileSync(pkg.exports['.']!.import, 'utf8');
  expect(text).toContain('knot-shift-demo');
  expect(text).not.toMatch(/\bimport\s*["'(]|from\s*["']/); // no imports of other files or URLs
  expect(text).not.toMatch(/\beval\(|new Function\(/);
  expect(text).not.toMatch(/https?:\/\/(?!www\.w3\.org)/); // no network addresses but XML namespaces
  expect(pkg.sideEffects).toContain('./dist/knotshift-embed.js');
});
