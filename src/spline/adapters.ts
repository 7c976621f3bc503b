/** Interleaved coordinates `[x0, y0, x1, y1, …]` from `[x, y]` tuples (a copy; the input is not touched). */
export function fromTuples(
  points: ReadonlyArray<readonly [number, number]>,
  out?: Float64Array,
): Float64Array {
  const a = out ?? new Float64Array(2 * points.length);
  for (let i = 0; i < points.length; i++) {
    const p = points[i]!;
    a[2 * i] = p[0];
    a[2 * i + 1] = p[1];
  }
  return a;
}

/** `[x, y]` tuples from interleaved coordinates. */
export function toTuples(flat: ArrayLike<number>): [number, number][] {
  const out: [number, number][] = [];
  for (let i = 0; i + 1 < flat.length; i += 2) out.push([flat[i]!, flat[i + 1]!]);
  return out;
}
