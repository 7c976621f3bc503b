// The built site for bench:drag and bench:load: dist/ as a teacher hosts it (`npm run build`), and
// beside it the bench's own pages (bench/empty.html, bench/jsxgraph.html) built by Vite into a
// temporary directory, so every page measured is a production bundle served statically. Vite's
// JavaScript API takes no process lock (only its command line does, hence `--bypass-lock` there),
// so this runs beside anyone's dev server or preview of the same checkout.
import { execSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { build, type PreviewServer, preview } from 'vite';

const ROOT = path.dirname(path.dirname(fileURLToPath(import.meta.url)));

/** The two static servers: the site's root (`/index.html`, …) and the bench pages' folder. */
export interface BenchSite {
  site: string;
  /** Where `empty.html` and `jsxgraph.html` are (Vite keeps their `bench/` folder). */
  bench: string;
  close(): Promise<void>;
}

/**
 * Builds dist/ with `npm run build` (unless `rebuild` is false and dist/ already holds a site),
 * builds the bench pages, and serves both on free ports of 127.0.0.1.
 */
export async function benchSite(rebuild: boolean): Promise<BenchSite> {
  if (rebuild || !existsSync(path.join(ROOT, 'dist/index.html'))) {
    console.log('npm run build …');
    execSync('npm run build', { cwd: ROOT, stdio: ['ignore', 'ignore', 'inherit'] });
  }
  const pages = mkdtempSync(path.join(tmpdir(), 'knotshift-bench-'));
  await build({
    configFile: false,
    root: ROOT,
    base: './',
    logLevel: 'error',
    build: {
      outDir: pages,
      emptyOutDir: true,
      target: 'es2022',
      rolldownOptions: {
        input: ['empty.html', 'jsxgraph.html'].map((f) => path.join(ROOT, 'bench', f)),
      },
    },
  });
  const serve = async (outDir?: string): Promise<[PreviewServer, string]> => {
    const server = await preview({
      ...(outDir ? { configFile: false, root: ROOT, build: { outDir } } : { root: ROOT }),
      preview: { host: '127.0.0.1', port: 0, strictPort: true },
      logLevel: 'error',
    });
    const { port } = server.httpServer.address() as { port: number };
    return [server, `http://127.0.0.1:${port}`];
  };
  const [siteServer, site] = await serve();
  const [benchServer, bench] = await serve(pages);
  return {
    site,
    bench: `${bench}/bench`,
    async close() {
      await siteServer.close();
      await benchServer.close();
      rmSync(pages, { recursive: true, force: true });
    },
  };
}
