import { existsSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { docPages, markdown, renderPage, siteHref } from '../scripts/vite-docs.ts';

// README and docs/ (issue 28, item 10): README keeps to what a newcomer needs and sends the rest
// to docs/; every relative link of either leads to a file, and every #anchor to a heading id as
// GitHub writes it (the built pages use the same ids: scripts/vite-docs.ts, e2e/docs.spec.ts).
const ROOT = resolve(import.meta.dirname, '..');
const read = (f: string) => readFileSync(join(ROOT, f), 'utf8');
const files = ['README.md', ...docPages(join(ROOT, 'docs')).map((p) => `docs/${p.file}`)];

/** The ids of the headings and raw HTML of a Markdown file, rendered as the site renders it. */
const idsOf = (file: string) =>
  new Set(
    [
      ...markdown()
        .render(read(file))
        .matchAll(/\sid="([^"]+)"/g),
    ].map((m) => m[1]!),
  );

/** Every link target of a Markdown file, as the renderer sees them. */
function links(file: string): string[] {
  const md = markdown();
  const out: string[] = [];
  const walk = (tokens: ReturnType<typeof md.parse>) => {
    for (const t of tokens) {
      if (t.type === 'link_open') out.push(String(t.attrGet('href')));
      if (t.children) walk(t.children);
    }
  };
  walk(md.parse(read(file), {}));
  return out;
}

describe('README and docs/', () => {
  it.each(files)(
    '%s: every relative link leads to a file, and its #anchor to a heading',
    (file) => {
      const all = links(file);
      if (file === 'README.md') expect(all.length).toBeGreaterThan(8);
      for (const href of all) {
        if (/^[a-z]+:/i.test(href)) continue;
        const [path, anchor] = href.split('#') as [string, string | undefined];
        const target = path ? relative(ROOT, resolve(ROOT, dirname(file), path)) : file;
        expect(existsSync(join(ROOT, target)), `${file}: ${href}`).toBe(true);
        if (anchor) {
          expect(target.endsWith('.md'), `${file}: ${href} (an anchor into Markdown)`).toBe(true);
          expect(idsOf(target).has(decodeURIComponent(anchor)), `${file}: ${href}`).toBe(true);
        }
      }
    },
  );

  it('README: the two commands, the four ways to use it, and a link to every docs page', () => {
    const readme = read('README.md');
    expect(readme).toContain('```sh\nnpm ci && npm start\n```');
    expect(readme).toContain('```sh\nnpm ci && npm test\n```');
    for (const way of ['The teaching page', 'A course page', 'The package', 'The notebook'])
      expect(readme).toContain(`### ${way}\n`);
    for (const p of docPages(join(ROOT, 'docs')))
      expect(readme, p.file).toContain(`](docs/${p.file}`);
    // What a newcomer reads in one sitting; the reference is in docs/ (it was 1,231 lines).
    expect(readme.split('\n').length).toBeLessThan(160);
  });

  it('the docs index links to every page of docs/', () => {
    const index = read('docs/README.md');
    for (const p of docPages(join(ROOT, 'docs')))
      if (p.file !== 'README.md') expect(index, p.file).toContain(`](${p.file})`);
  });

  it('the built page: links go to .html, ids are GitHub’s, no inline style, live elements kept', () => {
    const pages = docPages(join(ROOT, 'docs'));
    const page = pages.find((p) => p.file === 'state.md')!;
    const html = renderPage(page, pages, join(ROOT, 'docs'));
    expect(html).toContain('href="page.html#why-3-and-2--3-why"');
    expect(html).toContain('<h2 id="links">Links</h2>');
    expect(html).toMatch(/<knot-shift-demo curve="closed" knots="0,0;10,0;10,10;0,10"/);
    expect(html).toContain(`content="default-src 'self'"`);
    expect(html).not.toMatch(/\sstyle="/);
    expect(html).toContain(
      '<a href="state.html" aria-current="page">Links, state files and storage</a>',
    );
    const theme = renderPage(pages.find((p) => p.file === 'theme.md')!, pages, join(ROOT, 'docs'));
    // A right-aligned column would be style="text-align:right", which the policy refuses.
    const md = markdown().render('| a | b |\n| -: | :-: |\n| 1 | 2 |\n');
    expect(md).toContain('<th class="align-right">a</th>');
    expect(md).toContain('<td class="align-center">2</td>');
    expect(theme).not.toMatch(/\sstyle="/);
  });

  it('the live set of docs/authoring.md is the JSON docs/exercises.md shows', () => {
    const text = read('docs/exercises.md');
    const from = text.indexOf('### Exercise sets written by a teacher');
    const block = /```json\n([\s\S]*?)```/.exec(text.slice(from))![1]!;
    expect(JSON.parse(read('public/docs/three-questions.json'))).toEqual(JSON.parse(block));
    expect(read('docs/authoring.md')).toContain('exercise-src="three-questions.json"');
  });

  it('siteHref: Markdown pages become the built ones, anything else stays', () => {
    expect(siteHref('embedding.md#the-iframe-embedhtml')).toBe(
      'embedding.html#the-iframe-embedhtml',
    );
    expect(siteHref('README.md')).toBe('index.html');
    expect(siteHref('#links')).toBe('#links');
    expect(siteHref('https://example.org/a.md')).toBe('https://example.org/a.md');
    expect(siteHref('../LICENSE')).toBe('../LICENSE');
  });
});
