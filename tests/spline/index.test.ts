import { expect, it } from 'vitest';
import * as spline from '../../src/spline/index.ts';

it('exports exactly the documented API', () => {
  expect(Object.keys(spline).sort()).toEqual(
    [
      'SplineError',
      'ENDS',
      'assertEnd',
      'basisWeights',
      'catmullRomBezier',
      'catmullRomDifferences',
      'catmullRomSecondJumps',
      'controlFromKnots',
      'differencesFromMultipliers',
      'differencesFromPrinted',
      'PRINTED_EXAMPLES',
      'printedMultipliers',
      'reproduces',
      'round4',
      'table2Provenance',
      'errata',
      'evaluate',
      'firstIndex',
      'fromTuples',
      'knotCount',
      'knotRange',
      'knotsFromControl',
      'linearSystem',
      'maxAbsCubic',
      'minKnots',
      'moveKnot',
      'moveWindow',
      'nFromKnotCount',
      'openCentreLimit',
      'paperMultipliers',
      'paperSegmentDifferences',
      'powerCoefficients',
      'printedTable',
      'sampleCurve',
      'schemeMultipliers',
      'segmentControlIndices',
      'segmentCount',
      'segmentDifferences',
      'shiftMultipliers',
      'toTuples',
      'WINDOW',
    ].sort(),
  );
});

it('round-trips tuples', () => {
  expect(
    spline.toTuples(
      spline.fromTuples([
        [1, 2],
        [3, 4],
      ]),
    ),
  ).toEqual([
    [1, 2],
    [3, 4],
  ]);
});
