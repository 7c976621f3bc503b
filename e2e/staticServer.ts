// A tiny static server for the built site, as a teacher's host serves it: dist/ under any folder
// (`/some/folder/`), with the headers a host chooses (say Access-Control-Allow-Origin), on a free
// port of 127.0.0.1. Anything outside the folder or not in dist/ is a 404, which the server records.
import { readFile, stat } from 'node:fs/promises';
import { createServer, type OutgoingHttpHeaders } from 'node:http';
import type { AddressInfo } from 'node:net';
import { extname, join, normalize, resolve } from 'node:path';

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.json': 'application/json',
  '.webmanifest': 'application/manifest+json',
  '.txt': 'text/plain; charset=utf-8',
};

/** A running server: its folder's URL (ending in '/'), the paths it answered 404, and close(). */
export interface StaticSite {
  url: string;
  origin: string;
  missing: string[];
  /** Files of the test's own (path → text, typed by its extension, else HTML), served at any
   * path before dist/'s, read at each request (a page on this origin, a changed file). */
  pages: Record<string, string>;
  close(): Promise<void>;
}

/** Serves `dir` at `folder` (e.g. '/some/folder/'); `headers` go on every file it serves. */
export async function serveStatic(
  dir: string,
  folder: string,
  headers: OutgoingHttpHeaders = {},
): Promise<StaticSite> {
  if (!folder.startsWith('/') || !folder.endsWith('/'))
    throw new Error(`serveStatic: the folder must start and end with '/' (got ${folder})`);
  const root = resolve(dir);
  const missing: string[] = [];
  const pages: Record<string, string> = {};
  const server = createServer(async (req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    const page = pages[path];
    if (page !== undefined) {
      res.writeHead(200, { 'Content-Type': TYPES[extname(path)] ?? TYPES['.html'], ...headers });
      res.end(page);
      return;
    }
    const rel = path.startsWith(folder) ? path.slice(folder.length) || 'index.html' : null;
    const file =
      rel === null ? '' : normalize(join(root, rel.endsWith('/') ? `${rel}index.html` : rel));
    try {
      // Nothing outside the folder, nothing above dist/ ('..'), files only.
      if (!file.startsWith(root) || !(await stat(file)).isFile()) throw new Error(path);
      const body = await readFile(file);
      res.writeHead(200, {
        'Content-Type': TYPES[extname(file)] ?? 'application/octet-stream',
        ...headers,
      });
      res.end(body);
    } catch {
      missing.push(path);
      res.writeHead(404, { 'Content-Type': 'text/plain' });
      res.end(`not found: ${path}`);
    }
  });
  await new Promise<void>((ok) => server.listen(0, '127.0.0.1', ok));
  const { port } = server.address() as AddressInfo;
  const origin = `http://127.0.0.1:${port}`;
  return {
    origin,
    url: `${origin}${folder}`,
    missing,
    pages,
    close: () =>
      new Promise((ok) => {
        server.close(() => ok());
        // A browser keeps its connections open; close() alone would wait for them.
        server.closeAllConnections();
      }),
  };
}
