// Every entry point's bad input, in one table: what goes in, the one sentence that comes out.
// The page's URL hash, embed.html's query and the element's attributes share parseLink; the
// element's `state` setter and postMessage's state share fromPlain; postMessage's envelope is
// readMessage; JSON import is parseStateJson; the CLI is run(); the math throws SplineError.
// After the table, the controller shows that a rejected state leaves the current one as it was.
import { describe, expect, it } from 'vitest';
import { run } from '../src/cli/main.ts';
import { readMessage } from '../src/embed/messages.ts';
import { parseLink } from '../src/formats/link.ts';
import { fromPlain } from '../src/formats/plainState.ts';
import { parseStateJson, stateToJson } from '../src/formats/stateFile.ts';
import { Controller } from '../src/model/controller.ts';
import { MAX_KNOTS } from '../src/model/limits.ts';
import { presetState } from '../src/model/presets.ts';
import { cloneState } from '../src/model/state.ts';
import {
  controlFromKnots,
  evaluate,
  moveKnot,
  SplineError,
  segmentDifferences,
  shiftMultipliers,
} from '../src/spline/index.ts';

const TEN_MB = 'x'.repeat(10 * 1024 * 1024);
const pts = (count: number, f = (j: number) => [j, (j * j) % 7]) =>
  Array.from({ length: count }, (_, j) => f(j));
const link = (count: number) => `knots=${pts(count).join(';')}`;
const json = (over: Record<string, unknown>) =>
  JSON.stringify({ format: 'knotshift-state', version: 1, curve: 'open', knots: pts(5), ...over });

/** What one entry point makes of a text or value: its sentence, or null when it accepts it. */
const entry = {
  link: (text: string) => {
    const r = parseLink(text);
    return r.ok ? null : r.error;
  },
  plain: (value: unknown) => {
    const r = fromPlain(value);
    return typeof r === 'string' ? r : null;
  },
  message: (value: unknown) => {
    const r = readMessage(value);
    return r && 'error' in r ? r.error : null;
  },
  json: (text: string) => {
    const r = parseStateJson(text);
    return r.ok ? null : r.error;
  },
  cli: (...argv: string[]) => {
    const err: string[] = [];
    const status = run(
      argv,
      () => {},
      (s) => err.push(s),
    );
    if (status === 0) return null;
    expect(status, 'a usage error exits with 2').toBe(2);
    expect(err.join('').trim().split('\n'), 'one line on stderr').toHaveLength(1);
    return err.join('').trim();
  },
  spline: (f: () => unknown) => {
    try {
      f();
    } catch (e) {
      expect(e).toBeInstanceOf(SplineError);
      return (e as Error).message;
    }
    return null;
  },
};

type Case = [entryPoint: string, what: string, result: () => string | null, expected: RegExp];

const cases: Case[] = [
  // URL hash, embed.html query, element attributes (parseLink)
  [
    'link',
    'a non-number',
    () => entry.link('knots=0,0;1,one;2,0;3,1'),
    /^Knot 2 must be two finite numbers "x,y" \(got "1,one"\)\.$/,
  ],
  ['link', 'NaN', () => entry.link('knots=0,0;1,NaN;2,0;3,1'), /Knot 2 must be two finite numbers/],
  [
    'link',
    'Infinity',
    () => entry.link('knots=0,0;Infinity,1;2,0;3,1'),
    /Knot 2 must be two finite numbers/,
  ],
  [
    'link',
    'an overflowing 1e999',
    () => entry.link('knots=0,0;1e999,1;2,0;3,1'),
    /Knot 2 must be two finite numbers/,
  ],
  ['link', 'empty', () => entry.link(''), /^The link has no knots/],
  ['link', 'empty knots', () => entry.link('curve=open&knots='), /^The link has no knots/],
  [
    'link',
    'an odd coordinate count (a lone x)',
    () => entry.link('knots=0,0;1;2,0;3,1'),
    /^Knot 2 must be two numbers "x,y" \(got "1"\)\.$/,
  ],
  [
    'link',
    'three numbers in a point',
    () => entry.link('knots=0,0;1,2,3;2,0;3,1'),
    /^Knot 2 must be two numbers/,
  ],
  [
    'link',
    'too few knots (open)',
    () => entry.link(link(1)),
    /^An open curve needs at least 2 knots \(the link has 1\)\.$/,
  ],
  [
    'link',
    'too few knots (closed)',
    () => entry.link(`curve=closed&${link(2)}`),
    /^A closed curve needs at least 3 knots/,
  ],
  [
    'link',
    'too many knots',
    () => entry.link(link(MAX_KNOTS + 1)),
    /^Too many knots: 100001 \(at most 100000\)\.$/,
  ],
  [
    'link',
    'k out of range',
    () => entry.link(`${link(5)}&k=9`),
    /^k must be a whole number from 1 to 5 for this curve \(got "9"\)\.$/,
  ],
  ['link', 'k not an integer', () => entry.link(`${link(5)}&k=2.5`), /^k must be a whole number/],
  ['link', 'k not a number', () => entry.link(`${link(5)}&k=two`), /^k must be a whole number/],
  ['link', 'd without k', () => entry.link(`${link(5)}&d=1,1`), /^d \(the move\) needs k/],
  [
    'link',
    'an unknown key',
    () => entry.link(`${link(5)}&colour=red`),
    /^Unknown key "colour" in the link \(known: /,
  ],
  [
    'link',
    '__proto__ as a key',
    () => entry.link(`${link(5)}&__proto__=1`),
    /^Unknown key "__proto__"/,
  ],
  ['link', 'a key twice', () => entry.link(`${link(5)}&k=1&k=2`), /^The key "k" appears twice/],
  [
    'link',
    'a malformed %-escape',
    () => entry.link('knots=%E0%A4%A'),
    /^The link has a malformed %-escape/,
  ],
  [
    'link',
    'an unknown preset',
    () => entry.link('preset=fig9'),
    /^Unknown preset "fig9" \(known: fig2, /,
  ],
  [
    'link',
    'a preset and knots',
    () => entry.link(`preset=fig2&${link(5)}`),
    /^A link gives either preset= or curve= and knots=/,
  ],
  [
    'link',
    'a bad curve',
    () => entry.link(`curve=spiral&${link(5)}`),
    /^curve must be "open" or "closed" \(got "spiral"\)\.$/,
  ],
  [
    'link',
    'a 10 MB string',
    () => entry.link(TEN_MB),
    /^The link is too long \(10485760 characters; at most 4000000\)\.$/,
  ],
  [
    'link',
    'magnitudes that overflow the solve',
    () => entry.link('knots=1e308,0;-1e308,0;1e308,0;-1e308,0'),
    /^The curve cannot be drawn: knots must be/,
  ],
  // The element's state setter and knotshift:set's state (fromPlain)
  [
    'state',
    'not an object',
    () => entry.plain('fig2'),
    /^A state must be an object \{curve, knots, k, d\}\.$/,
  ],
  ['state', 'null', () => entry.plain(null), /^A state must be an object/],
  ['state', 'an array', () => entry.plain([1, 2]), /^A state must be an object/],
  [
    'state',
    'an unknown key',
    () => entry.plain({ curve: 'open', knots: pts(5), colour: 1 }),
    /^Unknown key "colour" in the state/,
  ],
  [
    'state',
    '__proto__ from JSON',
    () =>
      entry.plain(
        JSON.parse(`{"curve":"open","knots":${JSON.stringify(pts(5))},"__proto__":{"k":1}}`),
      ),
    /^Unknown key "__proto__"/,
  ],
  [
    'state',
    'constructor',
    () => entry.plain({ curve: 'open', knots: pts(5), constructor: 1 }),
    /^Unknown key "constructor"/,
  ],
  [
    'state',
    'a bad curve',
    () => entry.plain({ curve: 'round', knots: pts(5) }),
    /^curve must be "open" or "closed"\.$/,
  ],
  [
    'state',
    'knots not an array',
    () => entry.plain({ curve: 'open', knots: 'nope' }),
    /^knots must be an array of \[x, y\] pairs\.$/,
  ],
  [
    'state',
    'a 10 MB string as knots',
    () => entry.plain({ curve: 'open', knots: TEN_MB }),
    /^knots must be an array/,
  ],
  [
    'state',
    'an odd flat coordinate count',
    () => entry.plain({ curve: 'open', knots: [0, 0, 1, 1, 2, 2, 3] }),
    /^knots must hold whole points: 7 numbers is odd\.$/,
  ],
  [
    'state',
    'NaN in a knot',
    () =>
      entry.plain({
        curve: 'open',
        knots: [
          [0, 0],
          [1, Number.NaN],
          [2, 0],
          [3, 1],
        ],
      }),
    /^Knot 2 must be two finite numbers \[x, y\]\.$/,
  ],
  [
    'state',
    'a string number',
    () =>
      entry.plain({
        curve: 'open',
        knots: [
          [0, 0],
          ['1', 1],
          [2, 0],
          [3, 1],
        ],
      }),
    /^Knot 2 must be two finite numbers/,
  ],
  [
    'state',
    'too few knots',
    () => entry.plain({ curve: 'closed', knots: pts(2) }),
    /^A closed curve needs at least 3 knots \(got 2\)\.$/,
  ],
  [
    'state',
    'too many knots',
    () => entry.plain({ curve: 'open', knots: new Array(MAX_KNOTS + 1).fill([0, 0]) }),
    /^Too many knots: 100001/,
  ],
  [
    'state',
    'k out of range',
    () => entry.plain({ curve: 'open', knots: pts(5), k: 0 }),
    /^k must be null or a whole number from 1 to 5/,
  ],
  [
    'state',
    'k not an integer',
    () => entry.plain({ curve: 'open', knots: pts(5), k: '2' }),
    /^k must be null or a whole number/,
  ],
  [
    'state',
    'a bad d',
    () => entry.plain({ curve: 'open', knots: pts(5), k: 2, d: [1, Infinity] }),
    /^d must be two finite numbers \[dx, dy\]\.$/,
  ],
  [
    'state',
    'd without k',
    () => entry.plain({ curve: 'open', knots: pts(5), d: [1, 0] }),
    /^d \(the move\) needs k/,
  ],
  // embed.html's postMessage envelope (readMessage)
  [
    'message',
    'an unknown knotshift type',
    () => entry.message({ type: 'knotshift:reset' }),
    /^Unknown message type "knotshift:reset" \(accepted: knotshift:set\)\.$/,
  ],
  [
    'message',
    'set without a state',
    () => entry.message({ type: 'knotshift:set' }),
    /^A knotshift:set message needs a state/,
  ],
  [
    'message',
    'an empty knotshift type',
    () => entry.message({ type: 'knotshift:', state: {} }),
    /^Unknown message type "knotshift:" \(accepted: knotshift:set\)\.$/,
  ],
  // JSON import (parseStateJson)
  ['json', 'not JSON', () => entry.json('{curve: open}'), /^The file is not valid JSON\.$/],
  ['json', 'empty', () => entry.json(''), /^The file is not valid JSON\.$/],
  [
    'json',
    'a 10 MB string',
    () => entry.json(`"${TEN_MB}"`),
    /^The file is too large \(over 10 MB\)\.$/,
  ],
  ['json', 'an array', () => entry.json('[1,2]'), /^The file must hold one JSON object\.$/],
  [
    'json',
    'nested 4 million levels deep (JSON.parse alone would take seconds)',
    () => entry.json(`${'['.repeat(4_000_000)}${']'.repeat(4_000_000)}`),
    /^The file nests arrays or objects more than 32 levels deep; a state file has 3\.$/,
  ],
  [
    'json',
    'another format',
    () => entry.json(json({ format: 'geogebra' })),
    /^This is not a knotshift state file/,
  ],
  [
    'json',
    'another version',
    () => entry.json(json({ version: 4 })),
    /^The file is version 4; this page reads versions 1 to 3\.$/,
  ],
  [
    'json',
    'an unknown key',
    () => entry.json(json({ colour: 'red' })),
    /^Unknown key "colour" in the file/,
  ],
  [
    'json',
    '__proto__ nested',
    () => entry.json(`${json({}).slice(0, -1)},"k":{"__proto__":1}}`),
    /^The file contains the forbidden key "__proto__"\.$/,
  ],
  [
    'json',
    '__proto__ at the top',
    () => entry.json(`{"__proto__":{"k":1},${json({}).slice(1)}`),
    /^The file contains the forbidden key "__proto__"\.$/,
  ],
  [
    'json',
    'more than 64 keys (one key again and again; JSON.parse keeps the last)',
    () => entry.json(`${json({}).slice(0, -1)}${',"k":null'.repeat(100)}}`),
    /^The file has more than 64 keys; a state file has only format, version, curve, knots, k, d, mode, end, compare, degree, spacing\.$/,
  ],
  [
    'json',
    'constructor',
    () => entry.json(`{"constructor":1,${json({}).slice(1)}`),
    /forbidden key "constructor"/,
  ],
  [
    'json',
    'a string "NaN"',
    () =>
      entry.json(
        json({
          knots: [
            [0, 0],
            [1, 'NaN'],
            [2, 0],
            [3, 1],
          ],
        }),
      ),
    /^The y of knot 2 is the string "NaN"; JSON has no NaN or Infinity\.$/,
  ],
  [
    'json',
    'a number too large',
    () => entry.json(json({}).replace('[0,0]', '[1e999,0]')),
    /^The x of knot 1 is too large to be a finite number\.$/,
  ],
  [
    'json',
    'too few knots',
    () => entry.json(json({ knots: pts(1) })),
    /^An open curve needs at least 2 knots \(the file has 1\)\.$/,
  ],
  [
    'json',
    'k out of range',
    () => entry.json(json({ k: 7, d: [1, 1] })),
    /^k must be a whole number from 1 to 5 for this curve \(got 7\)\.$/,
  ],
  ['json', 'd without k', () => entry.json(json({ d: [1, 1] })), /^d \(the move\) needs k/],
  // The command line (run): one line on stderr, exit status 2
  ['cli', 'an unknown command', () => entry.cli('plot'), /^knotshift: unknown command "plot"/],
  [
    'cli',
    'an unknown option',
    () => entry.cli('table', '--n', '12', '--k', '6', '--colour', 'red'),
    /^knotshift: unknown option --colour/,
  ],
  [
    'cli',
    'n not a number',
    () => entry.cli('table', '--n', 'twelve', '--k', '6'),
    /^knotshift: --n must be an integer \(got "twelve"\)$/,
  ],
  [
    'cli',
    'k out of range',
    () => entry.cli('table', '--n', '12', '--k', '40'),
    /^knotshift: k must be an integer from 1 to 11 for an open curve with n = 12 \(got 40\)$/,
  ],
  [
    'cli',
    'a bad curve',
    () => entry.cli('table', '--curve', 'round', '--n', '12', '--k', '6'),
    /^knotshift: --curve must be open or closed \(got "round"\)$/,
  ],
  [
    'cli',
    'a bad format',
    () => entry.cli('table', '--n', '12', '--k', '6', '--format', 'xls'),
    /^knotshift: --format must be md, csv or json/,
  ],
  [
    'cli',
    'an option twice',
    () => entry.cli('table', '--n', '12', '--n', '13', '--k', '6'),
    /^knotshift: --n given twice$/,
  ],
  [
    'cli',
    'figure: a bad knot',
    () => entry.cli('figure', '--knots', '0,0;1,x;2,0;3,1'),
    /^knotshift: Knot 2 must be two finite numbers/,
  ],
  [
    'cli',
    'figure: a 10 MB link',
    () => entry.cli('figure', '--link', TEN_MB),
    /^knotshift: The link is too long/,
  ],
  [
    'cli',
    'figure: a caption with a control character',
    () => entry.cli('figure', '--preset', 'fig2', '--legend', '--caption', 'Fig.\u0001 1'),
    /^knotshift: --caption cannot hold the character U\+0001: XML forbids it, so the SVG would not open$/,
  ],
  // The spline API: a typed SplineError naming the argument
  [
    'spline',
    'NaN knots',
    () =>
      entry.spline(() =>
        controlFromKnots(new Float64Array([0, 0, 1, Number.NaN, 2, 0, 3, 1]), 'open'),
      ),
    /^knots must be .*NaN at coordinate 3/,
  ],
  [
    'spline',
    'an odd coordinate count',
    () => entry.spline(() => controlFromKnots(new Float64Array(7), 'open')),
    /^knots must be an even number of coordinates, at least 2 points \(got 7 coordinates\)$/,
  ],
  [
    'spline',
    'too few knots',
    () => entry.spline(() => controlFromKnots(new Float64Array(4), 'closed')),
    /^knots must be an even number of coordinates, at least 3 points/,
  ],
  [
    'spline',
    'a bad curve',
    () => entry.spline(() => controlFromKnots(new Float64Array(8), 'round' as 'open')),
    /^curve must be /,
  ],
  [
    'spline',
    'k out of range',
    () => entry.spline(() => shiftMultipliers(12, 13, 'open')),
    /^k must be an integer from 1 to 11 for/,
  ],
  [
    'spline',
    'k not an integer',
    () => entry.spline(() => shiftMultipliers(12, 2.5, 'open')),
    /^k must be an integer/,
  ],
  [
    'spline',
    'n too small',
    () => entry.spline(() => segmentDifferences(2, 1, 'open')),
    /^n must be an integer from 3 to /,
  ],
  [
    'spline',
    'moveKnot with NaN',
    () => entry.spline(() => moveKnot(new Float64Array(26), 'open', 6, Number.NaN, 0)),
    /^dx must be a finite number \(got NaN\)$/,
  ],
];

describe(`bad input at every entry point (${cases.length} cases)`, () => {
  it('covers at least 40 cases across the six readers behind the entry points', () => {
    expect(cases.length).toBeGreaterThanOrEqual(40);
    expect(new Set(cases.map((c) => c[0]))).toEqual(
      new Set(['link', 'state', 'message', 'json', 'cli', 'spline']),
    );
  });
  for (const [where, what, result, expected] of cases) {
    it(`${where}: ${what}`, () => {
      const sentence = result();
      expect(sentence, 'rejected').not.toBeNull();
      expect(sentence).toMatch(expected);
      expect(sentence!.length, 'one short sentence, not an echo of the input').toBeLessThan(300);
    });
  }
});

describe('what still works, and what a rejection leaves', () => {
  it('duplicate consecutive knots are valid: the segment between them is a small loop', () => {
    const r = parseLink('knots=0,0;1,1;1,1;2,0;3,1');
    expect(r.ok).toBe(true);
    const q = controlFromKnots(r.ok ? r.state.knots : new Float64Array(), 'open');
    expect(q.every(Number.isFinite)).toBe(true);
    // Segment P_2 runs from knot P_2 to knot P_3, the same point (1, 1), and leaves it between.
    const at = (t: number) => evaluate(q, 'open', 2, t);
    for (const t of [0, 1]) {
      expect(at(t).x).toBeCloseTo(1, 12);
      expect(at(t).y).toBeCloseTo(1, 12);
    }
    expect(Math.hypot(at(0.5).x - 1, at(0.5).y - 1)).toBeGreaterThan(0.05);
  });

  it('magnitudes from 1e-150 to 1e150 are read and drawn', () => {
    for (const s of [1e-150, 1e150]) {
      const r = parseLink(
        `knots=${pts(6, (j) => [j * s, ((j * j) % 5) * s]).join(';')}&k=3&d=${s},0`,
      );
      expect(r.ok, String(s)).toBe(true);
      expect(entry.json(stateToJson(r.ok ? r.state : presetState('fig2')!))).toBeNull();
    }
  });

  it('messages of other protocols are not ours: ignored, not answered', () => {
    for (const m of ['hello', null, [1], { state: {} }, { type: 7 }, { type: 'other:ping' }])
      expect(readMessage(m), JSON.stringify(m)).toBeNull();
    expect(readMessage({ type: 'knotshift:set', state: { a: 1 } })).toEqual({ set: { a: 1 } });
  });

  it('the controller keeps its state, history and selection when a state is rejected', () => {
    const c = new Controller(presetState('fig3')!);
    c.shiftOnce(6, 2, 1);
    const before = cloneState(c.state);
    const notices: string[] = [];
    c.onNotice((n) => notices.push(n.text));
    const huge = {
      ...cloneState(before),
      knots: before.knots.map((_, i) => (i % 4 ? 1e308 : -1e308)),
    };
    expect(c.setState(huge)).toBe(false);
    expect(notices.at(-1)).toMatch(/cannot be drawn|knots must be/);
    expect(c.state).toEqual(before);
    expect(c.canUndo).toBe(true);
    expect(c.selected).toBe(6);
  });
});
