// The last build step for the site (npm run build): dist/sw.js, a Workbox service worker that
// precaches the built teaching page, course page and iframe page with every file they load, so
// after one visit to the teaching page all three work with no network (issue 28, item 3). It runs
// after every bundle is written, so it hashes the files as they are served (embed.html inlined).
// A new build is a new sw.js: it installs beside the old one and waits until the reader takes it
// (the page's update prompt, src/app/update.ts). `tsx scripts/sw.ts [dist]`.
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { generateSW } from 'workbox-build';

/** What the three pages load; the package's files (cli/, types/, spline/, testing/) stay out. */
export const PRECACHE = [
  'index.html',
  'course.html',
  'embed.html',
  'course.css',
  'course.js',
  'docs/*.html',
  'docs/docs.css',
  'docs/docs.js',
  'docs/*.json',
  'favicon.svg',
  'icon-*.png',
  'manifest.webmanifest',
  'assets/*',
  'knotshift-embed.js',
  'chunks/*',
];

/** Writes `dir`/sw.js; returns the precache's file count and bytes. */
export async function writeServiceWorker(dir: string): Promise<{ count: number; size: number }> {
  const { count, size, warnings } = await generateSW({
    globDirectory: dir,
    globPatterns: PRECACHE,
    swDest: join(dir, 'sw.js'),
    // One file, no workbox-*.js beside it; nothing from any CDN.
    inlineWorkboxRuntime: true,
    mode: 'production',
    sourcemap: false,
    // `index.html?lang=ja`, `embed.html?preset=…`: the query is the page's own business.
    ignoreURLParametersMatching: [/.*/],
    directoryIndex: 'index.html',
    // No fallback page: other pages in the same folder (a teacher's) go to the network as ever.
    navigateFallback: undefined,
    cleanupOutdatedCaches: true,
    // The first visit's page is controlled at once; a later build waits for the reader's Reload.
    clientsClaim: true,
    skipWaiting: false,
  });
  if (warnings.length) throw new Error(`sw: ${warnings.join('; ')}`);
  return { count, size };
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const dir = process.argv[2] ?? 'dist';
  const { count, size } = await writeServiceWorker(dir);
  console.log(`sw: ${dir}/sw.js precaches ${count} files, ${(size / 1000).toFixed(0)} kB`);
}
