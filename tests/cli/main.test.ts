import { spawnSync } from 'node:child_process';
import { csvParseRows } from 'd3-dsv';
import { describe, expect, it } from 'vitest';
import type { TableData } from '../../src/cli/table.ts';
import { shiftMultipliers } from '../../src/spline/index.ts';
import { expectClose } from '../helpers.ts';
import { denseMultipliers } from '../spline/dense.ts';
import { exact, printed } from '../spline/tables.ts';
import { cli } from './run.ts';

describe('knotshift table', () => {
  it('prints Tables 1 and 2 as JSON with full precision, exact and paper values', () => {
    const r = cli('table', '--curve', 'open', '--n', '12', '--k', '6', '--format', 'json');
    expect(r.status).toBe(0);
    const t = JSON.parse(r.stdout) as TableData;
    expect([t.curve, t.n, t.k]).toEqual(['open', 12, 6]);
    expect(t.multipliers.map((x) => x.i)).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]);
    expectClose(
      t.multipliers.map((x) => x.exact),
      exact.mOpen,
      1e-6,
    );
    expectClose(
      t.multipliers.slice(1, 12).map((x) => x.paper!),
      printed.t1a,
      2.1e-4,
    );
    expect(t.segments.map((x) => x.i)).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9, 10]);
    expectClose(
      t.segments.map((x) => x.exact),
      exact.dOpen,
      1e-6,
    );
    expect(t.multipliers[4]!.exact).toBe(shiftMultipliers(12, 6, 'open')[4]); // not rounded
  });

  it('indexes closed segments 0…n and reproduces Table 2(b)', () => {
    const t = JSON.parse(
      cli('table', '--curve=closed', '--n=11', '--k=6', '--format=json').stdout,
    ) as TableData;
    expect(t.segments.map((x) => x.i)).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]);
    expectClose(
      t.segments.map((x) => x.exact),
      exact.dClosed,
      1e-6,
    );
  });

  it('gives null for the paper column where the paper has no formula', () => {
    const t = JSON.parse(
      cli('table', '--n', '4', '--k', '2', '--format', 'json').stdout,
    ) as TableData;
    expect(t.multipliers.every((x) => x.paper === null)).toBe(true);
  });

  it('prints CSV that parses back to the same numbers, with the printed column', () => {
    const r = cli('table', '--n', '12', '--k', '6', '--format', 'csv');
    const rows = csvParseRows(r.stdout.trim());
    expect(rows[0]).toEqual(['table', 'i', 'exact', 'paper', 'printed']);
    const m6 = rows.find((x) => x[0] === 'm' && x[1] === '6')!;
    expect(Number(m6[2])).toBeCloseTo(1.732049, 6);
    expect(m6[4]).toBe('1.7321');
    expect(rows.filter((x) => x[0] === 'D')).toHaveLength(10);
  });

  it('prints Markdown by default', () => {
    const r = cli('table', '--n', '12', '--k', '6');
    expect(r.stdout).toMatch(/^Table 1/);
    expect(r.stdout).toContain('| 6 | 1.732049 | 1.732050 | 1.7321 |');
  });

  const bad: [string[], RegExp][] = [
    [['table', '--n', '12', '--k', '13'], /k must be an integer from 1 to 11/],
    [['table', '--n', 'twelve', '--k', '6'], /--n must be an integer \(got "twelve"\)/],
    [['table', '--n', '1e3', '--k', '6'], /--n must be an integer/],
    [['table', '--n', '12'], /--k is required/],
    [['table', '--n', '12', '--k', '6', '--format', 'xml'], /--format must be md, csv or json/],
    [['table', '--curve', 'spiral', '--n', '12', '--k', '6'], /--curve must be open or closed/],
    [['table', '--n', '12', '--k', '6', '--colour', 'red'], /unknown option --colour/],
    [['table', '--n', '2', '--k', '1'], /n must be an integer from 3/],
    [['table', '--n', '99999999', '--k', '1'], /--n must be at most 1000000/],
    [['table', '--n'], /--n needs a value/],
    [['plot'], /unknown command "plot" \(try: table, figure\)/],
    [['table', 'extra'], /unexpected argument "extra"/],
    [
      ['table', '--n', '12', '--k', '6', '--end', 'clamped'],
      /^knotshift: --end must be paper, natural, not-a-knot \(got "clamped"\)\n$/,
    ],
    [
      ['table', '--curve', 'closed', '--n', '11', '--k', '6', '--end', 'natural'],
      /end must be "paper" for a closed curve \(other ends are only for an open curve\)/,
    ],
    [
      ['table', '--n', '4', '--k', '2', '--end', 'not-a-knot'],
      /n must be an integer from 5 .* with not-a-knot ends \(at least 4 knots\)/,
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

  it('runs as `npm run --silent knotshift -- table …` with the right exit status', () => {
    const ok = spawnSync(
      'npm',
      ['run', '--silent', 'knotshift', '--', 'table', '--n', '12', '--k', '6', '--format', 'json'],
      {
        encoding: 'utf8',
      },
    );
    expect(ok.status).toBe(0);
    expect(JSON.parse(ok.stdout).n).toBe(12);
    const bad = spawnSync(
      'npm',
      ['run', '--silent', 'knotshift', '--', 'table', '--n', '12', '--k', '0'],
      { encoding: 'utf8' },
    );
    expect(bad.status).toBe(2);
    expect(bad.stderr.trim()).toMatch(/^knotshift: k must be/);
  }, 30_000);
});

describe('knotshift table --end', () => {
  const json = (...argv: string[]) =>
    JSON.parse(cli('table', ...argv, '--format', 'json').stdout) as TableData;

  it('names the end in JSON (paper by default) and gives the dense solve’s multipliers', () => {
    expect(json('--n', '12', '--k', '6').end).toBe('paper');
    for (const end of ['natural', 'not-a-knot'] as const) {
      for (const k of [1, 2, 6, 11]) {
        const t = json('--n', '12', '--k', String(k), '--end', end);
        expect([t.curve, t.end, t.n, t.k]).toEqual(['open', end, 12, k]);
        expectClose(
          t.multipliers.map((x) => x.exact),
          denseMultipliers(12, k, end)!,
          1e-13,
        );
        expect(t.segments.map((x) => x.i)).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9, 10]);
        expect([...t.multipliers, ...t.segments].every((x) => x.paper === null)).toBe(true);
      }
    }
    expect(json('--n', '12', '--k', '1', '--end', 'natural').multipliers[1]!.exact).toBe(1);
  });

  it('leaves the paper and printed CSV columns empty on every row with another end', () => {
    const rows = csvParseRows(
      cli('table', '--n', '12', '--k', '6', '--end', 'not-a-knot', '--format', 'csv').stdout.trim(),
    );
    expect(rows[0]).toEqual(['table', 'i', 'exact', 'paper', 'printed']);
    expect(rows).toHaveLength(1 + 13 + 10);
    for (const r of rows.slice(1)) expect([r[3], r[4]]).toEqual(['', '']);
    const m6 = rows.find((x) => x[0] === 'm' && x[1] === '6')!;
    expect(Number(m6[2])).toBeCloseTo(denseMultipliers(12, 6, 'not-a-knot')![6]!, 13);
    // The paper's end at the same n, k has both columns.
    const paper = csvParseRows(cli('table', '--n', '12', '--k', '6', '--format', 'csv').stdout);
    expect(paper.find((x) => x[0] === 'm' && x[1] === '6')![4]).toBe('1.7321');
  });

  it('names the end in the Markdown heads and shows — for the paper’s columns', () => {
    const r = cli('table', '--n', '12', '--k', '6', '--end', 'natural');
    expect(r.status).toBe(0);
    const heads = r.stdout.split('\n').filter((l) => l.startsWith('Table'));
    expect(heads).toHaveLength(2);
    for (const h of heads) expect(h).toContain('open curve, natural ends');
    const rows = r.stdout.split('\n').filter((l) => /^\| \d/.test(l));
    expect(rows).toHaveLength(23);
    for (const l of rows) expect(l).toMatch(/\| — \| — \|$/);
    expect(cli('table', '--n', '12', '--k', '6').stdout).not.toContain('ends');
  });
});
