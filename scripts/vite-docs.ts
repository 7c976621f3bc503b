import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import GithubSlugger from 'github-slugger';
import MarkdownIt from 'markdown-it';
import anchor from 'markdown-it-anchor';
import type { Plugin } from 'vite';

/**
 * The reference pages (issue 28, item 10): docs/*.md, readable on GitHub as they are, rendered by
 * the build into dist/docs/*.html beside the site (and served so by `npm start`). Each page loads
 * the element (`../knotshift-embed.js`), so the live `<knot-shift-demo>`s written into the
 * Markdown draw; under course.html's policy (`default-src 'self'`), so a page is also a course
 * page under a strict host (e2e/docs.spec.ts).
 *
 * Links stay those GitHub follows: `embedding.md#the-iframe-embedhtml` becomes
 * `embedding.html#the-iframe-embedhtml`, `README.md` (docs' index) `index.html`; heading ids are
 * GitHub's (github-slugger), so one anchor works in both places.
 */

export const DOCS_DIR = 'docs';

/** The Content-Security-Policy of a docs page: course.html's. */
export const DOCS_POLICY = "default-src 'self'";

export interface DocPage {
  /** The file in docs/ (`embedding.md`; `README.md` is the index). */
  file: string;
  /** The built page's name in dist/docs/ (`embedding.html`, `index.html`). */
  html: string;
  /** The first heading's text. */
  title: string;
}

/** `README.md` → `index.html`, `x.md` → `x.html`. */
export const htmlName = (file: string) =>
  file === 'README.md' ? 'index.html' : file.replace(/\.md$/, '.html');

/** The page a relative Markdown link points at on the built site, or the link as it is. */
export function siteHref(href: string): string {
  const m = /^([\w.-]+\.md)(#.*)?$/.exec(href);
  return m ? htmlName(m[1]!) + (m[2] ?? '') : href;
}

/** The reading order (the index's table); a page not listed follows, by file name. */
const ORDER = [
  'README.md',
  'page.md',
  'exercises.md',
  'authoring.md',
  'classroom.md',
  'state.md',
  'embedding.md',
  'theme.md',
  'hooks.md',
  'library.md',
  'development.md',
];

/** Every page of docs/ in reading order. */
export function docPages(dir = DOCS_DIR): DocPage[] {
  const rank = (f: string) => (ORDER.includes(f) ? ORDER.indexOf(f) : ORDER.length);
  const files = readdirSync(dir)
    .filter((f) => f.endsWith('.md'))
    .sort((a, b) => rank(a) - rank(b) || a.localeCompare(b));
  return files.map((file) => {
    const text = readFileSync(join(dir, file), 'utf8');
    const title = /^# (.+)$/m.exec(text)?.[1]?.replace(/`/g, '') ?? file;
    return { file, html: htmlName(file), title };
  });
}

/** A Markdown renderer with GitHub's heading ids, the site's links and no inline styles. */
export function markdown(): ReturnType<typeof MarkdownIt> {
  // Raw HTML passes (the live elements); no linkify, no typographer: the text is as written.
  const md = new MarkdownIt({ html: true });
  let slugger = new GithubSlugger();
  md.core.ruler.before('normalize', 'docs-slugger', () => {
    slugger = new GithubSlugger();
  });
  md.use(anchor, { slugify: (s: string) => slugger.slug(s), tabIndex: false });
  // A table column's alignment is a class, not style="text-align", which the policy refuses.
  md.core.ruler.push('docs-align', (state) => {
    for (const t of state.tokens) {
      if (t.type !== 'th_open' && t.type !== 'td_open') continue;
      const style = t.attrGet('style');
      const align = style && /text-align:(\w+)/.exec(String(style))?.[1];
      if (!align) continue;
      t.attrs = (t.attrs ?? []).filter(([name]) => name !== 'style');
      t.attrJoin('class', `align-${align}`);
    }
  });
  const link = md.renderer.rules.link_open;
  md.renderer.rules.link_open = (tokens, i, options, env, self) => {
    const href = tokens[i]!.attrGet('href');
    if (href) tokens[i]!.attrSet('href', siteHref(String(href)));
    return link ? link(tokens, i, options, env, self) : self.renderToken(tokens, i, options);
  };
  return md;
}

/** A title for the navigation: before a colon or a parenthesis (`Test hooks (a contract…)`). */
const shortTitle = (title: string) => title.split(/:| \(/)[0]!;

const escapeHtml = (s: string) =>
  s.replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]!);

/** The built page for `page`: its Markdown rendered, with the docs' navigation. */
export function renderPage(page: DocPage, pages: DocPage[], dir = DOCS_DIR): string {
  const body = markdown().render(readFileSync(join(dir, page.file), 'utf8'));
  const nav = pages
    .map(
      (p) =>
        `<a href="${p.html}"${p.file === page.file ? ' aria-current="page"' : ''}>${escapeHtml(
          p.file === 'README.md' ? 'Docs' : shortTitle(p.title),
        )}</a>`,
    )
    .join('\n      ');
  return `<!doctype html>
<html lang="en">
  <head>
    <meta charset="utf-8" />
    <meta http-equiv="Content-Security-Policy" content="${DOCS_POLICY}" />
    <meta name="viewport" content="width=device-width, initial-scale=1" />
    <title>${escapeHtml(page.title)} — knotshift</title>
    <link rel="icon" href="../favicon.svg" type="image/svg+xml" />
    <link rel="stylesheet" href="../course.css" />
    <link rel="stylesheet" href="docs.css" />
    <script src="docs.js"></script>
    <script type="module" src="../knotshift-embed.js"></script>
  </head>
  <body>
    <nav class="docs-nav" aria-label="Documentation">
      <a href="../index.html">knotshift</a>
      ${nav}
    </nav>
    <main>
${body}    </main>
  </body>
</html>
`;
}

/**
 * Vite: `npm run build` writes dist/docs/*.html; `npm start` serves /docs/*.html from the
 * Markdown as it is now (and reloads the page when a file of docs/ changes).
 */
export function docsSite(): Plugin {
  return {
    name: 'knotshift-docs',
    configureServer(server) {
      server.watcher.add(DOCS_DIR);
      server.watcher.on('change', (file) => {
        if (file.includes(`/${DOCS_DIR}/`) && file.endsWith('.md'))
          server.ws.send({ type: 'full-reload' });
      });
      server.middlewares.use((req, res, next) => {
        const path = req.url?.split(/[?#]/)[0] ?? '';
        const m = /^\/docs\/(?:([\w-]+\.html))?$/.exec(path);
        if (!m) return next();
        const pages = docPages();
        const page = pages.find((p) => p.html === (m[1] ?? 'index.html'));
        if (!page) return next();
        res.setHeader('Content-Type', 'text/html; charset=utf-8');
        res.end(renderPage(page, pages));
      });
    },
    generateBundle() {
      const pages = docPages();
      for (const page of pages)
        this.emitFile({
          type: 'asset',
          fileName: `docs/${page.html}`,
          source: renderPage(page, pages),
        });
    },
  };
}
