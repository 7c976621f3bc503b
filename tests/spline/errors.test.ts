import { describe, expect, it } from 'vitest';
import {
  controlFromKnots,
  evaluate,
  knotsFromControl,
  moveKnot,
  paperMultipliers,
  SplineError,
  segmentDifferences,
  shiftMultipliers,
} from '../../src/spline/index.ts';

type Case = [string, () => unknown, string, RegExp];

const cases: Case[] = [
  [
    'NaN in a Float64Array (found by the sweep)',
    () => controlFromKnots(new Float64Array([0, 0, 1, 1, 2, Number.NaN, 3, 3]), 'open'),
    'knots',
    /NaN at coordinate 5 \(point 2, y\)/,
  ],
  [
    'infinity in a closed Float64Array',
    () => controlFromKnots(new Float64Array([Number.NEGATIVE_INFINITY, 0, 1, 1, 2, 2]), 'closed'),
    'knots',
    /-Infinity at coordinate 0/,
  ],
  [
    'overflowing magnitudes',
    () => controlFromKnots(new Float64Array([1e308, 0, -1e308, 0, 1e308, 0]), 'open'),
    'knots',
    /without overflow/,
  ],
  ['too few knots, open', () => controlFromKnots([1, 2], 'open'), 'knots', /at least 2 points/],
  [
    'too few knots, closed',
    () => controlFromKnots([0, 0, 1, 1], 'closed'),
    'knots',
    /at least 3 points/,
  ],
  [
    'odd-length coordinates',
    () => controlFromKnots([0, 0, 1, 1, 2], 'open'),
    'knots',
    /even number of coordinates.*got 5/,
  ],
  [
    'NaN coordinate',
    () => controlFromKnots([0, 0, Number.NaN, 1, 2, 2], 'closed'),
    'knots',
    /finite numbers.*NaN at coordinate 2 \(point 1, x\)/,
  ],
  [
    'infinite coordinate',
    () => controlFromKnots([0, 0, 1, Number.POSITIVE_INFINITY], 'open'),
    'knots',
    /Infinity at coordinate 3 \(point 1, y\)/,
  ],
  [
    'not an array',
    () => controlFromKnots('0,0,1,1' as unknown as number[], 'open'),
    'knots',
    /array of coordinates/,
  ],
  [
    'unknown curve',
    () => controlFromKnots([0, 0, 1, 1], 'spiral' as 'open'),
    'curve',
    /"open" or "closed".*"spiral"/,
  ],
  [
    'k too large, open',
    () => shiftMultipliers(12, 12, 'open'),
    'k',
    /from 1 to 11 for an open curve with n = 12 \(got 12\)/,
  ],
  ['k zero, open', () => shiftMultipliers(12, 0, 'open'), 'k', /from 1 to 11/],
  [
    'k too large, closed',
    () => shiftMultipliers(11, 12, 'closed'),
    'k',
    /from 0 to 11 for a closed curve/,
  ],
  ['k not an integer', () => segmentDifferences(12, 2.5, 'open'), 'k', /integer.*got 2.5/],
  [
    'n too small, open',
    () => shiftMultipliers(2, 1, 'open'),
    'n',
    /from 3 to .* open curve \(at least 2 knots\)/,
  ],
  [
    'n too small, closed',
    () => paperMultipliers(1, 0, 'closed'),
    'n',
    /from 2 to .* closed curve \(at least 3 knots\)/,
  ],
  ['n not a number', () => shiftMultipliers('12' as unknown as number, 6, 'open'), 'n', /got "12"/],
  [
    'control too short',
    () => knotsFromControl([0, 0, 1, 1, 2, 2], 'open'),
    'control',
    /at least 4 points/,
  ],
  [
    'segment out of range',
    () => evaluate(new Float64Array(8), 'open', 2, 0),
    'segment',
    /from 1 to 1/,
  ],
  [
    'move with NaN',
    () => moveKnot(new Float64Array(8), 'open', 1, Number.NaN, 0),
    'dx',
    /finite number/,
  ],
  [
    'move of a missing knot',
    () => moveKnot(new Float64Array(8), 'open', 3, 1, 0),
    'k',
    /from 1 to 2/,
  ],
];

describe('SplineError', () => {
  for (const [name, call, argument, message] of cases) {
    it(`${name}: names ${argument} and what is allowed`, () => {
      let error: unknown;
      try {
        call();
      } catch (e) {
        error = e;
      }
      expect(error).toBeInstanceOf(SplineError);
      const e = error as SplineError;
      expect(e.argument).toBe(argument);
      expect(e.message).toMatch(message);
      expect(e.allowed.length).toBeGreaterThan(0);
    });
  }
});
