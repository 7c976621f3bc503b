/**
 * The page's formulas as TeX, by name. Pure data: the Vite plugin `scripts/vite-katex.ts` renders
 * each to MathML at build time, so the browser ships no math engine. A formula the page shows must
 * be listed here (or be an erratum's `printed`/`corrected`), else `mathNode` throws.
 */
export const FORMULAS = {
  // Sec. 2, the uniform cubic basis on t ∈ [0, 1].
  basis0: 'x_0(t) = \\frac{(1-t)^3}{6}',
  basis1: 'x_1(t) = \\frac{3t^3-6t^2+4}{6}',
  basis2: 'x_2(t) = \\frac{-3t^3+3t^2+3t+1}{6}',
  basis3: 'x_3(t) = \\frac{t^3}{6}',
  segment: 'P_i(t) = x_0(t)\\,Q_{i-1} + x_1(t)\\,Q_i + x_2(t)\\,Q_{i+1} + x_3(t)\\,Q_{i+2}',
  forward: 'P_i = \\frac{Q_{i-1} + 4Q_i + Q_{i+1}}{6}',
  // Finding 1: the moved knot's own control point.
  shift: '\\Delta Q_i = m_i\\,\\Delta P_k',
  centre: 'm_k \\approx \\sqrt{3} = 1.732\\ldots',
  // Near an open end (k = 1, 2, 3): the paper's values and the exact large-n limits (NOTES.md).
  end1Printed: 'm_1 \\approx 90/71 \\approx 1.268',
  end1Limit: 'm_1 \\to 3-\\sqrt{3} = 1.267949\\ldots',
  end2Printed: 'm_2 \\approx 120/71 \\approx 1.690',
  end2Limit: 'm_2 \\to 1.698730\\ldots',
  end3Printed: 'm_3 \\approx 1.73',
  end3Limit: 'm_3 \\to \\sqrt{3}-(2\\sqrt{3}-3)(2-\\sqrt{3})^{4} = 1.729658\\ldots',
  endLimit: 'm_k \\to \\sqrt{3}-(2\\sqrt{3}-3)(2-\\sqrt{3})^{2(k-1)}',
  // Finding 2: symmetry about k.
  symmetric: 'm_{k-i} = m_{k+i}',
  nearlySymmetric: 'm_{k-i} \\approx m_{k+i}',
  asymmetric: 'm_{k-i} \\neq m_{k+i}',
  // Finding 3: each step away.
  ratio: '\\frac{m_{k\\pm(j+1)}}{m_{k\\pm j}} \\approx -(2-\\sqrt{3}) \\approx -0.268',
  decay: '|m_i| \\approx \\sqrt{3}\\,(2-\\sqrt{3})^{|i-k|}',
  // Finding 4: segment differences (Sec. 4).
  difference: "D_i = \\max_{0 \\le t \\le 1} \\frac{|P'_i(t) - P_i(t)|}{|\\Delta P_k|}",
  threeAway: 'D_{k-3},\\ D_{k+2} < 0.04',
} as const;

/** The name of one page formula, a key of `FORMULAS`. */
export type FormulaName = keyof typeof FORMULAS;
