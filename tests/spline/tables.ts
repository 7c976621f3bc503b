/** The paper's tables as printed (4 decimals) and the exact values of NOTES.md (6 decimals). */
export const printed = {
  /** Table 1(a), open, n = 12, k = 6, m_i for i = 1…11. */
  t1a: [
    -0.0018, 0.0088, -0.0333, 0.1244, -0.4643, 1.7321, -0.4641, 0.1243, -0.0333, 0.0088, -0.0018,
  ],
  /** Table 1(b), closed, n = 11, k = 6, m_i for i = 0…6. */
  t1b: [0.0013, -0.0026, 0.009, -0.0333, 0.1244, -0.4641, 1.7321],
  /** Table 2(a), open, n = 12, k = 6, D_i for i = 1…10. */
  t2a: [0.0028, 0.0098, 0.0367, 0.1368, 1.0, 1.0, 0.1367, 0.0366, 0.0099, 0.0028],
  /** Table 2(b), closed, n = 11, k = 6, D_i for i = 0…5. */
  t2b: [0.0006, 0.0026, 0.0098, 0.0367, 0.1367, 1.0],
};

export const exact = {
  /** Open, n = 12, k = 6, m_i for i = 0…12. */
  mOpen: [
    -0.001751, -0.001751, 0.008757, -0.033275, 0.124343, -0.464098, 1.732049, -0.464098, 0.124343,
    -0.033275, 0.008757, -0.001751, -0.001751,
  ],
  /** Open, n = 12, k = 6, D_i for i = 1…10. */
  dOpen: [0.002775, 0.009853, 0.03664, 0.136706, 1.0, 1.0, 0.136706, 0.03664, 0.009853, 0.002775],
  /** Closed, n = 11, k = 6, m_i for i = 0…11. */
  mClosed: [
    0.001282, -0.002564, 0.008974, -0.033333, 0.124359, -0.464103, 1.732051, -0.464103, 0.124359,
    -0.033333, 0.008974, -0.002564,
  ],
  /** Closed, n = 11, k = 6, D_i for i = 0…11. */
  dClosed: [
    0.00057, 0.002592, 0.009805, 0.036627, 0.136702, 1.0, 1.0, 0.136702, 0.036627, 0.009805,
    0.002592, 0.00057,
  ],
};

/** Paper indices where the 4-decimal rounding of `values` differs from the printed table. */
export function off(values: ArrayLike<number>, table: number[], first: number): number[] {
  return table.flatMap((v, j) =>
    Math.abs(Math.round(values[j]! * 1e4) / 1e4 - v) > 1e-9 ? [j + first] : [],
  );
}
