import { mkdirSync, writeFileSync } from 'node:fs';
import type { Plugin } from 'vite';

/** Where each build writes the packages its bundle inlines (scripts/licences.ts reads them). */
export const LICENCE_LISTS = '.vite/licences';

/** A module id's package folder in node_modules (scoped or not), or null for our own sources. */
export function packageDir(id: string): string | null {
  const m = /^(.*[\\/]node_modules[\\/](?:@[^\\/]+[\\/])?[^\\/]+)[\\/]/.exec(id.replace(/^\0/, ''));
  return m ? m[1]! : null;
}

/**
 * Lists the node_modules packages whose code is in this build's output (after tree shaking), as
 * `.vite/licences/<build>.json`: their licences (d3's ISC, happy-dom's MIT, …) ask that the
 * notice go with the copy, and the bundles' minifier drops the comments that carried it.
 */
export function licenceList(): Plugin {
  let build = 'site';
  return {
    name: 'knotshift-licence-list',
    apply: 'build',
    configResolved(config) {
      build = config.build.ssr ? 'cli' : config.build.lib ? config.mode : 'site';
    },
    generateBundle(_options, bundle) {
      const dirs = new Set<string>();
      for (const c of Object.values(bundle)) {
        if (c.type !== 'chunk') continue;
        for (const id of Object.keys(c.modules)) {
          if (c.modules[id]!.renderedLength === 0) continue;
          const dir = packageDir(id);
          if (dir) dirs.add(dir);
        }
      }
      mkdirSync(LICENCE_LISTS, { recursive: true });
      writeFileSync(`${LICENCE_LISTS}/${build}.json`, JSON.stringify([...dirs].sort()));
    },
  };
}
