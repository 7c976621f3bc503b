import { defineConfig, mergeConfig } from 'vite';
import base from './vite.config.ts';

/**
 * Library bundles, one per mode (`vite build -c vite.lib.config.ts --mode embed|frame|spline`):
 * - embed:  dist/knotshift-embed.js, the <knot-shift-demo> element, one ES module with d3 inside;
 * - frame:  dist/knotshift-frame.js, embed.html's classic script (the element plus postMessage);
 * - spline: dist/spline/index.js, the math alone (no d3, no DOM), and dist/spline/paper.js,
 *   the paper's printed tables and errata (sharing a chunk with the math), and
 *   dist/spline/catmull-rom.js, the Catmull–Rom comparison.
 */
export default defineConfig(({ mode }) => {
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
  }[mode];
  if (!lib)
    throw new Error(`vite.lib.config.ts: --mode must be embed, frame or spline (got ${mode})`);
  return mergeConfig(base, {
    publicDir: false,
    build: {
      lib,
      outDir: 'dist',
      emptyOutDir: false,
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
          // The element's chunks in a folder of their own, each part's named after its folder
          // (src/parts/<id>/), so npm run size and a host's network panel can tell them apart.
          chunkFileNames:
            mode === 'spline'
              ? 'spline/[name]-[hash].js'
              : (chunk: { facadeModuleId?: string | null }) => {
                  const part = chunk.facadeModuleId?.match(/src\/parts\/([^/]+)\//)?.[1];
                  return `chunks/${part ?? '[name]'}-[hash].js`;
                },
        },
      },
    },
  });
});
