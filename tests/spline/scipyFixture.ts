import { readFileSync } from 'node:fs';
import type { Degree, Seam, Spacing } from '../../src/spline/degrees.ts';
import type { Curve, End } from '../../src/spline/index.ts';

/** One case of tests/spline/fixtures/scipy-degrees.json (scripts/spline-fixtures.py writes it). */
export interface FixtureCase {
  curve: Curve;
  degree: Degree;
  spacing: Spacing;
  /** Open: the end condition; closed: the seam. */
  end: string;
  count: number;
}

interface Fixture {
  scipy: string;
  samples: number;
  knots: Record<Curve, Record<string, [number, number][]>>;
  eulerFrobenius: { degree: Degree; row: number[]; roots: number[] }[];
  curves: (FixtureCase & { points: [number, number][] })[];
  multipliers: (FixtureCase & { k: number; m: number[] })[];
  moves: (FixtureCase & { k: number; d: [number, number]; after: [number, number][] })[];
}

/** The scipy reference values (no Python needed to read them). */
export const fixture: Fixture = JSON.parse(
  readFileSync(new URL('./fixtures/scipy-degrees.json', import.meta.url), 'utf8'),
);

/** The interleaved knots of a case. */
export const knotsOf = (c: FixtureCase): Float64Array =>
  Float64Array.from(fixture.knots[c.curve][String(c.count)]!.flat());

/** The interpolate() spec of a case (its `end` is the seam for a closed curve). */
export function specOf(c: FixtureCase, knots = knotsOf(c)) {
  return {
    degree: c.degree,
    curve: c.curve,
    knots,
    spacing: c.spacing,
    ...(c.curve === 'open' ? { end: c.end as End } : { seam: c.end as Seam }),
  };
}

/** The fixture's (0-based) knot index as the paper's k. */
export const paperK = (c: FixtureCase & { k: number }): number =>
  c.curve === 'open' ? c.k + 1 : c.k;

/** max |a − b| / max |b| over two arrays. */
export function relativeError(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let scale = 0;
  let worst = 0;
  for (let i = 0; i < b.length; i++) scale = Math.max(scale, Math.abs(b[i]!));
  for (let i = 0; i < b.length; i++) worst = Math.max(worst, Math.abs(a[i]! - b[i]!));
  return worst / scale;
}
