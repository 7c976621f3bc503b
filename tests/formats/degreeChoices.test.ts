import { describe, expect, it } from 'vitest';
import { formatLink, parseLink, parseLinkParams } from '../../src/formats/link.ts';
import { fromPlain, toPlain } from '../../src/formats/plainState.ts';
import { parseStateJson, stateToJson } from '../../src/formats/stateFile.ts';
import { ja } from '../../src/i18n/ja.ts';
import { presetState } from '../../src/model/presets.ts';
import {
  type AppState,
  choices,
  cloneState,
  degreeOf,
  sameState,
  spacingOf,
} from '../../src/model/state.ts';

// Issue 27: degree and spacing are state — in the link, the file (version 3), el.state and the
// element's attributes — and absent at their defaults (3, uniform).
const fig2 = presetState('fig2')!;
const beyond: AppState = { ...fig2, degree: 5, spacing: 'chord' };

describe('degree and spacing in the state', () => {
  it('default to the paper (3, uniform) and are left out there', () => {
    expect(degreeOf(fig2)).toBe(3);
    expect(spacingOf(fig2)).toBe('uniform');
    expect(choices({ ...fig2, degree: 3, spacing: 'uniform' })).toEqual({});
    expect(choices(beyond)).toEqual({ degree: 5, spacing: 'chord' });
  });

  it('are part of sameState and cloneState', () => {
    expect(sameState(fig2, { ...fig2, degree: 3 })).toBe(true);
    expect(sameState(fig2, { ...fig2, degree: 2 })).toBe(false);
    expect(sameState(fig2, { ...fig2, spacing: 'centripetal' })).toBe(false);
    const c = cloneState(beyond);
    expect(c.degree).toBe(5);
    expect(c.spacing).toBe('chord');
    expect(sameState(c, beyond)).toBe(true);
  });
});

describe('the link', () => {
  it('an old link means what it meant; no degree= or spacing= at the defaults', () => {
    const link = formatLink(fig2);
    expect(link).not.toMatch(/degree=|spacing=/);
    const r = parseLink(link);
    expect(r.ok && r.state).toEqual(fig2);
    const named = parseLink(`${link}&degree=3&spacing=uniform`);
    expect(named.ok && formatLink(named.state)).toBe(link);
  });

  it('carries them and reads them back exactly, also with a preset', () => {
    const link = formatLink(beyond);
    expect(link).toMatch(/&degree=5&spacing=chord$/);
    const r = parseLink(link);
    expect(r.ok && sameState(r.state, beyond)).toBe(true);
    expect(r.ok && r.state.degree).toBe(5);
    const p = parseLink('preset=fig2&degree=2');
    expect(p.ok && p.state.degree).toBe(2);
    expect(p.ok && p.state.k).toBe(fig2.k);
  });

  it('refuses garbage with one sentence (English and Japanese)', () => {
    for (const [bad, msg] of [
      ['degree=6', /^degree must be one of 2, 3, 4, 5 \(got "6"\)/],
      ['degree=5.0', /^degree must be one of 2, 3, 4, 5 \(got "5.0"\)/],
      ['degree=', /^degree must be one of/],
      ['spacing=arc', /^spacing must be one of uniform, chord, centripetal \(got "arc"\)/],
    ] as const) {
      const r = parseLink(`${formatLink(fig2)}&${bad}`);
      expect(!r.ok && r.error, bad).toMatch(msg);
    }
    const j = parseLink(`${formatLink(fig2)}&degree=7`, ja.link);
    expect(!j.ok && j.error).toMatch(/^degree には 2, 3, 4, 5 のいずれか/);
  });

  it('refuses a degree the knots are too few for, and chord spacing over equal neighbours', () => {
    const few = parseLink('curve=open&knots=0,0;1,1;2,0;3,1&degree=5');
    expect(!few.ok && few.error).toBe('Degree 5 needs at least 6 knots (this curve has 4).');
    const same = parseLink('curve=open&knots=0,0;1,1;1,1;3,1&spacing=chord');
    expect(!same.ok && same.error).toMatch(/P2 and P3 are the same point/);
    // Uniform spacing measures no chords: the same knots are fine there.
    expect(parseLink('curve=open&knots=0,0;1,1;1,1;3,1').ok).toBe(true);
    const control = parseLink(`${formatLink(fig2)}&mode=control&degree=4`);
    expect(!control.ok && control.error).toMatch(/for the uniform cubic/);
  });

  it('reads the element attributes (decoded keys) the same way', () => {
    const params = new Map([
      ['preset', 'fig2'],
      ['degree', '4'],
      ['spacing', 'centripetal'],
    ]);
    const r = parseLinkParams(params);
    expect(r.ok && choices(r.state)).toEqual({ degree: 4, spacing: 'centripetal' });
  });
});

describe('the state file, version 3', () => {
  it('writes degree and spacing always and reads them back', () => {
    const text = stateToJson(beyond);
    expect(text).toMatch(/"version": 3,/);
    expect(text).toMatch(/"degree": 5,\n {2}"spacing": "chord"/);
    const r = parseStateJson(text);
    expect(r.ok && sameState(r.state, beyond)).toBe(true);
    const plain = parseStateJson(stateToJson(fig2));
    expect(plain.ok && plain.state).toEqual(fig2);
  });

  it('a version 2 file loads with the defaults; one naming degree is refused', () => {
    const v2 = stateToJson(fig2)
      .replace('"version": 3', '"version": 2')
      .replace(/ {2}"degree": 3,\n {2}"spacing": "uniform",\n/, '');
    expect(v2).not.toMatch(/degree|spacing/);
    const r = parseStateJson(v2);
    expect(r.ok && r.state).toEqual(fig2);
    const bad = parseStateJson(v2.replace('"curve"', '"degree": 5,\n  "curve"'));
    expect(!bad.ok && bad.error).toMatch(
      /Unknown key "degree" in the file \(known: format, version, curve, knots, k, d, mode, end, compare\)/,
    );
  });

  it('refuses a bad degree, a degree as a string of another kind, and too few knots', () => {
    const text = stateToJson(beyond);
    const six = parseStateJson(text.replace('"degree": 5', '"degree": 6'));
    expect(!six.ok && six.error).toMatch(/^degree must be one of 2, 3, 4, 5 \(got "6"\)/);
    const half = parseStateJson(text.replace('"degree": 5', '"degree": 2.5'));
    expect(!half.ok && half.error).toMatch(/^degree must be one of 2, 3, 4, 5 \(got "2.5"\)/);
    const sp = parseStateJson(text.replace('"chord"', '"arc"'));
    expect(!sp.ok && sp.error).toMatch(/^spacing must be one of/);
    const small = {
      ...beyond,
      knots: fig2.knots.slice(0, 8),
      k: null,
      d: [0, 0] as [number, number],
    };
    const few = parseStateJson(stateToJson(small));
    expect(!few.ok && few.error).toBe('Degree 5 needs at least 6 knots (this curve has 4).');
  });
});

describe('el.state (plain data)', () => {
  it('carries them both ways; bad ones are one sentence', () => {
    const plain = toPlain(beyond);
    expect(plain).toMatchObject({ degree: 5, spacing: 'chord' });
    const back = fromPlain(JSON.parse(JSON.stringify(plain)));
    expect(typeof back !== 'string' && sameState(back, beyond)).toBe(true);
    expect('degree' in toPlain(fig2)).toBe(false);
    expect(fromPlain({ ...toPlain(fig2), degree: 1 })).toMatch(/^degree must be one of 2, 3, 4, 5/);
    expect(fromPlain({ ...toPlain(fig2), spacing: 7 })).toMatch(/^spacing must be one of/);
  });
});
