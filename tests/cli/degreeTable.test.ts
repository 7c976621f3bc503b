import { csvParseRows } from 'd3-dsv';
import { describe, expect, it } from 'vitest';
import type { TableData } from '../../src/cli/table.ts';
import { expectClose } from '../helpers.ts';
import { fixture, knotsOf, paperK } from '../spline/scipyFixture.ts';
import { cli } from './run.ts';

const json = (...argv: string[]) => {
  const r = cli('table', ...argv, '--format', 'json');
  expect(r.stderr).toBe('');
  return JSON.parse(r.stdout) as TableData;
};
const knotsText = (k: Float64Array) =>
  Array.from({ length: k.length / 2 }, (_, j) => `${k[2 * j]},${k[2 * j + 1]}`).join(';');

describe('knotshift table --degree', () => {
  it('gives the dense circulant inverse of a closed curve for degree 2–5 (rows labelled by the knot each B-spline is centred on)', () => {
    for (const c of fixture.multipliers.filter(
      (c) => c.curve === 'closed' && c.spacing === 'uniform' && c.end === 'mid' && c.count <= 40,
    )) {
      const t = json(
        '--curve',
        'closed',
        '--n',
        String(c.count - 1),
        '--k',
        String(c.k),
        '--degree',
        String(c.degree),
      );
      expect([t.degree, t.spacing, t.n, t.k]).toEqual([c.degree, 'uniform', c.count - 1, c.k]);
      expect(t.multipliers.map((r) => r.i)).toEqual(c.m.map((_, i) => i));
      expectClose(
        t.multipliers.map((r) => r.exact),
        c.m,
        1e-11,
      );
      expect(t.segments).toHaveLength(c.count);
      if (c.degree !== 3)
        expect([...t.multipliers, ...t.segments].every((r) => r.paper === null)).toBe(true);
    }
  });

  it('gives scipy’s dense solve for an open curve, and the linear response at chord parameters', () => {
    for (const c of fixture.multipliers.filter((c) => c.curve === 'open' && c.degree !== 3)) {
      const args =
        c.spacing === 'uniform'
          ? ['--n', String(c.count + 1)]
          : ['--knots', knotsText(knotsOf(c)), '--spacing', c.spacing];
      const t = json(
        '--k',
        String(paperK(c)),
        '--degree',
        String(c.degree),
        '--end',
        c.end,
        ...args,
      );
      expectClose(
        t.multipliers.map((r) => r.exact),
        c.m,
        1e-11,
      );
      expect(t.multipliers[0]!.i).toBe(c.end === 'natural' ? 1 - (c.degree - 1) / 2 : 1);
    }
  });

  it('leaves degree 3 as it was, the paper’s columns and all', () => {
    const paper = cli('table', '--n', '12', '--k', '6').stdout;
    expect(cli('table', '--n', '12', '--k', '6', '--degree', '3').stdout).toBe(paper);
    expect(json('--n', '12', '--k', '6').degree).toBe(3);
    const rows = csvParseRows(
      cli('table', '--n', '12', '--k', '6', '--degree', '4', '--format', 'csv').stdout.trim(),
    );
    for (const r of rows.slice(1)) expect([r[3], r[4]]).toEqual(['', '']);
    const md = cli('table', '--n', '12', '--k', '6', '--degree', '4').stdout;
    expect(md).toContain(
      "open curve, degree 4, not-a-knot ends (the paper's columns do not apply), n = 12, k = 6",
    );
  });

  it('names the seam of an even closed curve', () => {
    expect(json('--curve', 'closed', '--n', '11', '--k', '3', '--degree', '2').seam).toBe('mid');
    expect(
      json('--curve', 'closed', '--n', '11', '--k', '3', '--degree', '2', '--seam', 'scipy').seam,
    ).toBe('scipy');
  });

  const bad: [string[], RegExp][] = [
    [
      ['table', '--n', '12', '--k', '6', '--degree', '6'],
      /--degree must be 2, 3, 4 or 5 \(got 6\)/,
    ],
    [['table', '--n', '12', '--k', '6', '--spacing', 'chord'], /--spacing chord needs --knots/],
    [
      ['table', '--n', '4', '--k', '2', '--degree', '5'],
      /--n must be at least 7 for an open curve of degree 5/,
    ],
    [
      ['table', '--n', '12', '--k', '6', '--degree', '4', '--end', 'natural'],
      /natural ends need an odd degree/,
    ],
    [
      ['table', '--n', '12', '--k', '6', '--degree', '5', '--end', 'paper'],
      /the paper's end is for the uniform cubic/,
    ],
    [
      ['table', '--n', '9', '--k', '2', '--knots', '0,0;1,1;2,0', '--degree', '2'],
      /--n must match --knots/,
    ],
  ];
  for (const [argv, message] of bad) {
    it(`rejects ${argv.join(' ')} with one line on stderr and status 2`, () => {
      const r = cli(...argv);
      expect(r.status).toBe(2);
      expect(r.stdout).toBe('');
      expect(r.stderr).toMatch(message);
      expect(r.stderr.trim().split('\n')).toHaveLength(1);
    });
  }
});
