import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { embedPolicy, inlineEmbed } from '../../scripts/inline-embed.ts';

const TEMPLATE = readFileSync('public/embed.html', 'utf8');
const sha = (text: string) => `'sha256-${createHash('sha256').update(text).digest('base64')}'`;
/** The text between the tags, as the HTML parser hands it to CSP. */
const between = (html: string, tag: string) => {
  const all = [...html.matchAll(new RegExp(`<${tag}>([\\s\\S]*?)</${tag}>`, 'g'))];
  expect(all).toHaveLength(1);
  return all[0]![1]!;
};
const policyOf = (html: string) =>
  /<meta http-equiv="Content-Security-Policy" content="([^"]*)"/.exec(html)![1]!;

describe('inlineEmbed (embed.html for an opaque-origin frame, issue 15 defect 3)', () => {
  const js = 'document.body.append("$& $1 x");\n';
  const css = 'body { margin: 0; }\n';
  const html = inlineEmbed(TEMPLATE, js, css);

  it('carries the script and the stylesheet inline and fetches neither file', () => {
    expect(between(html, 'script')).toBe(js);
    expect(between(html, 'style')).toBe(css);
    expect(html).not.toMatch(/src=|href=/);
    // The script runs after <body> exists (frame.ts appends the element to it).
    expect(html.indexOf('<script>')).toBeGreaterThan(html.indexOf('<body>'));
  });

  it('allows exactly those two texts by hash, and nothing by origin, inline or eval', () => {
    const policy = policyOf(html);
    expect(policy).toBe(embedPolicy(js, css));
    const directives = new Map(
      policy.split(';').map((d) => {
        const [name, ...sources] = d.trim().split(/\s+/);
        return [name!, sources];
      }),
    );
    expect(directives.get('default-src')).toEqual(["'none'"]);
    expect(directives.get('script-src')).toEqual([sha(between(html, 'script'))]);
    expect(directives.get('style-src')).toEqual([sha(between(html, 'style'))]);
    expect(policy).not.toMatch(/'self'|unsafe-|\*|https?:|data:/);
  });

  it('refuses text that would end the inline element early, and a template without its tags', () => {
    expect(() => inlineEmbed(TEMPLATE, 'x = "</script>";', css)).toThrow(/<\/script/);
    expect(() => inlineEmbed(TEMPLATE, 'x = "<!--";', css)).toThrow(/<!--/);
    expect(() => inlineEmbed(TEMPLATE, js, 'a::after { content: "</style>" }')).toThrow(/style/);
    expect(() => inlineEmbed(html, js, css)).toThrow(/lacks the embed.css link/);
  });
});
