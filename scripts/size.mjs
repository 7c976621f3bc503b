// npm run size (part of npm test, after the build): gzip sizes of the shipped bundles against
// their budgets. A bundle counts with every chunk it imports statically, since a page must load
// them all. The element is one self-contained file (a sandboxed opaque-origin iframe cannot load
// lazy chunks without CORS) with d3, both languages and every panel of `panels=`: its ceiling is
// 96 kB; the math's is 6 kB. The teaching page's parts of issue 12 (why √3, the influence matrix,
// the decay in the figure, the exercises) are the page's only (src/app/teach.ts): the element was
// at 95.87 kB without them.
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { gzipSync } from 'node:zlib';

const budgets = [
  { file: 'dist/knotshift-embed.js', what: 'the <knot-shift-demo> element', kB: 96 },
  { file: 'dist/spline/index.js', what: 'the math (./spline)', kB: 6 },
];

/** The file and the chunks it imports (`from"./x.js"` / `import"./x.js"`), transitively. */
function closure(file, seen = new Set()) {
  if (seen.has(file)) return seen;
  seen.add(file);
  const text = readFileSync(file, 'utf8');
  for (const m of text.matchAll(/(?:from|import)\s*["'](\.{1,2}\/[^"']+\.js)["']/g)) {
    closure(join(dirname(file), m[1]), seen);
  }
  return seen;
}

let failed = false;
for (const b of budgets) {
  if (!existsSync(b.file)) {
    console.error(`size: ${b.file} is missing — run npm run build first`);
    process.exit(2);
  }
  const files = [...closure(b.file)];
  const gz =
    files.reduce((sum, f) => sum + gzipSync(readFileSync(f), { level: 9 }).length, 0) / 1000;
  const ok = gz <= b.kB;
  failed ||= !ok;
  console.log(
    `${ok ? 'ok  ' : 'OVER'} ${b.what}: ${gz.toFixed(2)} kB gzip (budget ${b.kB} kB) — ${files.join(' + ')}`,
  );
}
process.exit(failed ? 1 : 0);
