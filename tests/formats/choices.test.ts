import { describe, expect, it } from 'vitest';
import { formatLink, parseLink, parseLinkParams } from '../../src/formats/link.ts';
import { fromPlain, toPlain } from '../../src/formats/plainState.ts';
import { shareAttributes } from '../../src/formats/snippets.ts';
import { parseStateJson, STATE_VERSION, stateToJson } from '../../src/formats/stateFile.ts';
import { ja } from '../../src/i18n/ja.ts';
import { presetState } from '../../src/model/presets.ts';
import { type AppState, sameState } from '../../src/model/state.ts';
import { DEFAULT_PANELS, PANEL_IDS } from '../../src/parts/registry.ts';

// Issue 11: mode, end and compare are state — in the link, the file (version 2), el.state,
// the element's attributes and the snippets — and absent at their defaults.
const fig2 = presetState('fig2')!;
const chosen: AppState = { ...fig2, mode: 'control', end: 'natural', compare: 'catmull-rom' };

describe('mode, end and compare in every format', () => {
  it('a link without them means what it meant: no choice in the state, none written', () => {
    const link = formatLink(fig2);
    expect(link).not.toMatch(/mode=|end=|compare=/);
    const r = parseLink(link);
    expect(r.ok && r.state).toEqual(fig2);
    expect(r.ok && 'mode' in r.state).toBe(false);
  });

  it('a link carries each choice and reads it back exactly', () => {
    const link = formatLink(chosen);
    expect(link).toMatch(/&mode=control&end=natural&compare=catmull-rom$/);
    const r = parseLink(link);
    expect(r.ok).toBe(true);
    if (r.ok) expect(sameState(r.state, chosen)).toBe(true);
    // One at a time, and with a preset.
    const p = parseLink('preset=fig2&compare=catmull-rom');
    expect(p.ok && p.state.compare).toBe('catmull-rom');
    expect(p.ok && p.state.k).toBe(fig2.k);
  });

  it('writes defaults as nothing: a link that names them reads as one that does not', () => {
    const r = parseLink(`${formatLink(fig2)}&mode=knot&end=paper&compare=none`);
    expect(r.ok && formatLink(r.state)).toBe(formatLink(fig2));
  });

  it.each([
    ['mode=edge', /^mode must be one of knot, control \(got "edge"\)\.$/],
    ['end=clamped', /^end must be one of paper, natural, not-a-knot \(got "clamped"\)\.$/],
    ['compare=bezier', /^compare must be one of none, catmull-rom \(got "bezier"\)\.$/],
    ['compare=', /^compare must be one of none, catmull-rom \(got ""\)\.$/],
  ])('refuses %s with one sentence', (bad, message) => {
    const r = parseLink(`${formatLink(fig2)}&${bad}`);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.error).toMatch(message);
  });

  it('refuses an end condition the curve has too few knots for, in each format', () => {
    const three = 'curve=open&knots=0,0;10,5;20,0';
    const r = parseLink(`${three}&end=not-a-knot`);
    expect(!r.ok && r.error).toBe(
      'The not-a-knot end condition needs at least 4 knots (this curve has 3).',
    );
    expect(parseLink(`${three}&end=natural`).ok).toBe(true);
    // A closed curve has no ends: its end is kept for a switch back to open, and not checked.
    expect(parseLink('curve=closed&knots=0,0;10,0;5,8&end=not-a-knot').ok).toBe(true);
    const plain = {
      curve: 'open',
      knots: [
        [0, 0],
        [10, 5],
        [20, 0],
      ],
      k: null,
      end: 'not-a-knot',
    };
    expect(fromPlain(plain)).toMatch(/needs at least 4 knots/);
  });

  it('says it in Japanese where the widget speaks Japanese', () => {
    const r = parseLink(`${formatLink(fig2)}&mode=edge`, ja.link);
    expect(!r.ok && r.error).toBe(
      'mode には knot, control のいずれかを指定してください（指定値は「edge」）。',
    );
  });

  it('the element reads its attributes with the same keys (parseLinkParams)', () => {
    const r = parseLinkParams(
      new Map([
        ['preset', 'fig2'],
        ['end', 'not-a-knot'],
      ]),
    );
    expect(r.ok && r.state.end).toBe('not-a-knot');
  });

  it('a state file is version 3 and writes all five; it reads them back', () => {
    const text = stateToJson(chosen);
    expect(STATE_VERSION).toBe(3);
    expect(text).toMatch(
      /"version": 3,\n {2}"curve": "open",\n {2}"mode": "control",\n {2}"end": "natural",\n {2}"compare": "catmull-rom",\n {2}"degree": 3,\n {2}"spacing": "uniform"/,
    );
    const r = parseStateJson(text);
    expect(r.ok && sameState(r.state, chosen)).toBe(true);
    // The defaults are written out, but do not enter the state.
    const plain = parseStateJson(stateToJson(fig2));
    expect(plain.ok && plain.state).toEqual(fig2);
  });

  it('a version 1 file still loads, with the defaults; one naming a choice is refused', () => {
    const v1 = stateToJson(fig2)
      .replace('"version": 3', '"version": 1')
      .replace(
        / {2}"mode": "knot",\n {2}"end": "paper",\n {2}"compare": "none",\n {2}"degree": 3,\n {2}"spacing": "uniform",\n/,
        '',
      );
    expect(v1).not.toMatch(/mode|compare/);
    const r = parseStateJson(v1);
    expect(r.ok && r.state).toEqual(fig2);
    const bad = parseStateJson(v1.replace('"curve"', '"compare": "catmull-rom",\n  "curve"'));
    expect(!bad.ok && bad.error).toMatch(
      /Unknown key "compare" in the file \(known: format, version, curve, knots, k, d\)/,
    );
  });

  it('a state file refuses a bad choice, and a non-string one', () => {
    const text = stateToJson(chosen);
    const r = parseStateJson(text.replace('"natural"', '"clamped"'));
    expect(!r.ok && r.error).toMatch(/^end must be one of paper, natural, not-a-knot/);
    const n = parseStateJson(text.replace('"catmull-rom"', '7'));
    expect(!n.ok && n.error).toMatch(/^compare must be one of none, catmull-rom \(got "7"\)/);
  });

  it('el.state (plain data) carries them both ways; bad ones are one sentence', () => {
    const plain = toPlain(chosen);
    expect(plain).toMatchObject({ mode: 'control', end: 'natural', compare: 'catmull-rom' });
    const back = fromPlain(JSON.parse(JSON.stringify(plain)));
    expect(typeof back !== 'string' && sameState(back, chosen)).toBe(true);
    expect('mode' in toPlain(fig2)).toBe(false);
    expect(fromPlain({ ...toPlain(fig2), mode: 'both' })).toMatch(
      /^mode must be one of knot, control/,
    );
  });

  it('the share dialog’s snippets carry them (as attributes and query keys)', () => {
    const attrs = shareAttributes(chosen, {
      panels: new Set(['figure']),
      defaults: DEFAULT_PANELS,
      all: PANEL_IDS,
      params: { step: null, exercise: null },
      toolbar: 'full',
      readonly: false,
      lang: 'en',
      title: 't',
    });
    expect(attrs).toContainEqual(['mode', 'control']);
    expect(attrs).toContainEqual(['end', 'natural']);
    expect(attrs).toContainEqual(['compare', 'catmull-rom']);
  });
});
