import { describe, expect, it } from 'vitest';
import { formatLink, parseLink, parseLinkParams } from '../../src/formats/link.ts';
import { MAX_KNOTS, MAX_TEXT } from '../../src/model/limits.ts';
import { presetState } from '../../src/model/presets.ts';

describe('parseLink / formatLink', () => {
  it('round-trips a state at full precision', () => {
    const s = {
      curve: 'closed' as const,
      knots: Float64Array.from([0.1, 1 / 3, 2, -5e-12, 7, 1e15]),
      k: 2,
      d: [Math.PI, -0.5] as [number, number],
    };
    const r = parseLink(formatLink(s));
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.state.curve).toBe('closed');
    expect(Array.from(r.state.knots)).toEqual(Array.from(s.knots));
    expect(r.state.k).toBe(2);
    expect(r.state.d).toEqual(s.d);
  });

  it('reads presets, with the preset’s own move, and lets d override it', () => {
    const r = parseLink('#preset=fig2');
    expect(r.ok && r.preset).toBe('fig2');
    expect(r.ok && r.state.k).toBe(6);
    const moved = parseLink('preset=fig3&d=1,2');
    expect(moved.ok && moved.state.d).toEqual([1, 2]);
    const other = parseLink('preset=fig2&k=3');
    expect(other.ok && [other.state.k, other.state.d]).toEqual([3, [0, 0]]);
  });

  it('accepts a link without a move, and a trailing semicolon', () => {
    const r = parseLink('curve=open&knots=0,0;1,1;2,0;');
    expect(r.ok && r.state.knots.length).toBe(6);
    expect(r.ok && r.state.k).toBeNull();
    expect(presetState('nope')).toBeNull();
  });

  const bad: [string, RegExp][] = [
    ['curve=spiral&knots=0,0;1,1', /curve must be "open" or "closed"/],
    ['curve=open', /no knots/],
    ['curve=open&knots=', /no knots/],
    ['curve=open&knots=0,0', /needs at least 2 knots \(the link has 1\)/],
    ['curve=closed&knots=0,0;1,1', /closed curve needs at least 3 knots/],
    ['curve=open&knots=0,0;1,x', /Knot 2 must be two finite numbers/],
    ['curve=open&knots=0,0;1', /Knot 2 must be two numbers/],
    ['curve=open&knots=0,0;1,NaN', /finite numbers/],
    ['curve=open&knots=0,0;1,Infinity', /finite numbers/],
    ['curve=open&knots=0,0;1,1e999', /finite numbers/],
    ['curve=open&knots=0,0;0x10,1', /finite numbers/],
    ['curve=open&knots=0,0;1,1&k=3', /k must be a whole number from 1 to 2/],
    ['curve=open&knots=0,0;1,1&k=1.5', /k must be a whole number/],
    ['curve=closed&knots=0,0;1,1;2,2&k=-1', /from 0 to 2/],
    ['curve=open&knots=0,0;1,1&d=1,1', /d \(the move\) needs k/],
    ['curve=open&knots=0,0;1,1&k=1&d=1', /d must be two numbers/],
    ['curve=open&knots=0,0;1,1&colour=red', /Unknown key "colour"/],
    ['curve=open&curve=closed&knots=0,0;1,1', /appears twice/],
    ['preset=fig9', /Unknown preset "fig9"/],
    ['preset=fig2&knots=0,0;1,1', /either preset= or curve=/],
    ['curve=open&knots=%E0%A4%A', /malformed %-escape/],
    ['__proto__=1', /Unknown key "__proto__"/],
    ['preset=fig2&d=1e308,0', /cannot be drawn: .*overflow/],
    ['curve=open&knots=1e308,0;-1e308,0;1e308,0', /cannot be drawn/],
  ];
  for (const [link, message] of bad) {
    it(`rejects "${link}" with one clear sentence`, () => {
      const r = parseLink(link);
      expect(r.ok).toBe(false);
      if (!r.ok) expect(r.error).toMatch(message);
    });
  }

  it('reads numbers in linear time: a long run of digits that fails does not freeze the page', () => {
    // 4 M characters is the longest text the page parses (MAX_TEXT): the old pattern took
    // minutes on a tenth of it. A budget of a second is far above the few ms it takes.
    const long = '1'.repeat(4_000_000 - 40);
    const start = performance.now();
    const r = parseLink(`preset=fig2&k=6&d=${long}x,0`);
    expect(performance.now() - start).toBeLessThan(1000);
    expect(r.ok).toBe(false);
    // The same grammar as before: these forms are accepted, those refused.
    const d = (t: string) => {
      const p = parseLink(`preset=fig2&k=6&d=${t},0`);
      return p.ok ? p.state.d[0] : null;
    };
    for (const [t, v] of [
      ['1.', 1],
      ['.5', 0.5],
      ['-2.5e3', -2500],
      ['+7E-1', 0.7],
      ['007', 7],
    ] as const)
      expect(d(t), t).toBe(v);
    for (const t of ['.', 'e5', '1e', '1.2.3', '0x10', '1e999', 'NaN', '--1', '1 2'])
      expect(d(t), t).toBeNull();
  });

  it('rejects absurdly long links and too many knots without parsing them all', () => {
    expect(parseLink('x'.repeat(5_000_000))).toEqual({
      ok: false,
      error: expect.stringMatching(/too long/),
    });
    const many = `curve=open&knots=${'1,1;'.repeat(100_001)}`;
    expect(parseLink(many)).toEqual({
      ok: false,
      error: expect.stringMatching(/Too many knots: 100001/),
    });
  });
});

describe('parseLinkParams (the element’s attributes, already decoded)', () => {
  it('reads the largest knots attribute, which %-encoded would be over MAX_TEXT', () => {
    const pts: string[] = [];
    for (let i = 0; i < MAX_KNOTS; i++)
      pts.push(`${i * 0.7310585786300049},${Math.sin(i) * 12.345678901234567}`);
    const knots = pts.join(';');
    expect(knots.length).toBeGreaterThan(3_600_000);
    // The old way: every ',' and ';' three characters, so the element refused its own maximum.
    expect(encodeURIComponent(knots).length).toBeGreaterThan(MAX_TEXT);
    const r = parseLinkParams(
      new Map([
        ['knots', knots],
        ['k', '7'],
      ]),
    );
    expect(r.ok && r.state.knots.length).toBe(2 * MAX_KNOTS);
  });

  it('refuses what parseLink refuses: unknown keys, too much text', () => {
    expect(parseLinkParams(new Map([['colour', 'red']]))).toEqual({
      ok: false,
      error: expect.stringMatching(/^Unknown key "colour"/),
    });
    expect(parseLinkParams(new Map([['knots', '1,1;'.repeat(1_000_001)]]))).toEqual({
      ok: false,
      error: expect.stringMatching(/too long/),
    });
  });
});

describe('formatLink keeps each knot list’s text (a drag at 100,000 knots formats only its move)', () => {
  it('a move of the same knots, and new knots, each give their own link', () => {
    const s = presetState('fig2')!;
    const first = formatLink(s);
    const moved = { ...s, k: 2, d: [0.5, -1] as [number, number] };
    expect(formatLink(moved)).toBe(first.replace(/&k=[^&]*&d=[^&]*/, '&k=2&d=0.5,-1'));
    const other = { ...s, knots: s.knots.map((v) => v + 1) };
    const parsed = parseLink(formatLink(other));
    expect(parsed.ok && Array.from(parsed.state.knots)).toEqual(Array.from(other.knots));
    expect(formatLink(s)).toBe(first);
  });
});
