import { spawnSync } from 'node:child_process';
import { csvParseRows } from 'd3-dsv';
import { describe, expect, it } from 'vitest';
import { type FixtureCase, fixture, knotsOf, relativeError } from '../spline/scipyFixture.ts';
import { cli } from './run.ts';

const knotsText = (k: Float64Array) =>
  Array.from({ length: k.length / 2 }, (_, j) => `${k[2 * j]},${k[2 * j + 1]}`).join(';');

/** The CLI's arguments for a fixture case. */
function argsOf(c: FixtureCase, knots = knotsOf(c)): string[] {
  return [
    'curve',
    '--curve',
    c.curve,
    '--knots',
    knotsText(knots),
    '--degree',
    String(c.degree),
    '--spacing',
    c.spacing,
    ...(c.curve === 'open' ? ['--end', c.end] : ['--seam', c.end]),
    '--samples',
    String(fixture.samples),
  ];
}

describe('knotshift curve', () => {
  it('prints scipy’s sampled curve for every degree, spacing and end (n ≤ 40), to 1e-9 relative', () => {
    const cases = fixture.curves.filter((c) => c.count <= 40);
    expect(cases.length).toBeGreaterThan(100);
    for (const c of cases) {
      const r = cli(...argsOf(c));
      expect(r.stderr).toBe('');
      const { points } = JSON.parse(r.stdout) as { points: [number, number][] };
      expect(relativeError(points.flat(), c.points.flat())).toBeLessThan(1e-9);
    }
  });

  it('prints the re-solved curve after a move as "after", as scipy computes it', () => {
    for (const c of fixture.moves) {
      const r = cli(
        ...argsOf(c),
        '--k',
        String(c.curve === 'open' ? c.k + 1 : c.k),
        '--d',
        c.d.join(','),
      );
      const out = JSON.parse(r.stdout) as { points: [number, number][]; after: [number, number][] };
      expect(Object.keys(out)).toEqual(['points', 'after']);
      expect(relativeError(out.after.flat(), c.after.flat())).toBeLessThan(1e-9);
    }
  });

  it('closes the loop: a closed curve’s last point is P_0', () => {
    const r = cli(
      'curve',
      '--curve',
      'closed',
      '--knots',
      '0,0;4,0;4,3;0,3',
      '--degree',
      '2',
      '--samples',
      '9',
    );
    const { points } = JSON.parse(r.stdout) as { points: [number, number][] };
    expect(points).toHaveLength(9);
    expect(points[8]![0]).toBeCloseTo(0, 14);
    expect(points[8]![1]).toBeCloseTo(0, 14);
  });

  it('prints CSV with the after columns when there is a move', () => {
    const rows = csvParseRows(
      cli(
        'curve',
        '--knots',
        '0,0;1,1;2,0;3,1;4,0',
        '--samples',
        '3',
        '--k',
        '3',
        '--d',
        '0,1',
        '--format',
        'csv',
      ).stdout.trim(),
    );
    expect(rows[0]).toEqual(['i', 'x', 'y', 'after_x', 'after_y']);
    expect(rows).toHaveLength(4);
    expect(Number(rows[3]![3])).toBeCloseTo(4, 14);
  });

  it('runs a scipy case piped through `npm run --silent knotshift -- curve …`', () => {
    const c = fixture.curves.find(
      (c) =>
        c.curve === 'closed' &&
        c.degree === 4 &&
        c.spacing === 'centripetal' &&
        c.count === 1000 &&
        c.end === 'mid',
    )!;
    const r = spawnSync('npm', ['run', '--silent', 'knotshift', '--', ...argsOf(c)], {
      encoding: 'utf8',
    });
    expect(r.status).toBe(0);
    const { points } = JSON.parse(r.stdout) as { points: [number, number][] };
    expect(relativeError(points.flat(), c.points.flat())).toBeLessThan(1e-9);
  }, 30_000);

  const bad: [string[], RegExp][] = [
    [['curve', '--samples', '5'], /--knots is required/],
    [['curve', '--knots', '0,0;1,1;2,0'], /--samples is required/],
    [
      ['curve', '--knots', '0,0;1;2,0', '--samples', '5'],
      /--knots must be 'x,y;x,y;…': knot 2 is "1"/,
    ],
    [['curve', '--knots', '0,0;1,x;2,0', '--samples', '5'], /knot 2's y must be a finite number/],
    [['curve', '--knots', '0,0;1,1;2,0', '--samples', '1'], /--samples must be from 2 to 100000/],
    [
      ['curve', '--knots', '0,0;1,1;2,0', '--samples', '5', '--degree', '7'],
      /--degree must be 2, 3, 4 or 5/,
    ],
    [
      ['curve', '--knots', '0,0;1,1;2,0', '--samples', '5', '--spacing', 'arc'],
      /--spacing must be uniform, chord, centripetal/,
    ],
    [['curve', '--knots', '0,0;1,1;2,0', '--samples', '5', '--k', '1'], /--k and --d go together/],
    [
      ['curve', '--knots', '0,0;1,1;2,0', '--samples', '5', '--format', 'svg'],
      /--format must be json or csv/,
    ],
    [['curve', '--knots', '0,0;1,1;2,0', '--samples', '5', '--degree', '5'], /at least 6 points/],
    [
      [
        'curve',
        '--knots',
        '0,0;1,1;2,0;3,3',
        '--samples',
        '5',
        '--degree',
        '2',
        '--end',
        'natural',
      ],
      /natural ends need an odd degree/,
    ],
    [
      ['curve', '--knots', '0,0;1,1;2,0;3,3', '--samples', '5', '--k', '9', '--d', '1,1'],
      /k must be an integer from 1 to 4/,
    ],
    [
      [
        'curve',
        '--knots',
        '0,0;0,0;2,0;3,3',
        '--samples',
        '5',
        '--spacing',
        'chord',
        '--degree',
        '2',
      ],
      /distinct neighbours/,
    ],
    [
      ['curve', '--knots', '0,0;1,1;2,0', '--samples', '5', '--seam', 'edge'],
      /--seam must be mid or scipy/,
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
