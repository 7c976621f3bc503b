import { describe, expect, it } from 'vitest';
import { parsePanels } from '../../src/formats/panels.ts';
import { fromPlain, toPlain } from '../../src/formats/plainState.ts';
import { presetState } from '../../src/model/presets.ts';
import { PANEL_IDS } from '../../src/parts/registry.ts';

describe('fromPlain / toPlain', () => {
  it('round-trips a state, and accepts flat knot arrays too', () => {
    const s = presetState('fig3')!;
    const back = fromPlain(JSON.parse(JSON.stringify(toPlain(s))));
    expect(typeof back).toBe('object');
    if (typeof back === 'string') return;
    expect(Array.from(back.knots)).toEqual(Array.from(s.knots));
    expect([back.k, back.d]).toEqual([s.k, s.d]);
    const flat = fromPlain({ curve: 'open', knots: [0, 0, 1, 1, 2, 0] });
    expect(typeof flat !== 'string' && Array.from(flat.knots)).toEqual([0, 0, 1, 1, 2, 0]);
  });

  const bad: [unknown, RegExp][] = [
    [null, /must be an object/],
    [[1, 2], /must be an object/],
    ['{"curve":"open"}', /must be an object/],
    [{ curve: 'spiral', knots: [] }, /curve must be "open" or "closed"/],
    [{ curve: 'open', knots: 'nope' }, /knots must be an array/],
    [{ curve: 'open', knots: [[0, 0]] }, /at least 2 knots \(got 1\)/],
    [
      {
        curve: 'closed',
        knots: [
          [0, 0],
          [1, 1],
        ],
      },
      /closed curve needs at least 3 knots/,
    ],
    [{ curve: 'open', knots: [0, 0, 1] }, /odd/],
    [
      {
        curve: 'open',
        knots: [
          [0, 0],
          [1, Number.NaN],
        ],
      },
      /Knot 2 must be two finite numbers/,
    ],
    [
      {
        curve: 'open',
        knots: [
          [0, 0],
          [1, '2'],
        ],
      },
      /Knot 2 must be two finite numbers/,
    ],
    [
      {
        curve: 'open',
        knots: [
          [0, 0],
          [1, 2, 3],
        ],
      },
      /Knot 2/,
    ],
    [
      {
        curve: 'open',
        knots: [
          [0, 0],
          [1, 1],
        ],
        k: 3,
      },
      /k must be null or a whole number from 1 to 2/,
    ],
    [
      {
        curve: 'open',
        knots: [
          [0, 0],
          [1, 1],
        ],
        k: 1.5,
      },
      /whole number/,
    ],
    [
      {
        curve: 'open',
        knots: [
          [0, 0],
          [1, 1],
        ],
        d: [1, 1],
      },
      /needs k/,
    ],
    [
      {
        curve: 'open',
        knots: [
          [0, 0],
          [1, 1],
        ],
        k: 1,
        d: [1],
      },
      /d must be two finite numbers/,
    ],
    [
      {
        curve: 'open',
        knots: [
          [0, 0],
          [1, 1],
        ],
        colour: 'red',
      },
      /Unknown key "colour"/,
    ],
    [
      JSON.parse('{"curve":"open","knots":[[0,0],[1,1]],"__proto__":{"x":1}}'),
      /Unknown key "__proto__"/,
    ],
  ];
  for (const [value, message] of bad) {
    it(`rejects ${JSON.stringify(value)?.slice(0, 60)} with one sentence`, () => {
      const r = fromPlain(value);
      expect(typeof r).toBe('string');
      expect(r).toMatch(message);
    });
  }
});

describe('parsePanels', () => {
  it('reads a comma list and rejects unknown or empty ones', () => {
    const r = parsePanels(' figure, table1 ,', PANEL_IDS);
    expect(r.ok && [...r.panels]).toEqual(['figure', 'table1']);
    expect(parsePanels('figure,tabel1', PANEL_IDS)).toEqual({
      ok: false,
      error: expect.stringMatching(/Unknown panel "tabel1"/),
    });
    expect(parsePanels(' , ', PANEL_IDS)).toEqual({
      ok: false,
      error: expect.stringMatching(/at least one/),
    });
  });
});
