// A build step after the element's bundle is written (npm run build): knotshift-embed.js's
// Subresource Integrity hash (sha384 of the exact file), written into dist/index.html as
// <meta name="knotshift-embed-integrity" content="sha384-…">, where the share dialog reads it for
// the element snippet's `integrity` (src/app/share.ts). `tsx scripts/integrity.ts [dist]`.
import { createHash } from 'node:crypto';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

/** An SRI value (`sha384-<base64>`) of a file's bytes. */
export function sri(bytes: Uint8Array): string {
  return `sha384-${createHash('sha384').update(bytes).digest('base64')}`;
}

const META = /<meta name="knotshift-embed-integrity" content="[^"]*"\s*\/?>\s*/;

/** `html` with the integrity meta set to `integrity` (replaced if there is one, else before </head>). */
export function withIntegrity(html: string, integrity: string): string {
  const tag = `<meta name="knotshift-embed-integrity" content="${integrity}" />`;
  if (META.test(html)) return html.replace(META, () => `${tag}\n    `);
  if (!html.includes('</head>')) throw new Error('integrity: index.html has no </head>');
  return html.replace('</head>', () => `  ${tag}\n  </head>`);
}

/** Writes `dir`/knotshift-embed.js's hash into `dir`/index.html; returns it. */
export function integrityIn(dir: string): string {
  let bytes: Buffer;
  try {
    bytes = readFileSync(join(dir, 'knotshift-embed.js'));
  } catch {
    throw new Error(`integrity: ${dir}/knotshift-embed.js is missing (build the element first)`);
  }
  const value = sri(bytes);
  const page = join(dir, 'index.html');
  writeFileSync(page, withIntegrity(readFileSync(page, 'utf8'), value));
  return value;
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const dir = process.argv[2] ?? 'dist';
  console.log(`integrity: ${dir}/knotshift-embed.js is ${integrityIn(dir)}`);
}
