import {
  type Degree,
  interpolate,
  minKnotsDegree,
  multiplierDifferences,
  resolveEnd,
  type Seam,
  type Spacing,
  splineMultipliers,
} from '../spline/degrees.ts';
import { type Curve, type End, firstIndex, knotCount } from '../spline/index.ts';
import { UsageError } from './args.ts';
import type { TableData } from './table.ts';

/**
 * Tables 1 and 2 beyond the paper's curve: degree 2–5 and chord or centripetal spacing (which
 * need the knots, for their parameters). Rows i are the paper's labels: control point j is
 * Q_{j+firstLabel} (centred on knot P_i when uniform), segment i runs from P_i to P_{i+1}. The
 * multipliers are the linear response at the knots' parameters; D_i are theirs
 * (multiplierDifferences). `paper` is null on every row.
 */
export function degreeTableData(
  curve: Curve,
  n: number,
  k: number,
  degree: Degree,
  spacing: Spacing,
  knots: Float64Array | null,
  end: End | undefined,
  seam: Seam | undefined,
): TableData {
  const resolved = resolveEnd(degree, curve, spacing, end);
  if (!knots && spacing !== 'uniform')
    throw new UsageError(`--spacing ${spacing} needs --knots (its parameters come from them)`);
  const count = knots ? knots.length / 2 : knotCount(n, curve);
  const fewest = minKnotsDegree(degree, curve, resolved);
  if (count < fewest) {
    const min = curve === 'open' ? fewest + 1 : fewest - 1;
    throw new UsageError(
      `--n must be at least ${min} for ${curve === 'open' ? 'an open' : 'a closed'} curve of degree ${degree}${curve === 'open' ? ` with ${resolved} ends` : ''} (at least ${fewest} knots; got ${n})`,
    );
  }
  const spline = interpolate({
    degree,
    curve,
    knots: knots ?? new Float64Array(2 * count),
    spacing,
    ...(end === undefined ? {} : { end }),
    ...(seam === undefined ? {} : { seam }),
  });
  const m = splineMultipliers(spline, k);
  const d = multiplierDifferences(spline, m);
  const first = firstIndex(curve);
  return {
    curve,
    end: resolved,
    degree,
    spacing,
    ...(curve === 'closed' && degree % 2 === 0 ? { seam: spline.seam } : {}),
    n,
    k,
    multipliers: Array.from(m, (exact, j) => ({ i: j + spline.firstLabel, exact, paper: null })),
    segments: Array.from(d, (exact, j) => ({ i: j + first, exact, paper: null })),
  };
}
