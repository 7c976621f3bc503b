import { assertCurve, assertPoints, type Curve } from './indexing.ts';

/**
 * The forward transform, control points → knots: `P_i = (Q_{i−1} + 4 Q_i + Q_{i+1}) / 6`.
 * Open: `Q_0 … Q_n` give `P_1 … P_{n−1}`; closed: `Q_0 … Q_n` give `P_0 … P_n` (indices cyclic).
 */
export function knotsFromControl(
  control: ArrayLike<number>,
  curve: Curve,
  out?: Float64Array,
): Float64Array {
  assertCurve(curve);
  const open = curve === 'open';
  assertPoints(
    control,
    'control',
    open ? 4 : 3,
    `the fewest for ${open ? 'an open' : 'a closed'} curve`,
  );
  const count = control.length / 2;
  const knots = open ? count - 2 : count;
  const p = out ?? new Float64Array(2 * knots);
  if (p.length !== 2 * knots) {
    throw new RangeError(`out must hold ${knots} knots (${2 * knots} numbers), not ${p.length}`);
  }
  for (let j = 0; j < knots; j++) {
    const i = open ? j + 1 : j; // control index of knot at array index j
    const a = open ? i - 1 : (i + count - 1) % count;
    const b = open ? i + 1 : (i + 1) % count;
    p[2 * j] = (control[2 * a]! + 4 * control[2 * i]! + control[2 * b]!) / 6;
    p[2 * j + 1] = (control[2 * a + 1]! + 4 * control[2 * i + 1]! + control[2 * b + 1]!) / 6;
  }
  return p;
}
