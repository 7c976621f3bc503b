// Refuses an import that runs the wrong way between the layers of src/ (README, "Layout"):
// each folder imports only from the folders before it in LAYERS; cli may use all but app and embed.
// Run by `npm run lint`; `tsx scripts/layers.ts [root]` checks another tree (the tests plant one).
import { readdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import ts from 'typescript';

/** The layers, lowest first: a file may import from its own layer and those before it. */
export const LAYERS = ['spline', 'i18n', 'model', 'formats', 'view', 'parts', 'app', 'embed'];

/** What each layer may import besides lower layers: packages, and cli's own rule. */
const ALLOWED: Record<string, { layers: string[]; packages: string[] }> = {
  spline: { layers: [], packages: [] },
  cli: { layers: ['spline', 'i18n', 'model', 'formats', 'view'], packages: ['happy-dom'] },
  // knotshift/testing drives the widget from outside: the pure layers' types, and Playwright's.
  testing: { layers: ['spline', 'i18n', 'model', 'formats'], packages: ['@playwright/test'] },
  // The live classroom's server (npm run classroom): the pure layers, never the pages' code.
  server: { layers: ['spline', 'i18n', 'model', 'formats'], packages: [] },
};
// The DOM-free layers may not draw: no d3 module that touches the document, no DOM shim.
const DOM_PACKAGES = [
  'd3-selection',
  'd3-drag',
  'd3-axis',
  'd3-zoom',
  'd3-transition',
  'happy-dom',
];

function* files(dir: string): Generator<string> {
  for (const entry of readdirSync(dir, { withFileTypes: true })) {
    const p = path.join(dir, entry.name);
    if (entry.isDirectory()) yield* files(p);
    else if (/\.(ts|tsx|mts)$/.test(entry.name) && !entry.name.endsWith('.d.ts')) yield p;
  }
}

/** Every wrong-way import under `src` as "file: imports target (why)". */
export function check(src: string): string[] {
  const problems: string[] = [];
  for (const file of files(src)) {
    const layer = path.relative(src, file).split(path.sep)[0];
    if (!LAYERS.includes(layer) && !(layer in ALLOWED)) continue;
    const own = LAYERS.indexOf(layer); // -1 for cli and testing, whose ALLOWED says all
    const allowed = ALLOWED[layer]?.layers ?? LAYERS.slice(0, own + 1);
    const info = ts.preProcessFile(readFileSync(file, 'utf8'), true, true);
    for (const { fileName: spec } of info.importedFiles) {
      const where = `${path.relative(path.dirname(src), file)}: imports '${spec}'`;
      if (spec.startsWith('.')) {
        const target = path.relative(src, path.resolve(path.dirname(file), spec.split('?')[0]));
        const to = target.split(path.sep)[0];
        if (target.startsWith('..')) problems.push(`${where} (outside src/)`);
        else if (to !== layer && !allowed.includes(to))
          problems.push(
            `${where} (${layer}/ may import only from ${[...new Set([layer, ...allowed])].join(', ')})`,
          );
      } else if (spec.startsWith('virtual:')) {
        // Build-time data (the MathML table): allowed where the view renders formulas.
        if (LAYERS.indexOf(layer) < LAYERS.indexOf('view') && layer !== 'cli')
          problems.push(`${where} (build-time modules belong to view/ and above)`);
      } else {
        const pkg = spec.startsWith('@')
          ? spec.split('/').slice(0, 2).join('/')
          : spec.split('/')[0];
        if (layer === 'spline' && !pkg.startsWith('node:'))
          problems.push(`${where} (spline/ is the math alone: no packages)`);
        else if (
          DOM_PACKAGES.includes(pkg) &&
          LAYERS.indexOf(layer) < LAYERS.indexOf('view') &&
          !(ALLOWED[layer]?.packages ?? []).includes(pkg)
        )
          problems.push(`${where} (${layer}/ has no DOM: drawing belongs to view/)`);
      }
    }
  }
  return problems;
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const root = process.argv[2] ?? path.join(path.dirname(fileURLToPath(import.meta.url)), '..');
  const problems = check(path.join(root, 'src'));
  if (problems.length) {
    console.error(
      `layers: ${problems.length} import(s) run the wrong way:\n  ${problems.join('\n  ')}`,
    );
    process.exit(1);
  }
  console.log('layers: every import under src/ runs down the layers');
}
