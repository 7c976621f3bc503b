// The readers of untrusted text within a time budget (issue 15, defect 2): the largest input each
// accepts is read exactly and fast, and long adversarial strings are refused just as fast. The
// budget is the rule's second, far above what the readers take; the e2e suite
// (e2e/budget.spec.ts) holds the whole load, in the browser, to no task over 1 s.
import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import { loadState, STORAGE_KEY } from '../../src/app/storage.ts';
import { formatLink, parseLink } from '../../src/formats/link.ts';
import { fromPlain, toPlain } from '../../src/formats/plainState.ts';
import { MAX_STATE_TEXT, parseStateJson, stateToJson } from '../../src/formats/stateFile.ts';
import { MAX_KNOTS, MAX_TEXT } from '../../src/model/limits.ts';
import { buildModel, unsolvable } from '../../src/model/model.ts';
import { type AppState, sameState } from '../../src/model/state.ts';

/** The largest accepted figure: 100,000 knots at full precision (a 3.7 M-character link). */
function biggest(): AppState {
  const knots = new Float64Array(2 * MAX_KNOTS);
  for (let i = 0; i < MAX_KNOTS; i++) {
    knots[2 * i] = i * 0.7310585786300049;
    knots[2 * i + 1] = Math.sin(i) * 12.345678901234567;
  }
  return { curve: 'open', knots, k: MAX_KNOTS >> 1, d: [0.123456789012345, -4.56789012345678] };
}

/** The fastest of `runs` timings of `f`, in ms, and its last result (the fastest is the least noisy). */
function best<T>(f: () => T, runs = 3): { ms: number; value: T } {
  let ms = Number.POSITIVE_INFINITY;
  let value!: T;
  for (let r = 0; r < runs; r++) {
    const t0 = performance.now();
    value = f();
    ms = Math.min(ms, performance.now() - t0);
  }
  return { ms, value };
}

// The rule's own second: each reader takes tens of ms on a quiet machine, and still passes with
// this machine's other work running (timings then grow several-fold).
const BUDGET = 1000;
/** Timed pairs for a relative assertion (odd, so that the median is one of them). */
const PAIRS = 9;

describe('the largest accepted input is read exactly, within the budget', () => {
  const s = biggest();

  it('a 3.7 M-character link', () => {
    const link = formatLink(s);
    expect(link.length).toBeGreaterThan(3_600_000);
    expect(link.length).toBeLessThanOrEqual(MAX_TEXT);
    const { ms, value } = best(() => parseLink(link));
    expect(value.ok && value.preset === null && sameState(value.state, s)).toBe(true);
    expect(ms).toBeLessThan(BUDGET);
  });

  it('a 4.5 M-character state file (also what local storage holds)', () => {
    const json = stateToJson(s);
    const { ms, value } = best(() => parseStateJson(json));
    expect(value.ok && sameState(value.state, s)).toBe(true);
    expect(ms).toBeLessThan(BUDGET);
  });

  it('a state given as data (el.state, postMessage)', () => {
    const plain = toPlain(s);
    const { ms, value } = best(() => fromPlain(plain));
    expect(typeof value !== 'string' && sameState(value, s)).toBe(true);
    expect(ms).toBeLessThan(BUDGET);
  });

  it('the check that a state solves runs the two solves, not the whole model', () => {
    // Every reader asks it; a whole buildModel (both sets of D_i) takes ~100–200 ms at this size,
    // the check a tenth to a third of that on a busy 2-core machine. Timed in pairs, check then
    // whole, so the machine's noise of the moment hits both; the median of the pairs' ratios
    // ignores a pair that a neighbour's burst landed on. A check that builds the whole model
    // gives a ratio of about 1 and fails.
    const ratios: number[] = [];
    buildModel(s); // warm-up, not timed
    for (let r = 0; r < PAIRS; r++) {
      const check = best(() => unsolvable(s), 1);
      const whole = best(() => buildModel(s), 1);
      expect(check.value).toBeNull();
      ratios.push(check.ms / whole.ms);
    }
    ratios.sort((a, b) => a - b);
    const mid = ratios[PAIRS >> 1]!;
    expect(
      mid,
      `check ÷ whole per pair: ${ratios.map((v) => v.toFixed(2)).join(', ')}`,
    ).toBeLessThan(0.5);
  });
});

/** Long strings made of a few repeated tricky pieces: digit runs, separators, escapes, brackets. */
const adversarial = fc
  .array(
    fc.record({
      piece: fc.constantFrom(
        '1',
        '1.',
        '.5',
        'e',
        '1e',
        '-',
        ',',
        ';',
        '1,1;',
        '%',
        '%2',
        '&',
        '=',
        'knots=',
        '[',
        '{',
        '"',
        '\\',
        ' ',
        'x',
      ),
      times: fc.integer({ min: 1, max: 200_000 }),
    }),
    { minLength: 1, maxLength: 6 },
  )
  .map((parts) => parts.map(({ piece, times }) => piece.repeat(times)).join(''));

describe('long adversarial strings are refused within the budget, never thrown', () => {
  it('by every reader of text (seeded)', () => {
    fc.assert(
      fc.property(adversarial, (text) => {
        const readers: (() => unknown)[] = [
          () => parseLink(text),
          () => parseLink(`curve=open&knots=${text}`),
          () => parseLink(`preset=fig2&k=6&d=${text}`),
          () => parseStateJson(text),
          () => parseStateJson(`{"format": "knotshift-state", "version": 1, "knots": ${text}}`),
        ];
        for (const read of readers) {
          const t0 = performance.now();
          const r = read() as { ok: boolean };
          const ms = performance.now() - t0;
          expect(typeof r.ok).toBe('boolean');
          expect(ms, `${text.slice(0, 40)}… (${text.length} characters)`).toBeLessThan(BUDGET);
        }
      }),
      { seed: 15, numRuns: 40 },
    );
  });
});

/**
 * A state file of `count` distinct unknown top-level keys after its format and version, each
 * `"q000000":0` (issue 25, item 21: 800,000 of them are 9.6 MB, under the 10 MB limit).
 */
function manyKeys(count: number): string {
  const parts = ['{"format": "knotshift-state", "version": 2'];
  for (let i = 0; i < count; i++) parts.push(`"q${String(i).padStart(6, '0')}":0`);
  return `${parts.join(',')}}`;
}

describe('a file of many keys is refused before it is parsed (issue 25, item 21)', () => {
  const text = manyKeys(800_000);
  const unknown =
    'Unknown key "q000000" in the file (known: format, version, curve, knots, k, d, mode, end, compare, degree, spacing).';

  it('800,000 distinct keys (9.6 MB): the first unknown one is said, and JSON.parse never sees the text', () => {
    expect(text.length).toBeGreaterThan(9_000_000);
    expect(text.length).toBeLessThanOrEqual(MAX_STATE_TEXT);
    // The work counted: a parse of the whole text (seconds of a page's main thread) is not done.
    const parse = vi.spyOn(JSON, 'parse');
    try {
      expect(parseStateJson(text)).toEqual({ ok: false, error: unknown });
      expect(parse.mock.calls.filter(([t]) => t.length > 1000)).toEqual([]);
    } finally {
      parse.mockRestore();
    }
  });

  it('…and is refused in a small part of the time the largest accepted file takes to read', () => {
    // Timed in interleaved pairs (refused, then accepted) as above; a reader that parses and
    // walks the 800,000 keys before refusing takes several times as long as the accepted
    // 4.5 MB file (1.7 s against about 0.1 s in Chromium), a ratio far above 1.
    const accepted = stateToJson(biggest());
    parseStateJson(accepted); // warm-up, not timed
    const ratios: number[] = [];
    for (let r = 0; r < PAIRS; r++) {
      const refused = best(() => parseStateJson(text), 1);
      const read = best(() => parseStateJson(accepted), 1);
      expect([refused.value.ok, read.value.ok]).toEqual([false, true]);
      ratios.push(refused.ms / read.ms);
    }
    ratios.sort((a, b) => a - b);
    const mid = ratios[PAIRS >> 1]!;
    expect(
      mid,
      `refused ÷ accepted per pair: ${ratios.map((v) => v.toFixed(3)).join(', ')}`,
    ).toBeLessThan(0.25);
  }, 60_000);

  it('the same file in local storage (4.7 MB, 390,000 keys) is passed over on every visit, unparsed', () => {
    const stored = manyKeys(390_000);
    const win = {
      localStorage: { getItem: (key: string) => (key === STORAGE_KEY ? stored : null) },
    } as unknown as Window;
    const parse = vi.spyOn(JSON, 'parse');
    try {
      expect(loadState(win)).toBeNull();
      expect(parse.mock.calls.filter(([t]) => t.length > 1000)).toEqual([]);
    } finally {
      parse.mockRestore();
    }
  });

  it('a 10 MB file of 1,400,000 knots is refused as too many knots, unparsed', () => {
    const head = '{"format": "knotshift-state", "version": 2, "curve": "open", "knots": [';
    const many = `${head}${Array(1_400_000).fill('[0,0]').join(',')}], "k": null}`;
    expect(many.length).toBeLessThanOrEqual(MAX_STATE_TEXT);
    const parse = vi.spyOn(JSON, 'parse');
    try {
      expect(parseStateJson(many)).toEqual({
        ok: false,
        error: `Too many knots: 1400000 (at most ${MAX_KNOTS}).`,
      });
      expect(parse).not.toHaveBeenCalled();
    } finally {
      parse.mockRestore();
    }
  });

  it('a known key repeated a million times is refused as too many keys, unparsed', () => {
    const repeated = `{${Array(1_000_000).fill('"k":1').join(',')}}`;
    expect(repeated.length).toBeLessThanOrEqual(MAX_STATE_TEXT);
    const parse = vi.spyOn(JSON, 'parse');
    try {
      const r = parseStateJson(repeated);
      expect(!r.ok && r.error).toMatch(/^The file has more than 64 keys/);
      expect(parse).not.toHaveBeenCalled();
    } finally {
      parse.mockRestore();
    }
  });
});
