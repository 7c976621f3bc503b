// @vitest-environment happy-dom
// Issue 25, item 22: a caption with a code point XML 1.0 forbids wrote an SVG that does not open.
import { describe, expect, it } from 'vitest';
import { buildModel } from '../../../src/model/model.ts';
import { presetState } from '../../../src/model/presets.ts';
import { exportSvg } from '../../../src/view/export/svg.ts';
import { dropXmlForbidden, xmlForbidden } from '../../../src/view/export/xmlText.ts';
import { Figure } from '../../../src/view/figure/figure.ts';
import { legendEntries } from '../../../src/view/panels/legendEntries.ts';
import { NO_HANDLERS } from '../handlers.ts';

/**
 * XML 1.0 §2.2, production [2] Char, as the spec writes it: the oracle, apart from the code.
 * happy-dom's DOMParser does not check it (it reads "a\u0001b" without a parsererror), so the
 * files are held to the production here, and to Chromium's parser in e2e/refused.spec.ts.
 */
const isXmlChar = (cp: number) =>
  cp === 0x9 ||
  cp === 0xa ||
  cp === 0xd ||
  (cp >= 0x20 && cp <= 0xd7ff) ||
  (cp >= 0xe000 && cp <= 0xfffd) ||
  (cp >= 0x10000 && cp <= 0x10ffff);

/** The code points of `text` that are not XML Chars (a lone surrogate is its own code point). */
const notXml = (text: string) =>
  [...text].map((c) => c.codePointAt(0)!).filter((cp) => !isXmlChar(cp));

/** Every class XML 1.0 forbids in a string, each code point of the small ones. */
const FORBIDDEN: [string, string[]][] = [
  ['U+0000–U+0008', Array.from({ length: 9 }, (_, i) => String.fromCharCode(i))],
  ['U+000B, U+000C', ['\u000b', '\u000c']],
  ['U+000E–U+001F', Array.from({ length: 18 }, (_, i) => String.fromCharCode(0xe + i))],
  ['U+FFFE, U+FFFF', ['\ufffe', '\uffff']],
  ['a lone high surrogate', ['\ud800', '\udbff', '\ud83d']],
  ['a lone low surrogate', ['\udc00', '\udfff', '\ude00']],
];

describe('the code points XML 1.0 forbids', () => {
  it('are found and dropped exactly: every code unit alone, against the spec’s production', () => {
    for (let c = 0; c <= 0xffff; c++) {
      const s = String.fromCharCode(c);
      const allowed = isXmlChar(c);
      expect(xmlForbidden(s) === null, `U+${c.toString(16)}`).toBe(allowed);
      expect(dropXmlForbidden(`a${s}b`)).toBe(allowed ? `a${s}b` : 'ab');
    }
    // A pair is one code point beyond U+FFFF, allowed; the same halves reversed are two lone ones.
    expect(xmlForbidden('😀 \u{10ffff}')).toBeNull();
    expect(xmlForbidden('x\ude00\ud83d')).toBe('U+DE00');
    expect(dropXmlForbidden('\ud83d\ud83d\ude00\ude00')).toBe('😀');
    expect(xmlForbidden('tab\tline\ncr\r')).toBeNull();
  });
});

describe('an SVG written with such a caption', () => {
  const box = document.createElement('div');
  document.body.append(box);
  const figure = new Figure(box, NO_HANDLERS);
  figure.resize(720);
  const state = presetState('fig2')!;
  figure.render(buildModel(state), state.k, { arrows: false, labels: true });
  const write = (caption: string) =>
    exportSvg(figure.element, state, { legend: legendEntries(), caption });

  for (const [name, chars] of FORBIDDEN) {
    it(`is well-formed XML with ${name} in it, the rest of the caption kept`, () => {
      for (const ch of chars) {
        const text = write(`Fig.${ch} 1: moving P${ch}6`);
        expect(notXml(text), `U+${ch.charCodeAt(0).toString(16)}`).toEqual([]);
        const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
        expect(doc.querySelector('parsererror')).toBeNull();
        // The caption's wrap reads U+000B and U+000C as spaces (JavaScript's \s): they stay so.
        expect(doc.querySelector('#ks-export-caption text')?.textContent).toBe(
          /\s/.test(ch) ? 'Fig. 1: moving P 6' : 'Fig. 1: moving P6',
        );
      }
    });
  }
});
