import { describe, expect, it } from 'vitest';
import {
  DEGREES,
  equalNeighbours,
  fewestKnots,
  fewestKnotsAt,
  SPACINGS,
} from '../../src/model/state.ts';
import * as lib from '../../src/spline/degrees.ts';

describe('the state’s degree and spacing lists', () => {
  it('are the library’s (state.ts keeps its own copy, so the element need not load it)', () => {
    expect(DEGREES).toEqual(lib.DEGREES);
    expect(SPACINGS).toEqual(lib.SPACINGS);
  });

  it('fewestKnotsAt is the library’s minKnotsDegree for the end the figure solves with', () => {
    for (const curve of ['open', 'closed'] as const)
      for (const end of ['paper', 'natural', 'not-a-knot'] as const)
        for (const degree of DEGREES)
          for (const spacing of SPACINGS) {
            if (curve === 'closed' && end !== 'paper') continue;
            const paper = degree === 3 && spacing === 'uniform';
            const solved =
              curve === 'closed'
                ? 'paper'
                : paper
                  ? end
                  : end === 'natural' && degree % 2 === 1
                    ? 'natural'
                    : 'not-a-knot';
            expect(fewestKnotsAt(curve, end, degree, spacing), `${curve} ${end} ${degree}`).toBe(
              lib.minKnotsDegree(degree, curve, solved),
            );
            if (paper)
              expect(fewestKnotsAt(curve, end, 3, 'uniform')).toBe(fewestKnots(curve, end));
          }
  });

  it('equalNeighbours finds the first repeated neighbour, round the loop when closed', () => {
    const k = Float64Array.of(0, 0, 1, 0, 2, 0, 0, 0);
    expect(equalNeighbours(k, 'open')).toBeNull();
    expect(equalNeighbours(k, 'closed')).toEqual([3, 0]);
    expect(equalNeighbours(Float64Array.of(0, 0, 1, 1, 1, 1), 'open')).toEqual([1, 2]);
  });
});
