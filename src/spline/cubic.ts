/**
 * `max_{0≤t≤1} |c0 + c1 t + c2 t² + c3 t³|`, exactly: the maximum of |a cubic| on a closed
 * interval is at an end point or at a real root of its derivative `c1 + 2c2 t + 3c3 t²`, found
 * with the cancellation-free form of the quadratic formula. No sampling.
 */
export function maxAbsCubic(c0: number, c1: number, c2: number, c3: number): number {
  const at = (t: number) => Math.abs(c0 + t * (c1 + t * (c2 + t * c3)));
  let best = Math.max(at(0), at(1));
  const consider = (t: number) => {
    if (t > 0 && t < 1) best = Math.max(best, at(t));
  };
  const a = 3 * c3;
  const b = 2 * c2;
  const c = c1;
  if (a === 0) {
    if (b !== 0) consider(-c / b);
    return best;
  }
  const disc = b * b - 4 * a * c;
  if (disc < 0) return best;
  const q = -0.5 * (b + Math.sign(b || 1) * Math.sqrt(disc));
  consider(q / a);
  if (q !== 0) consider(c / q);
  return best;
}
