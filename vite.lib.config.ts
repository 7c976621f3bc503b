import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { defineConfig, mergeConfig, type Plugin } from 'vite';
import base from './vite.config.ts';

/**
 * Library bundles, one per mode (`vite build -c vite.lib.config.ts --mode embed|frame|spline`):
 * - embed:  dist/knotshift-embed.js, the <knot-shift-demo> element, one ES module with d3 inside;
 * - frame:  dist/knotshift-frame.js, embed.html's classic script (the element plus postMessage);
 * - testing: dist/testing/index.js, the Playwright helper (knotshift/testing);
 * - spline-cjs: dist/spline/index.cjs; cli: dist/cli/knotshift.js (the package's bin);
 * - spline-degrees: dist/spline/degrees.js, degree 2–5 and other spacings, self-contained;
 * - widget: python/src/knotshift/static/knotshift-widget.js, the notebook widget's front end
 *   (src/embed/anywidget.ts): the element with every part inline, one file (anywidget imports it
 *   from a blob URL, where the element's lazy chunks would not resolve);
 * - spline: dist/spline/index.js, the math alone (no d3, no DOM), and dist/spline/paper.js,
 *   the paper's printed tables and errata (sharing a chunk with the math), and
 *   dist/spline/catmull-rom.js, the Catmull–Rom comparison.
 */
/**
 * The element's core: the modules a figure-only element runs (the entry and what it imports
 * statically, after tree shaking). The embed build runs twice: the first pass writes their ids
 * here, the second puts exactly those into one chunk, so such a page fetches two files instead
 * of twenty — each file's gzip starts afresh, and twenty cost about 5 kB more than one.
 */
const CORE_PASS = '.vite/core-pass';
/** The default element's parts in chunks (registry.ts, byDefault), and the export menu. */
const DEFAULT_PARTS =
  /src[\\/]parts[\\/](tables|decay|differences|findings|errata)[\\/]part\.ts$|exportMenu\.ts$/;
const CORE_LIST = `${CORE_PASS}/core-modules.json`;
/** Where the widget build writes the Python package's ES module (a build product, git-ignored). */
const WIDGET_DIR = 'python/src/knotshift/static';

/** Writes CORE_LIST: every module of the chunks the entry loads statically. */
function listCore(): Plugin {
  return {
    name: 'knotshift-list-core',
    generateBundle(_options, bundle) {
      const chunks = new Map(
        Object.values(bundle).flatMap((c) =>
          c.type === 'chunk' ? [[c.fileName, c] as const] : [],
        ),
      );
      const core = new Set<string>();
      const walk = (file: string) => {
        const c = chunks.get(file);
        if (!c || core.has(file)) return;
        core.add(file);
        for (const i of c.imports) walk(i);
      };
      for (const c of chunks.values()) if (c.isEntry) walk(c.fileName);
      const ids = [...core].flatMap((f) => chunks.get(f)!.moduleIds);
      // What the default element's parts share beyond the core, in one chunk of its own too.
      const uses = new Map<string, number>();
      for (const c of chunks.values()) {
        if (!DEFAULT_PARTS.test(c.facadeModuleId ?? '')) continue;
        const seen = new Set<string>();
        const visit = (file: string) => {
          const d = chunks.get(file);
          if (!d || core.has(file) || seen.has(file)) return;
          seen.add(file);
          for (const i of [...d.imports, ...d.dynamicImports]) if (i !== file) visit(i);
        };
        for (const i of c.imports) visit(i);
        for (const f of seen)
          for (const id of chunks.get(f)!.moduleIds) uses.set(id, (uses.get(id) ?? 0) + 1);
      }
      const shared = [...uses].filter(([, n]) => n >= 2).map(([id]) => id);
      mkdirSync(CORE_PASS, { recursive: true });
      writeFileSync(CORE_LIST, JSON.stringify({ core: ids, shared }));
    },
  };
}

/**
 * The package's `knotshift` command for Node: src/cli/bin.ts with everything it imports inside
 * (happy-dom, which draws the figure's SVG, and d3), so it needs no dependency at run time.
 */
function cliBuild() {
  return mergeConfig(base, {
    publicDir: false,
    ssr: { noExternal: true, target: 'node' },
    build: {
      ssr: 'src/cli/bin.ts',
      outDir: 'dist/cli',
      emptyOutDir: true,
      target: 'node20',
      sourcemap: false,
      minify: true,
      rolldownOptions: {
        output: {
          entryFileNames: 'knotshift.js',
          banner: '#!/usr/bin/env node',
          codeSplitting: false,
        },
      },
    },
  });
}

export default defineConfig(({ mode }) => {
  if (mode === 'cli') return cliBuild();
  // First pass (KNOTSHIFT_CORE=list): list the core; second (the default): group it.
  const listing = process.env.KNOTSHIFT_CORE === 'list';
  const listed: { core: string[]; shared: string[] } | null =
    mode === 'embed' && !listing && existsSync(CORE_LIST)
      ? JSON.parse(readFileSync(CORE_LIST, 'utf8'))
      : null;
  const coreIds = listed && new Set(listed.core);
  const sharedIds = listed && new Set(listed.shared);
  const lib = {
    embed: {
      entry: 'src/embed/index.ts',
      formats: ['es' as const],
      fileName: () => 'knotshift-embed.js',
    },
    frame: {
      entry: 'src/embed/frame.ts',
      formats: ['iife' as const],
      name: 'knotshiftFrame',
      fileName: () => 'knotshift-frame.js',
    },
    spline: {
      entry: {
        index: 'src/spline/math.ts',
        paper: 'src/spline/paper-content.ts',
        'catmull-rom': 'src/spline/catmullRom.ts',
      },
      formats: ['es' as const],
      fileName: (_format: string, name: string) => `spline/${name}.js`,
    },
    // knotshift/testing: the Playwright helper (it imports only types from @playwright/test).
    testing: {
      entry: 'src/testing/index.ts',
      formats: ['es' as const],
      fileName: () => 'testing/index.js',
    },
    widget: {
      entry: 'src/embed/anywidget.ts',
      formats: ['es' as const],
      fileName: () => 'knotshift-widget.js',
    },
    // knotshift/spline/degrees: degree 2–5 and chord/centripetal spacing (issue 27), one file
    // with the cubic code it reuses inside, so the ./spline math and its chunks are untouched.
    'spline-degrees': {
      entry: 'src/spline/degrees.ts',
      formats: ['es' as const],
      fileName: () => 'spline/degrees.js',
    },
    // `require('knotshift/spline')`: the math alone as one CommonJS file.
    'spline-cjs': {
      entry: 'src/spline/math.ts',
      formats: ['cjs' as const],
      fileName: () => 'spline/index.cjs',
    },
  }[mode];
  if (!lib)
    throw new Error(
      `vite.lib.config.ts: --mode must be embed, frame, widget, spline, spline-degrees, spline-cjs, testing or cli (got ${mode})`,
    );
  return mergeConfig(base, {
    plugins: listing ? [listCore()] : [],
    publicDir: false,
    build: {
      lib,
      // The listing pass writes its bundle aside: only its list of modules is kept.
      outDir: listing ? CORE_PASS : mode === 'widget' ? WIDGET_DIR : 'dist',
      emptyOutDir: listing || mode === 'widget',
      sourcemap: false,
      // Terser: 1.4 kB gzip smaller than the default (oxc) on the element, which is held to a
      // 96 kB ceiling (npm run size).
      minify: 'terser',
      // Three compress passes, and ES2020 modules for the two ES bundles (the frame's IIFE keeps
      // its global): −0.9 kB gzip on the element.
      terserOptions: {
        ecma: 2020,
        module: mode !== 'frame',
        compress: { passes: 3 },
      },
      // Vite keeps whitespace in ES library builds (for the consumer's tree shaking); these
      // bundles are shipped as they are, so minify them fully.
      rolldownOptions: {
        output: {
          minify: true,
          ...(mode === 'widget' || mode === 'spline-degrees' ? { codeSplitting: false } : {}),
          ...(coreIds
            ? {
                codeSplitting: {
                  groups: [
                    { name: 'core', test: (id: string) => coreIds.has(id), priority: 2 },
                    { name: 'parts', test: (id: string) => sharedIds!.has(id), priority: 1 },
                  ],
                },
              }
            : {}),
          // The element's chunks in a folder of their own, each part's named after its folder
          // (src/parts/<id>/), so npm run size and a host's network panel can tell them apart.
          chunkFileNames:
            mode === 'spline'
              ? 'spline/[name]-[hash].js'
              : (chunk: { facadeModuleId?: string | null }) => {
                  // A part's own chunk is named after its folder; another chunk of its folder
                  // (the toolbar's export menu, its handlers) after the folder and the file.
                  const m = chunk.facadeModuleId?.match(/src\/parts\/([^/]+)\/([^/]+)\.ts$/);
                  const name = !m
                    ? '[name]'
                    : /^(part|index)$/.test(m[2]!)
                      ? m[1]
                      : `${m[1]}-${m[2]}`;
                  return `chunks/${name}-[hash].js`;
                },
        },
      },
    },
  });
});
