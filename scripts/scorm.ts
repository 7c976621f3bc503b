// npm run scorm (and the last step of npm run build): dist/knotshift-scorm.zip, a SCORM 1.2
// package of one SCO whose launch page runs an exercise set in the built embed.html (every file
// inside, nothing fetched from the network). Options:
//   --exercise ID   a built-in set (basics, the default, or closed)
//   --set FILE      a teacher's exercise set file (JSON; README "Exercise sets written by a teacher")
//   --mastery N     the per cent that passes (else the set file's "mastery"; else none: completed)
//   --lang en|ja    the page's and the exercises' language (default en)
//   --out FILE      where to write the package (default dist/knotshift-scorm.zip)
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { type ScormOptions, scormPackage } from '../src/formats/scormPackage.ts';
import { runtimeScript } from './vite-scorm.ts';

/**
 * The package's files: manifest, launch page and the built embed.html from `dist` (the same
 * package the share dialog's authoring view builds in the browser: src/formats/scormPackage.ts).
 */
export function buildScorm(
  dist: string,
  options: ScormOptions,
): { zip: Uint8Array; files: Record<string, Uint8Array>; warnings: string[] } {
  return scormPackage(readFileSync(`${dist}/embed.html`), options, runtimeScript());
}

/** The command line (npm run scorm -- …). */
function main(argv: string[]): void {
  const get = (name: string) => {
    const i = argv.indexOf(`--${name}`);
    return i >= 0 ? argv[i + 1] : undefined;
  };
  const setFile = get('set');
  const lang = get('lang') ?? 'en';
  if (lang !== 'en' && lang !== 'ja') throw new Error('--lang must be en or ja.');
  const masteryText = get('mastery');
  const mastery = masteryText === undefined ? null : Number(masteryText);
  if (mastery !== null && !(mastery >= 0 && mastery <= 100))
    throw new Error('--mastery must be a per cent from 0 to 100.');
  const out = get('out') ?? 'dist/knotshift-scorm.zip';
  const dist = get('dist') ?? 'dist';
  if (!existsSync(`${dist}/embed.html`))
    throw new Error(`${dist}/embed.html is missing: run npm run build first.`);
  const set = setFile
    ? { text: readFileSync(setFile, 'utf8') }
    : { id: get('exercise') ?? 'basics' };
  const { zip, files, warnings } = buildScorm(dist, { set, mastery, lang });
  for (const w of warnings) console.warn(`warning: ${w}`);
  mkdirSync(dirname(out), { recursive: true });
  writeFileSync(out, zip);
  // The build's own package also stands unzipped in dist/scorm/: the SCO as an LMS serves it (a
  // plain page without one), which the cross-engine suite launches under scorm-again.
  if (get('out') === undefined) {
    mkdirSync(`${dist}/scorm`, { recursive: true });
    for (const name of Object.keys(files)) writeFileSync(`${dist}/scorm/${name}`, files[name]!);
  }
  console.log(`scorm: wrote ${out} (${(zip.length / 1000).toFixed(1)} kB)`);
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  try {
    main(process.argv.slice(2));
  } catch (e) {
    console.error(`scorm: ${(e as Error).message}`);
    process.exit(1);
  }
}
