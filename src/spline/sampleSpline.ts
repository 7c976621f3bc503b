import { basisValues, findSpan } from './bsplineBasis.ts';
import { SplineError, showValue } from './errors.ts';
import type { DegreeSpline } from './interpolate.ts';
import { cyclicMargin } from './knotVectors.ts';

/** Scratch basis values (degree ≤ 5). */
const W = new Float64Array(6);

/**
 * The curve's point at parameter x (de Boor; a closed curve's x taken round its loop), from any
 * coefficients laid out like `spline.control` — e.g. a move's ΔQ — with `dim` numbers per
 * control point (2 for points, 1 for multipliers). Written into `out`.
 */
export function splinePoint(
  spline: DegreeSpline,
  x: number,
  out: Float64Array = new Float64Array(2),
  control: ArrayLike<number> = spline.control,
  dim = 2,
): Float64Array {
  const { degree: d, t } = spline;
  const w = W;
  out.fill(0, 0, dim);
  if (spline.curve === 'open') {
    const size = t.length - d - 1;
    const at = Math.min(Math.max(x, t[d]!), t[size]!);
    const span = findSpan(t, d, size, at);
    basisValues(t, d, span, at, w);
    for (let j = 0; j <= d; j++)
      for (let c = 0; c < dim; c++) out[c]! += w[j]! * control[dim * (span - d + j) + c]!;
    return out;
  }
  const N = spline.count;
  const E = cyclicMargin(d);
  const lo = t[E]!;
  const period = spline.params[N]! - spline.params[0]!;
  let at = lo + ((((x - lo) % period) + period) % period);
  if (at >= t[E + N]!) at = lo;
  const span = findSpan(t, E, E + N, at);
  basisValues(t, d, span, at, w);
  for (let j = 0; j <= d; j++) {
    const label = (((span - d + j - spline.tOffset) % N) + N) % N;
    for (let c = 0; c < dim; c++) out[c]! += w[j]! * control[dim * label + c]!;
  }
  return out;
}

/**
 * `samples` points at equal steps of the normalised parameter from the first knot to the last
 * (closed: the whole loop, back to P_0), interleaved into `out`.
 */
export function sampleSpline(
  spline: DegreeSpline,
  samples: number,
  out?: Float64Array,
): Float64Array {
  if (!Number.isInteger(samples) || samples < 2)
    throw new SplineError('samples', 'an integer of at least 2', showValue(samples));
  const o = out ?? new Float64Array(2 * samples);
  if (o.length !== 2 * samples)
    throw new RangeError(`out must hold ${samples} points, not ${o.length / 2}`);
  const x = spline.params;
  const a = x[0]!;
  const b = x[x.length - 1]!;
  const p = new Float64Array(2);
  for (let j = 0; j < samples; j++) {
    const u = j === samples - 1 ? b : a + ((b - a) * j) / (samples - 1);
    splinePoint(spline, u, p);
    o[2 * j] = p[0]!;
    o[2 * j + 1] = p[1]!;
  }
  return o;
}
