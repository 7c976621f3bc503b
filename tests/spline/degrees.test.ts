import { expect, it } from 'vitest';
import * as degrees from '../../src/spline/degrees.ts';

it('exports exactly the documented API (docs/library.md, knotshift/spline/degrees)', () => {
  expect(Object.keys(degrees).sort()).toEqual(
    [
      'DECAY_RATIOS',
      'DEGREES',
      'SEAMS',
      'SPACINGS',
      'assertDegree',
      'assertKnot',
      'assertSpacing',
      'cardinalBSpline',
      'cardinalMultiplier',
      'centreOffset',
      'centreRow',
      'circulant',
      'curveDifferences',
      'curveModel',
      'cyclicKnotVector',
      'degreeWindow',
      'eulerFrobeniusRoots',
      'interpolate',
      'knotLabels',
      'knotParameters',
      'maxOnUnit',
      'minKnotsDegree',
      'moveKnotDegree',
      'multiplierDifferences',
      'naturalOrders',
      'openKnotVector',
      'resolveEnd',
      'respline',
      'sampleSpline',
      'segmentTotal',
      'splineMultipliers',
      'splinePoint',
      'uniformMultipliers',
    ].sort(),
  );
});

it('curveModel gives a page the control points, samples and multipliers in one call', () => {
  const knots = [0, 0, 1, 2, 3, 1, 4, -1, 6, 0, 7, 2];
  const m = degrees.curveModel({ degree: 4, curve: 'closed', knots, spacing: 'chord' }, 50, 2);
  expect(m.control).toBe(m.spline.control);
  expect(m.points).toHaveLength(100);
  expect(m.multipliers).toEqual(degrees.splineMultipliers(m.spline, 2));
  expect(degrees.curveModel({ degree: 2, curve: 'open', knots }, 3).multipliers).toBeNull();
});
