import type { Curve } from '../spline/index.ts';

/** A named starting figure: knots in paper order (open P_1…P_{n−1}, closed P_0…P_n) and a move. */
export interface Preset {
  id: string;
  label: string;
  curve: Curve;
  knots: Float64Array;
  /** The knot the paper moves, and by how much (model units). */
  k: number;
  d: [number, number];
}

function build(count: number, f: (j: number) => [number, number]): Float64Array {
  const a = new Float64Array(2 * count);
  for (let j = 0; j < count; j++) {
    const [x, y] = f(j);
    a[2 * j] = Math.round(x * 100) / 100;
    a[2 * j + 1] = Math.round(y * 100) / 100;
  }
  return a;
}

/** The paper's Fig. 2: an open curve, n = 12 (11 knots), knot 6 moved. */
export const fig2: Preset = {
  id: 'fig2',
  label: 'Fig. 2 (open, n = 12, k = 6)',
  curve: 'open',
  knots: build(11, (j) => [10 + 8 * j, 50 + 18 * Math.sin(0.62 * j + 0.3)]),
  k: 6,
  d: [0, 14],
};

/** The paper's Fig. 3: a closed curve, n = 11 (12 knots), knot 6 moved. */
export const fig3: Preset = {
  id: 'fig3',
  label: 'Fig. 3 (closed, n = 11, k = 6)',
  curve: 'closed',
  knots: build(12, (j) => {
    const a = (2 * Math.PI * j) / 12;
    const rad = 34 + 5 * Math.cos(2 * a);
    return [50 + 1.2 * rad * Math.cos(a), 50 + rad * Math.sin(a)];
  }),
  k: 6,
  d: [-12, 6],
};
