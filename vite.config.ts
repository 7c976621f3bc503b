import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vite';
import { docsSite } from './scripts/vite-docs.ts';
import { knotshiftMath } from './scripts/vite-katex.ts';
import { licenceList } from './scripts/vite-licences.ts';
import { scormRuntime } from './scripts/vite-scorm.ts';

/**
 * In development, serve the two bundles that public/course.html and public/embed.html load
 * (`npm run build` writes the real ones into dist/): the element as a module, the iframe page's
 * script as a classic script that imports the sources (by absolute URL, see below).
 */
function devBundles(): Plugin {
  return {
    name: 'knotshift-dev-bundles',
    apply: 'serve',
    configureServer(server) {
      server.middlewares.use((req, res, next) => {
        const path = req.url?.split('?')[0];
        const body =
          path === '/knotshift-embed.js'
            ? "export * from '/src/embed/index.ts';\n"
            : path === '/knotshift-frame.js'
              ? // An absolute URL: in embed.html's sandboxed frame (an opaque origin) this classic
                // script counts as CORS-cross-origin, so import() gets no base URL to resolve
                // '/src/…' against ("Failed to resolve module specifier"). The modules themselves
                // load cross-origin, which server.cors below allows.
                "import(new URL('/src/embed/frame.ts', document.currentScript.src).href);\n"
              : null;
        if (body === null) return next();
        res.setHeader('Content-Type', 'text/javascript');
        res.end(body);
      });
    },
  };
}

/**
 * Some d3 imports a d3 package makes, redirected to our own module (for that importer only:
 * anything else importing these packages gets the real ones):
 * - d3-zoom imports d3-transition only to interrupt zoom transitions, and d3-interpolate only to
 *   animate them; the figure never starts one, so it gets a no-op `interrupt` and a throwing
 *   `interpolateZoom` (src/view/figure/noTransitions.ts; −4.4 kB gzip);
 * - d3-scale's default interpolator is d3-interpolate's general one (numbers, colours, dates,
 *   strings), which brings d3-color (4 kB); every scale here maps numbers to pixels, so it gets
 *   number interpolation alone (src/view/scaleNumbers.ts, tested against d3-interpolate).
 */
const D3_REDIRECTS: { importer: string; sources: string[]; to: string }[] = [
  {
    importer: 'd3-zoom',
    sources: ['d3-transition', 'd3-interpolate'],
    to: 'src/view/figure/noTransitions.ts',
  },
  { importer: 'd3-scale', sources: ['d3-interpolate'], to: 'src/view/scaleNumbers.ts' },
];

function d3Redirects(): Plugin {
  const rules = D3_REDIRECTS.map((r) => ({
    ...r,
    importer: `/node_modules/${r.importer}/`,
    to: fileURLToPath(new URL(`./${r.to}`, import.meta.url)),
  }));
  return {
    name: 'knotshift-d3-redirects',
    enforce: 'pre',
    resolveId(source, importer) {
      const rule = rules.find((r) => importer?.includes(r.importer) && r.sources.includes(source));
      return rule?.to ?? null;
    },
  };
}

/**
 * The built teaching page's Content-Security-Policy, as strict as course.html's: its own files, and
 * blob: images for Save PNG (drawn from a blob: SVG). Build only: the dev server injects styles
 * inline for hot reloading, which this policy refuses.
 */
export const PAGE_POLICY =
  "default-src 'self'; img-src 'self' blob:; base-uri 'self'; form-action 'none'";

function pagePolicy(): Plugin {
  return {
    name: 'knotshift-page-policy',
    apply: 'build',
    // Right after <meta charset>, before every script and stylesheet it governs.
    transformIndexHtml(html) {
      const charset = '<meta charset="utf-8" />';
      if (!html.includes(charset))
        throw new Error(`knotshift-page-policy: no ${charset} in the page`);
      return html.replace(
        charset,
        () =>
          `${charset}\n    <meta http-equiv="Content-Security-Policy" content="${PAGE_POLICY}" />`,
      );
    },
  };
}

/**
 * The site's pages: the teaching page and the live classroom's teacher page (docs/classroom.md).
 * Only for the site's build: the library builds (vite.lib.config.ts, which extends this config)
 * have entries of their own.
 */
function sitePages(): Plugin {
  return {
    name: 'knotshift-site-pages',
    apply: 'build',
    config(config) {
      if (config.build?.lib) return;
      return {
        build: {
          rolldownOptions: {
            input: {
              index: fileURLToPath(new URL('./index.html', import.meta.url)),
              classroom: fileURLToPath(new URL('./classroom.html', import.meta.url)),
            },
          },
        },
      };
    },
  };
}

export default defineConfig({
  // Relative URLs in every built page and bundle, so dist/ works from any folder it is copied to
  // (a GitHub Pages project site, https://school.example/knotshift/): no '/assets/…' from the root.
  base: './',
  // TeX → MathML at build time (virtual:knotshift-math), so KaTeX never reaches the browser.
  plugins: [
    knotshiftMath(),
    scormRuntime(),
    devBundles(),
    d3Redirects(),
    pagePolicy(),
    licenceList(),
    docsSite(),
    sitePages(),
  ],
  // Pre-bundled packages per checkout, not in node_modules/.vite: worktrees share one node_modules
  // (a symlink), and a dev server re-optimizing there breaks the imports of every other one.
  cacheDir: '.vite',
  // Scan only the real entries (public/*.html load the built bundles, not sources) and the test
  // hosts, whose packages (reveal.js, React) would otherwise be found late and reload the page.
  optimizeDeps: { entries: ['index.html', 'classroom.html', 'bench/*.html', 'e2e/hosts/*.html'] },
  // The sandboxed iframe of embed.html has an opaque origin; in development its module imports
  // are cross-origin requests (the built page uses a classic script and needs no CORS).
  server: { host: '127.0.0.1', port: 5173, strictPort: false, cors: { origin: '*' } },
  preview: { host: '127.0.0.1', port: 4173 },
  build: { target: 'es2022' },
});
