// The last build step for the npm package (npm run build): the files beside the bundles that only
// the package needs. `tsx scripts/package-files.ts [dist]` writes
// - THIRD-PARTY-LICENSES.txt, the notices of the packages the bundles inline (scripts/licences.ts);
// - knotshift-node.js, the root entry under Node's `node` condition (package.json "exports").
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { writeNotices } from './licences.ts';

/**
 * `import 'knotshift'` in Node (an SSR framework's server pass, a test runner): with no DOM it
 * defines nothing and `KnotShiftDemo` is undefined; where there is one (happy-dom, jsdom) it
 * loads the element as a browser does.
 */
export const NODE_ENTRY = `// knotshift under Node: the element only where there is a DOM to define it in.
const dom = typeof HTMLElement === 'function' && typeof customElements === 'object';
export const KnotShiftDemo = dom ? (await import('./knotshift-embed.js')).KnotShiftDemo : undefined;
`;

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const dir = process.argv[2] ?? 'dist';
  writeFileSync(join(dir, 'knotshift-node.js'), NODE_ENTRY);
  const n = writeNotices(dir);
  console.log(
    `package-files: ${dir}/knotshift-node.js, and ${dir}/THIRD-PARTY-LICENSES.txt (${n} packages)`,
  );
}
