import { powerCoefficients } from './basis.ts';
import { maxAbsCubic } from './cubic.ts';
import { segmentControlIndices } from './evaluate.ts';
import {
  assertCurve,
  assertCurveEnd,
  assertK,
  assertN,
  type Curve,
  type End,
  firstIndex,
  segmentCount,
} from './indexing.ts';
import { shiftMultipliers } from './multipliers.ts';

/**
 * Segment differences from multipliers: since every ΔQ_i is `m_i ΔP_k`, the change of segment i
 * is `ΔP_k` times the scalar cubic `Σ_j m_j x_j(t)`, and `D_i` is the maximum of its absolute
 * value on [0, 1] (Sec. 4). Array index j holds segment `j + firstIndex(curve)`.
 */
export function differencesFromMultipliers(
  m: ArrayLike<number>,
  curve: Curve,
  out?: Float64Array,
): Float64Array {
  const count = m.length;
  const segments = segmentCount(count - 1, curve);
  const d = out ?? new Float64Array(segments);
  if (d.length !== segments)
    throw new RangeError(`out must hold ${segments} differences, not ${d.length}`);
  const first = firstIndex(curve);
  for (let j = 0; j < segments; j++) {
    const [a, b, c, e] = segmentControlIndices(count, curve, j + first);
    const [c0, c1, c2, c3] = powerCoefficients(m[a]!, m[b]!, m[c]!, m[e]!);
    d[j] = maxAbsCubic(c0, c1, c2, c3);
  }
  return d;
}

/**
 * Exact segment differences `D_i = max_t |P'_i(t) − P_i(t)| / |ΔP_k|` for a move of knot k
 * (Table 2), for segments open `i = 1 … n−2` (array index i − 1), closed `i = 0 … n`; `end` is
 * the open curve's end condition (ENDS).
 */
export function segmentDifferences(
  n: number,
  k: number,
  curve: Curve,
  out?: Float64Array,
  end: End = 'paper',
): Float64Array {
  assertCurve(curve);
  assertCurveEnd(curve, end);
  assertN(n, curve, undefined, end);
  assertK(k, n, curve);
  return differencesFromMultipliers(shiftMultipliers(n, k, curve, undefined, end), curve, out);
}
