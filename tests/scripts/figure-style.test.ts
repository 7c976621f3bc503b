import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  figureStyle,
  fromSources,
  generate,
  OUTPUT,
  parseRules,
  resolveVars,
} from '../../scripts/figure-style.ts';
import { FIGURE_STYLE, TOKENS } from '../../src/view/export/figureStyle.ts';

describe('scripts/figure-style.ts', () => {
  it('src/view/export/figureStyle.ts is what the stylesheets give (run npm run styles if not)', () => {
    const { tokens, entries } = fromSources();
    expect(TOKENS).toEqual(Object.fromEntries(tokens));
    expect(FIGURE_STYLE).toEqual(entries);
    expect(readFileSync(OUTPUT, 'utf8')).toBe(generate());
  });

  it('resolves every value of the table: no var(), colours as hex', () => {
    for (const [selector, style] of FIGURE_STYLE)
      for (const [p, v] of Object.entries(style)) {
        expect(v, `${selector} ${p}`).not.toMatch(/var\(/);
        if (p === 'fill' || p === 'stroke')
          expect(v, `${selector} ${p}`).toMatch(/^(#[0-9a-f]{6}|none|transparent|context-stroke)$/);
      }
  });

  it('resolves var() through private copies to the fallback, nested', () => {
    const vars = new Map([['--_a', 'var(--ks-a, var(--ks-b, #123456))']]);
    expect(resolveVars('1px solid var(--_a)', vars)).toBe('1px solid #123456');
    expect(resolveVars('var(--ks-x, a, b)', vars)).toBe('a, b');
    expect(() => resolveVars('var(--ks-x)', vars)).toThrow(/--ks-x/);
  });

  it('reads at-rules as conditions and skips statements and comments', () => {
    const rules = parseRules(
      '@import "x.css"; /* a { b: c } */ .a, .b { fill: red; font: 12px "A, B" } @media print { .c { d: e } }',
    );
    expect(rules).toEqual([
      {
        selectors: ['.a', '.b'],
        declarations: [
          ['fill', 'red'],
          ['font', '12px "A, B"'],
        ],
        conditions: [],
      },
      { selectors: ['.c'], declarations: [['d', 'e']], conditions: ['@media print'] },
    ]);
  });

  it('orders by specificity, then source; expands font; leaves out states and conditions', () => {
    const tokens = '.ks-app { --_ink: var(--ks-ink, #111111); --_f: var(--ks-f, serif) }';
    const app = '.ks-app { font: 15px / 1.45 var(--_f); color: red } .other { font-size: 9px }';
    const figure = `.x .y { fill: var(--_ink) } .y { fill: none; cursor: grab }
      .y:hover { fill: red } @media print { .y { fill: black } } .z { position: relative }
      .y { font: bold 12px var(--_f) }`;
    expect(figureStyle({ tokens, app, figure })).toEqual([
      [
        '.ks-figure',
        {
          'font-style': 'normal',
          'font-weight': '400',
          'font-size': '15px',
          'font-family': 'serif',
        },
      ],
      ['.y', { fill: 'none' }],
      [
        '.y',
        {
          'font-style': 'normal',
          'font-weight': 'bold',
          'font-size': '12px',
          'font-family': 'serif',
        },
      ],
      ['.x .y', { fill: '#111111' }],
    ]);
  });
});
