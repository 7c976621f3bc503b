import { describe, expect, it } from 'vitest';
import { MAX_STATE_TEXT, parseStateJson, stateToJson } from '../../src/formats/stateFile.ts';
import { jaParts } from '../../src/i18n/parts/ja.ts';
import { MAX_KNOTS } from '../../src/model/limits.ts';
import { presetState, presets } from '../../src/model/presets.ts';
import type { AppState } from '../../src/model/state.ts';
import { rng } from '../helpers.ts';

/** Expects two states to be the same, every number bit for bit (−0 included). */
function expectSame(a: AppState, b: AppState): void {
  expect([a.curve, a.k]).toEqual([b.curve, b.k]);
  expect(a.knots).toBeInstanceOf(Float64Array);
  expect(a.knots.length).toBe(b.knots.length);
  for (let i = 0; i < b.knots.length; i++)
    expect(Object.is(a.knots[i], b.knots[i]), `knot ${i}`).toBe(true);
  expect(Object.is(a.d[0], b.d[0]) && Object.is(a.d[1], b.d[1])).toBe(true);
}

const read = (text: string) => {
  const r = parseStateJson(text);
  if (!r.ok) throw new Error(r.error);
  return r.state;
};

describe('stateToJson / parseStateJson', () => {
  it('round-trips every preset exactly, as pretty JSON in paper order', () => {
    for (const p of presets) {
      const s = presetState(p.id)!;
      const text = stateToJson(s);
      const data = JSON.parse(text);
      expect(data).toMatchObject({ format: 'knotshift-state', version: 3, curve: s.curve, k: s.k });
      expect(data.knots[0]).toEqual([s.knots[0], s.knots[1]]);
      // One knot per line.
      expect(text.split('\n')[10]).toMatch(/^ {4}\[-?[\d.e+-]+, -?[\d.e+-]+\],$/);
      expectSame(read(text), s);
    }
  });

  it('round-trips awkward doubles bit for bit, and a state with no move', () => {
    const random = rng(7);
    const odd = [-0, 5e-324, 1.7976931348623157e308, 0.1 + 0.2, -1e-300, 2 ** 53 + 2];
    const knots = Float64Array.from(
      { length: 40 },
      (_, i) => odd[i] ?? (random() - 0.5) * 10 ** (20 * random() - 10),
    );
    const moved: AppState = { curve: 'closed', knots, k: 3, d: [-0, 1 / 3] };
    expectSame(read(stateToJson(moved)), moved);
    const still: AppState = { curve: 'open', knots: knots.slice(0, 4), k: null, d: [0, 0] };
    expectSame(read(stateToJson(still)), still);
  });

  it(`accepts ${MAX_KNOTS} full-precision knots within the size limit`, () => {
    const random = rng(11);
    const knots = Float64Array.from({ length: 2 * MAX_KNOTS }, () => random() * 1000 - 500);
    const text = stateToJson({ curve: 'open', knots, k: 50_000, d: [1, 2] });
    expect(text.length).toBeLessThan(MAX_STATE_TEXT);
    expect(read(text).knots).toEqual(knots);
  }, 30_000); // a deep compare of 200,000 numbers: seconds when the machine is loaded

  // A valid file plus `more` (JSON members): a repeated key overrides (JSON.parse keeps the last).
  const file = (more: string) =>
    `{"format": "knotshift-state", "version": 1, "curve": "open", ` +
    `"knots": [[0, 0], [10, 5], [20, 0]], ${more}}`;
  const many = (count: number) => JSON.stringify(Array.from({ length: count }, (_, i) => [i, 0]));
  const rejects: [string, string, RegExp][] = [
    ['not JSON', '{"format": "knotshift-state",', /^The file is not valid JSON\.$/],
    ['empty text', '', /not valid JSON/],
    ['an array', '[1, 2]', /must hold one JSON object/],
    ['null', 'null', /must hold one JSON object/],
    [
      'wrong format',
      file('"format": "svg"'),
      /not a knotshift state file \(format must be "knotshift-state"\)/,
    ],
    ['no format', '{"version": 1, "curve": "open", "knots": []}', /not a knotshift state file/],
    ['wrong version', file('"version": 4'), /version 4; this page reads versions 1 to 3/],
    ['version as text', file('"version": "1"'), /version "1"/],
    [
      'unknown key',
      file('"colour": "red"'),
      /Unknown key "colour" in the file \(known: format, version, curve, knots, k, d, mode, end, compare, degree, spacing\)/,
    ],
    ['__proto__ at the top', '{"__proto__": {"polluted": 1}}', /forbidden key "__proto__"/],
    [
      'an escaped unknown key',
      file('"\\u0063olour": "red"'),
      /Unknown key "colour" in the file \(known: format, version/,
    ],
    ['an escaped __proto__', '{"\\u005f_proto__": {}}', /forbidden key "__proto__"/],
    [
      'one key a hundred times',
      file(Array(100).fill('"k": null').join(', ')),
      /^The file has more than 64 keys; a state file has only format, version, curve, knots, k, d, mode, end, compare, degree, spacing\.$/,
    ],
    [
      'an object of many keys',
      file(`"d": {${Array.from({ length: 1000 }, (_, i) => `"x${i}": 0`).join(', ')}}`),
      /The file has more than 64 keys/,
    ],
    [
      'constructor nested',
      file('"knots": [{"constructor": 1}, [1, 2]]'),
      /forbidden key "constructor"/,
    ],
    ['prototype deep', file('"d": {"a": {"prototype": []}}'), /forbidden key "prototype"/],
    ['bad curve', file('"curve": "spiral"'), /curve must be "open" or "closed" \(got "spiral"\)/],
    ['knots not an array', file('"knots": "0,0;1,1"'), /knots must be an array of \[x, y\] pairs/],
    [
      'a knot of three numbers',
      file('"knots": [[0, 0], [1, 2, 3]]'),
      /Knot 2 must be a pair \[x, y\] \(got \[1,2,3\]\)/,
    ],
    ['a knot as an object', file('"knots": [[0, 0], {"x": 1, "y": 2}]'), /Knot 2 must be a pair/],
    [
      'a string number',
      file('"knots": [[0, 0], ["1", 2]]'),
      /The x of knot 2 must be a number \(got "1"\)/,
    ],
    [
      'a null coordinate',
      file('"knots": [[0, null], [1, 2]]'),
      /The y of knot 1 must be a number \(got null\)/,
    ],
    [
      '"NaN"',
      file('"knots": [[0, 0], [1, "NaN"]]'),
      /The y of knot 2 is the string "NaN"; JSON has no NaN or Infinity/,
    ],
    [
      '"-Infinity"',
      file('"curve": "closed", "knots": [[0, 0], [1, 1], ["-Infinity", 2]]'),
      /The x of knot 2 is the string "-Infinity"/,
    ],
    [
      '1e999',
      file('"knots": [[0, 0], [1e999, 1]]'),
      /The x of knot 2 is too large to be a finite number/,
    ],
    [
      'one open knot',
      file('"knots": [[0, 0]]'),
      /An open curve needs at least 2 knots \(the file has 1\)/,
    ],
    [
      'two closed knots',
      file('"curve": "closed", "knots": [[0, 0], [1, 1]]'),
      /A closed curve needs at least 3 knots \(the file has 2\)/,
    ],
    [
      'too many knots',
      file(`"knots": ${many(MAX_KNOTS + 1)}`),
      /Too many knots: 100001 \(at most 100000\)/,
    ],
    [
      'k too big',
      file('"k": 4, "d": [0, 1]'),
      /k must be a whole number from 1 to 3 for this curve \(got 4\)/,
    ],
    ['k not whole', file('"k": 1.5'), /k must be a whole number from 1 to 3/],
    ['k as text', file('"k": "2"'), /k must be a whole number .*\(got "2"\)/],
    ['closed k below 0', file('"curve": "closed", "k": -1'), /from 0 to 2/],
    ['d without k', file('"d": [0, 1]'), /^d \(the move\) needs k \(the moved knot\)\.$/],
    ['d of one number', file('"k": 2, "d": [1]'), /d must be a pair \[x, y\] \(got \[1\]\)/],
    ['d not finite', file('"k": 2, "d": [1, "Infinity"]'), /The y of d is the string "Infinity"/],
    ['over 10 MB', ' '.repeat(MAX_STATE_TEXT + 1), /The file is too large \(over 10 MB\)/],
  ];
  for (const [what, text, message] of rejects) {
    it(`rejects ${what} with one sentence`, () => {
      const r = parseStateJson(text);
      expect(r.ok).toBe(false);
      if (r.ok) return;
      expect(r.error).toMatch(message);
      expect(r.error).toMatch(/^([A-Z]|(curve|knots|k|d) ).*\.$/); // key names as written
      expect(r.error.split(/\.\s+[A-Z]/)).toHaveLength(1);
    });
  }

  it('never lets a prototype key reach an object', () => {
    parseStateJson('{"__proto__": {"polluted": 1}}');
    expect(parseStateJson('{"knots": [[0, 0], {"__proto__": {"polluted": 1}}]}')).toEqual({
      ok: false,
      error: 'The file contains the forbidden key "__proto__".',
    });
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(Object.prototype).not.toHaveProperty('polluted');
  });

  it('reads escaped known keys as the keys they spell', () => {
    const r = parseStateJson(file('"\\u006b": 2').replace('"format"', '"\\u0066ormat"'));
    expect(r.ok && r.state.k).toBe(2);
  });

  it('accepts k with no d (no move yet) and explicit nulls', () => {
    expect(read(file('"k": 2')).d).toEqual([0, 0]);
    expect(read(file('"k": null, "d": null')).k).toBeNull();
  });
});

// Issue 25, item 23: an end condition applies to open curves only.
describe('a closed curve with an end condition', () => {
  const closed = presetState('fig3')!;

  it('loads without it, and says so in one sentence', () => {
    const text = stateToJson(closed).replace('"end": "paper"', '"end": "natural"');
    expect(text).toContain('"curve": "closed"');
    const r = parseStateJson(text);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.state.end).toBeUndefined();
    expectSame(r.state, closed);
    expect(r.note).toBe(
      'The file’s end condition "natural" was left out: an end condition applies to open curves only.',
    );
    const ja = parseStateJson(text.replace('"natural"', '"not-a-knot"'), jaParts.stateFile);
    expect(ja.ok && ja.note).toBe(
      'ファイルの端点条件 "not-a-knot" は読み込みませんでした。端点条件は開曲線にだけあります。',
    );
  });

  it('the paper’s end, as every file writes it, says nothing; an open curve keeps its end', () => {
    const r = parseStateJson(stateToJson(closed));
    expect(r.ok && r.note).toBeNull();
    const open = parseStateJson(stateToJson({ ...presetState('fig2')!, end: 'natural' }));
    expect(open.ok && [open.state.end, open.note]).toEqual(['natural', null]);
  });

  it('a closed curve that remembers an open one’s end is written with the end in force', () => {
    // Switching an open curve with natural ends to closed keeps the choice for the way back.
    const text = stateToJson({ ...closed, end: 'natural' });
    expect(text).toContain('"end": "paper"');
    const r = parseStateJson(text);
    expect(r.ok && r.note).toBeNull();
  });
});
