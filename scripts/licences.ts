// A build step after every bundle is written (npm run build): dist/THIRD-PARTY-LICENSES.txt, the
// notices of the packages the bundles inline (d3's ISC, …), each with the bundles it is in and its
// licence text as the package ships it. The lists come from scripts/vite-licences.ts, one per build.
import { existsSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { basename, join } from 'node:path';
import { LICENCE_LISTS } from './vite-licences.ts';

/** What each build's list is called, and what it wrote. */
const BUILDS: Record<string, string> = {
  embed: 'knotshift-embed.js and chunks/ (the element)',
  frame: 'knotshift-frame.js and embed.html (the iframe page)',
  spline: 'spline/ (the math, ES modules)',
  'spline-cjs': 'spline/index.cjs (the math, CommonJS)',
  testing: 'testing/ (the Playwright helper)',
  cli: 'cli/knotshift.js (the command line)',
  site: 'index.html and assets/ (the teaching page)',
};

/** The package's licence file text (LICENSE, LICENCE, LICENSE.md, …), or an error naming it. */
function licenceText(dir: string): string {
  const file = readdirSync(dir).find((f) => /^licen[cs]e(\.(md|txt))?$/i.test(f));
  if (!file) throw new Error(`licences: ${dir} has no LICENSE file to copy`);
  return readFileSync(join(dir, file), 'utf8').trim();
}

/** The notices file for the lists in `lists` (build name → package folders). */
export function noticesFor(lists: Map<string, string[]>): string {
  const where = new Map<string, string[]>();
  for (const [build, dirs] of lists)
    for (const dir of dirs) where.set(dir, [...(where.get(dir) ?? []), BUILDS[build] ?? build]);
  const parts = [...where]
    .map(([dir, builds]) => {
      const pkg = JSON.parse(readFileSync(join(dir, 'package.json'), 'utf8')) as {
        name: string;
        version: string;
        license?: string;
      };
      return {
        name: pkg.name,
        text: `${pkg.name} ${pkg.version} (${pkg.license ?? 'see below'})\nin: ${builds.join('; ')}\n\n${licenceText(dir)}\n`,
      };
    })
    .sort((a, b) => (a.name < b.name ? -1 : 1));
  return `knotshift's bundles include code from these packages, whose licences ask that their
notices go with every copy. knotshift itself is MIT (LICENSE).

${parts.map((p) => `${'-'.repeat(72)}\n${p.text}`).join('\n')}`;
}

/** Writes `dir`/THIRD-PARTY-LICENSES.txt from the builds' lists; returns the packages' count. */
export function writeNotices(dir: string): number {
  if (!existsSync(LICENCE_LISTS))
    throw new Error(`licences: ${LICENCE_LISTS} is missing (run the bundles' builds first)`);
  const lists = new Map<string, string[]>();
  // Only the builds npm run build makes (a list left from another build is not read).
  for (const f of readdirSync(LICENCE_LISTS).filter((f) => basename(f, '.json') in BUILDS))
    lists.set(basename(f, '.json'), JSON.parse(readFileSync(join(LICENCE_LISTS, f), 'utf8')));
  const text = noticesFor(lists);
  writeFileSync(join(dir, 'THIRD-PARTY-LICENSES.txt'), text);
  return new Set([...lists.values()].flat()).size;
}
