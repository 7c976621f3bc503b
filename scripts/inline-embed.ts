// The last build step: dist/embed.html with its script and stylesheet inline, allowed by their
// SHA-256 hashes instead of 'self' (issue 15, defect 3). In an opaque-origin frame
// (<iframe sandbox="allow-scripts">) WebKit's 'self' matches nothing, so a policy of
// `default-src 'self'` blocks the page's own files and the frame stays blank; a policy that names
// only hashes loads the same everywhere and still refuses any other script, inline or not, eval,
// and every other origin. `tsx scripts/inline-embed.ts [dist]` rewrites dist/embed.html and writes
// dist/embed.csp.txt, the policy as one line, for a host that sends it as an HTTP header too.
import { createHash } from 'node:crypto';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

/** The placeholders public/embed.html must hold (the dev server serves it as it is). */
const CSP_META = /<meta http-equiv="Content-Security-Policy" content="[^"]*"\s*\/>/;
const CSS_LINK = /<link rel="stylesheet" href="embed\.css"\s*\/>/;
/** The script tag, with the comment above it that explains the classic script (moot once inline). */
const SCRIPT_TAG =
  /(?:<!--(?:(?!-->)[\s\S])*-->\s*)?<script src="knotshift-frame\.js"( defer)?><\/script>\s*/;

/** CSP's hash source of a script's or style's text, exactly as it stands between the tags. */
export function hashSource(text: string): string {
  return `'sha256-${createHash('sha256').update(text, 'utf8').digest('base64')}'`;
}

/** The frame's policy: nothing by default; the one script and the one stylesheet by hash; blob:
 * images for Save PNG (drawn from a blob: SVG); no <base>, no form posts. */
export function embedPolicy(js: string, css: string): string {
  return [
    "default-src 'none'",
    `script-src ${hashSource(js)}`,
    `style-src ${hashSource(css)}`,
    'img-src blob:',
    "base-uri 'none'",
    "form-action 'none'",
  ].join('; ');
}

/**
 * embed.html with `js` and `css` inline and a policy allowing just them. The script moves to the
 * end of <body> (an inline script cannot be deferred; frame.ts appends to document.body).
 */
export function inlineEmbed(template: string, js: string, css: string): string {
  for (const [what, re] of [
    ['the CSP meta', CSP_META],
    ['the embed.css link', CSS_LINK],
    ['the knotshift-frame.js script', SCRIPT_TAG],
  ] as const) {
    if (!re.test(template)) throw new Error(`inline-embed: embed.html lacks ${what}`);
  }
  // Text that would end the element early or change how the HTML parser reads it.
  if (/<\/script|<!--|<script/i.test(js))
    throw new Error('inline-embed: the script contains </script, <script or <!--');
  if (/<\/style/i.test(css)) throw new Error('inline-embed: the stylesheet contains </style');
  const body = js.endsWith('\n') ? js : `${js}\n`;
  // Functions as replacements, so "$&" or "$1" in the code is not read as a pattern.
  return template
    .replace(
      CSP_META,
      () =>
        `<meta http-equiv="Content-Security-Policy" content="${embedPolicy(body, css).replaceAll('"', '&quot;')}" />`,
    )
    .replace(CSS_LINK, () => `<style>${css}</style>`)
    .replace(SCRIPT_TAG, '')
    .replace('</body>', () => `<script>${body}</script>\n  </body>`);
}

/** Rewrites `dir`/embed.html from `dir`/knotshift-frame.js and `dir`/embed.css. */
export function inlineEmbedIn(dir: string): string {
  const read = (f: string) => readFileSync(join(dir, f), 'utf8');
  const js = read('knotshift-frame.js');
  const css = read('embed.css');
  const html = inlineEmbed(read('embed.html'), js, css);
  writeFileSync(join(dir, 'embed.html'), html);
  const policy = embedPolicy(js.endsWith('\n') ? js : `${js}\n`, css);
  writeFileSync(join(dir, 'embed.csp.txt'), `${policy}\n`);
  return policy;
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const dir = process.argv[2] ?? 'dist';
  const policy = inlineEmbedIn(dir);
  console.log(`inline-embed: ${dir}/embed.html is self-contained; its policy: ${policy}`);
}
