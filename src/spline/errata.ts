import {
  a1LastLine,
  bSequence,
  C4,
  C5,
  dimensionCheck,
  EQ7,
  EQ19,
  EQ31,
  EQ37,
  endValue,
  formulaCheck,
  forwardSign,
  q4LeftSide,
  range,
  seriesBrace,
  symmetry,
} from './errataChecks.ts';
import type { ErratumCheck, FormulaScope } from './erratumCheck.ts';

/** The id of an erratum, one literal per entry of `errata` (the table below has exactly these keys). */
export type ErratumId =
  | 'abstract-symmetry'
  | 'forward-elimination-sign'
  | 'eq7-exponent'
  | 'eq19-factor'
  | 'c4-square'
  | 'eq31-exponent'
  | 'c5-exponent'
  | 'eq37-38-factor'
  | 'appendix1-braces'
  | 'k1-limit'
  | 'k2-limit'
  | 'sec31-aij-range'
  | 'sec32-q-length'
  | 'eq-a1-last-index'
  | 'appendix2-series-brace'
  | 'appendix2-q4-left-side';

/** One erratum of the paper: where, the printed and the corrected form (TeX), and a live check. */
export interface Erratum {
  /** A stable id (the page's anchors, the translations' keys). */
  id: ErratumId;
  /** Where in the paper, e.g. "Eq. (19)". */
  where: string;
  /** `misprint`: the print is wrong; `approximation`: a rounded value the text presents as the result. */
  kind: 'misprint' | 'approximation';
  /**
   * `major`: a formula, value or statement the reader would use is wrong; `minor`: a slip in an
   * intermediate step or in notation, where the paper's final results are printed right.
   */
  severity: 'major' | 'minor';
  /** The printed form, TeX. */
  printed: string;
  /** The corrected form, TeX. */
  corrected: string;
  /** One sentence on what is wrong. */
  note: string;
  /** For a closed form of the multipliers: where its check runs (the tests use it too). */
  formula?: FormulaScope;
  /** Recomputes the evidence against the exact solve or the paper's scheme (a few ms). */
  check(): ErratumCheck;
}

/**
 * The errata by id, in the order the page lists them: the major ones in the paper's order, the
 * paper's two approximations, then the minor slips in intermediate steps. Keyed by id, so an id
 * can be neither listed twice nor left out.
 */
const ENTRIES: { readonly [id in ErratumId]: Omit<Erratum, 'id'> } = {
  'abstract-symmetry': {
    where: 'Abstract, finding ii',
    kind: 'misprint',
    severity: 'major',
    printed: '\\text{closed: nearly symmetric; open: symmetric}',
    corrected: '\\text{open: nearly symmetric; closed: symmetric}',
    note: '"Open" and "closed" are swapped; the body (eq. (41)) and the conclusion have it right.',
    check: symmetry,
  },
  'forward-elimination-sign': {
    where: 'Sec. 3.1 and App. 2, forward elimination',
    kind: 'misprint',
    severity: 'major',
    printed: "\\Delta P'_i = (2-\\sqrt{3})^{i-k}\\,\\Delta P_k",
    corrected: "\\Delta P'_i = (\\sqrt{3}-2)^{i-k}\\,\\Delta P_k",
    note: 'Each elimination step multiplies by −1/a′ ≈ −(2 − √3): the print drops the sign.',
    check: forwardSign,
  },
  'eq7-exponent': {
    where: 'Eq. (7)',
    kind: 'misprint',
    severity: 'major',
    printed: '\\{\\sqrt{3}+2-(\\sqrt{3}-2)^{2(n-k-i+1)}\\}',
    corrected: '\\{\\sqrt{3}+2-(\\sqrt{3}-2)^{2(i-1)}\\}',
    note: 'The exponent inside the braces is 2(i − 1), as in the appendix eq. (A.3).',
    formula: EQ7,
    check: formulaCheck(EQ7, 'k = 4…n−1'),
  },
  'eq19-factor': {
    where: 'Eq. (19), k = 1',
    kind: 'misprint',
    severity: 'major',
    printed: '(-1/17)',
    corrected: '(-1/71)',
    note: 'The leading factor is −1/71 (b₄ = 71), not −1/17.',
    formula: EQ19,
    check: formulaCheck(EQ19, 'k = 1'),
  },
  'c4-square': {
    where: 'c₄ (k = 2), after eq. (28)',
    kind: 'misprint',
    severity: 'major',
    printed: 'c_4 = (5/71)^2(\\sqrt{3}-2)\\{\\cdots\\}',
    corrected: 'c_4 = (5/71^2)(\\sqrt{3}-2)\\{\\cdots\\}',
    note: 'Only 71 is squared.',
    formula: C4,
    check: formulaCheck(C4, 'k = 2'),
  },
  'eq31-exponent': {
    where: 'Eq. (31), k = 3',
    kind: 'misprint',
    severity: 'major',
    printed: '(7\\sqrt{3}-12)(\\sqrt{3}-2)^{2(i-1)}',
    corrected: '(7\\sqrt{3}-12)(\\sqrt{3}-2)^{2(i-2)}',
    note: 'Found by checking the print against the exact solve: the exponent is 2(i − 2), as in its twins (19) and (25); as printed, m at i = n − 2 is 1.8% off.',
    formula: EQ31,
    check: formulaCheck(EQ31, 'k = 3'),
  },
  'c5-exponent': {
    where: 'c₅ (k = 3), after eq. (34)',
    kind: 'misprint',
    severity: 'major',
    printed: 'c_5 = (1/71)[6+(19/71)\\{\\sqrt{3}+(45-26\\sqrt{3})(\\sqrt{3}-2)^{2(n-5)}\\}]',
    corrected: 'c_5 = (1/71)[6+(19/71)\\{\\sqrt{3}+(45-26\\sqrt{3})(\\sqrt{3}-2)^{2(n-6)}\\}]',
    note: 'Found by checking the print against the paper’s own elimination: c₅ = (6 − ΔQ₄)/71 with ΔQ₄ from eq. (31) at i = n − 4, so its exponent is 2(n − 6), as in c₃ and c₄; the print follows from the printed (31), and as printed m₃ at n = 5 is 1.727285 (exact 1.696429, corrected 1.696435).',
    formula: C5,
    check: formulaCheck(C5, 'k = 3'),
  },
  'eq37-38-factor': {
    where: 'Eqs. (37), (38), closed curve',
    kind: 'misprint',
    severity: 'major',
    printed: '\\Delta Q_{k-i} = [(-1)^i\\{R_{n-i+1}-(-1)^nR_i\\}/c_6]\\,\\Delta P_k',
    corrected: '\\Delta Q_{k-i} = [3(-1)^i\\{R_{n-i+1}-(-1)^nR_i\\}/c_6]\\,\\Delta P_k',
    note: 'Both lack the factor 3 that eq. (39) has; with it they equal the exact solve.',
    formula: EQ37,
    check: formulaCheck(EQ37, 'every k'),
  },
  'appendix1-braces': {
    where: 'App. 1, closed form of b_i',
    kind: 'misprint',
    severity: 'major',
    printed:
      'b_i = \\{(1+\\sqrt{3})(2+\\sqrt{3})\\}^{i-1} + \\{(1-\\sqrt{3})(2-\\sqrt{3})\\}^{i-1}/2',
    corrected: 'b_i = \\{(1+\\sqrt{3})(2+\\sqrt{3})^{i-1} + (1-\\sqrt{3})(2-\\sqrt{3})^{i-1}\\}/2',
    note: 'The braces are misplaced; the body’s form below eq. (4) is right.',
    check: bSequence,
  },
  'k1-limit': {
    where: 'Sec. 3.1 2), k = 1',
    kind: 'approximation',
    severity: 'major',
    printed: '\\Delta Q_1 \\approx (90/71)\\,\\Delta P_1',
    corrected: '\\Delta Q_1 \\to (3-\\sqrt{3})\\,\\Delta P_1 = 1.267949\\ldots\\,\\Delta P_1',
    note: '90/71 drops c₃; for large n the exact value is 3 − √3.',
    check: endValue(1, 90 / 71),
  },
  'k2-limit': {
    where: 'Sec. 3.1 3), k = 2',
    kind: 'approximation',
    severity: 'major',
    printed: '\\Delta Q_2 \\approx (120/71)\\,\\Delta P_2',
    corrected: '\\Delta Q_2 \\to 1.698730\\ldots\\,\\Delta P_2',
    note: '120/71 drops c₄; for large n the exact value is √3 − (2√3 − 3)(2 − √3)².',
    check: endValue(2, 120 / 71),
  },
  'sec31-aij-range': {
    where: 'Sec. 3.1 1), below eq. (3)',
    kind: 'misprint',
    severity: 'minor',
    printed: 'a_{ij}\\ (i, j = 1, 2, \\dots, n+1)',
    corrected: 'a_{ij}\\ (i, j = 1, 2, \\dots, n-1)',
    note: 'Matrix (1) acts on Q₁ … Qₙ₋₁, so it is (n − 1) × (n − 1): its indices run to n − 1, as in eq. (4) and App. 1.',
    check: dimensionCheck(
      'number of indices of a_ij against the rows of matrix (1), n = 3…30',
      'open',
      [3, 30],
      (n) => range(1, n + 1).length,
      (n) => range(1, n - 1).length,
    ),
  },
  'sec32-q-length': {
    where: 'Sec. 3.2, below eq. (35)',
    kind: 'misprint',
    severity: 'minor',
    printed: 'Q = [Q_{-1}\\ Q_0\\ \\cdots\\ Q_n]^T',
    corrected: 'Q = [Q_0\\ Q_1\\ \\cdots\\ Q_n]^T',
    note: 'Q₋₁ = Qₙ is no unknown of its own: matrix (35) is (n + 1) × (n + 1), over Q₀ … Qₙ, as ΔQ in eq. (36).',
    check: dimensionCheck(
      'entries of Q against the columns of matrix (35), n = 2…30',
      'closed',
      [2, 30],
      (n) => range(-1, n).length,
      (n) => range(0, n).length,
    ),
  },
  'eq-a1-last-index': {
    where: 'App. 2, eq. (A.1), last line',
    kind: 'misprint',
    severity: 'minor',
    printed: '\\Delta Q_k = (2-\\sqrt{3})\\{6+(7-4\\sqrt{3})c_{n-k}\\}\\,\\Delta P_k',
    corrected: '\\Delta Q_k = (2-\\sqrt{3})\\{6+(7-4\\sqrt{3})c_{n-k-1}\\}\\,\\Delta P_k',
    note: 'The brace is c_{n−k} = 6 + (7 − 4√3)c_{n−k−1} of (A.2), as the line ΔQ_{n−i} = −cᵢ(√3 − 2)^{n−k−i+1}ΔP_k at i = n − k says; (A.3) and eq. (13) are right.',
    check: a1LastLine,
  },
  'appendix2-series-brace': {
    where: 'App. 2, below eq. (A.2)',
    kind: 'misprint',
    severity: 'minor',
    printed:
      'c_i = 6\\{1+(7-4\\sqrt{3})+\\cdots+(7-4\\sqrt{3})^{i-2}+(7-4\\sqrt{3})^{i-1}\\}\\,c_1',
    corrected: 'c_i = 6\\{1+(7-4\\sqrt{3})+\\cdots+(7-4\\sqrt{3})^{i-2}\\}+(7-4\\sqrt{3})^{i-1}c_1',
    note: 'The brace closes too late: only the geometric series is multiplied by 6, and c₁ only by (7 − 4√3)^{i−1}; as printed, i = 4 gives 30.59 for c₄ = 6.4635. The next line, (3 + 2√3){1 − (7 − 4√3)^{i−1}} + (7 − 4√3)^{i−1}c₁, is right.',
    check: seriesBrace,
  },
  'appendix2-q4-left-side': {
    where: 'App. 2, back substitution for ΔQ_{k−1} … ΔQ_1',
    kind: 'misprint',
    severity: 'minor',
    printed: '\\Delta Q_k = (\\sqrt{3}-2)^{k-4}\\,\\Delta Q_k',
    corrected: '\\Delta Q_4 = (\\sqrt{3}-2)^{k-4}\\,\\Delta Q_k',
    note: 'The left side is ΔQ₄: the chain ΔQ_{k−1} = (√3 − 2)ΔQₖ, ΔQ_{k−2} = (√3 − 2)²ΔQₖ, … ends at row 4, the last with the pivot 2 + √3; the next line, ΔQ₃ = (−19/71)(√3 − 2)^{k−4}ΔQₖ, is (−19/71)ΔQ₄.',
    check: q4LeftSide,
  },
};

/** The errata of Yamasaki & Aizawa (1987), each with a check against the exact solve or the paper's scheme. */
export const errata: readonly Erratum[] = (Object.keys(ENTRIES) as ErratumId[]).map((id) => ({
  id,
  ...ENTRIES[id],
}));
