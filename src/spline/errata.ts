import { SQRT3 } from './constants.ts';
import type { Curve } from './indexing.ts';
import { shiftMultipliers } from './multipliers.ts';
import { type AsPrinted, paperMultipliers } from './paper.ts';
import { linearSystem, schemeMultipliers } from './scheme.ts';

/** What an erratum's check measured: the printed and the corrected version against a reference. */
export interface ErratumCheck {
  /** What was compared, in words (and against what: the exact solve unless it says otherwise). */
  measure: string;
  /** Largest absolute deviation of the printed version from the reference. */
  printedError: number;
  /** Largest absolute deviation of the corrected version (only the paper's own approximation remains). */
  correctedError: number;
  /**
   * For a closed form: the same deviations from the paper's own elimination (scheme.ts) instead of
   * the exact solve. A faithful transcription matches the scheme to rounding, so here a misprint
   * stands clear of the approximation however small its effect.
   */
  scheme?: { printedError: number; correctedError: number };
}

/** Where a closed-form erratum is checked: the curve, the n's and k's, and the switch that puts the print back. */
export interface FormulaScope {
  /** The curve the closed form is for. */
  curve: Curve;
  /** First and last n, chosen where the print's effect exceeds the paper's approximation. */
  n: readonly [number, number];
  /** The k's checked at each n. */
  ks(n: number): number[];
  /** The `AsPrinted` switch of paperMultipliers that restores the printed form. */
  flag: keyof AsPrinted;
}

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

const S = SQRT3;
const r = S - 2; // the paper's (√3 − 2)
const q = 7 - 4 * S; // (7 − 4√3) = (√3 − 2)², the ratio of App. 2's c_i

const range = (a: number, b: number) =>
  Array.from({ length: Math.max(0, b - a + 1) }, (_, j) => a + j);

/** Largest |a − b| over two arrays of equal length. */
function deviation(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let worst = 0;
  for (let i = 0; i < a.length; i++) worst = Math.max(worst, Math.abs(a[i]! - b[i]!));
  return worst;
}

/** A closed form's check: printed and corrected against the exact solve and the scheme, over its scope. */
function formulaCheck(scope: FormulaScope, ks: string): () => ErratumCheck {
  const measure = `m_i, ${scope.curve}, n = ${scope.n[0]}…${scope.n[1]}, ${ks}`;
  return () => {
    const c = { printedError: 0, correctedError: 0 };
    const s = { printedError: 0, correctedError: 0 };
    for (let n = scope.n[0]; n <= scope.n[1]; n++) {
      for (const k of scope.ks(n)) {
        const exact = shiftMultipliers(n, k, scope.curve);
        const scheme = schemeMultipliers(n, k, scope.curve)!;
        const printed = paperMultipliers(n, k, scope.curve, { [scope.flag]: true })!;
        const corrected = paperMultipliers(n, k, scope.curve)!;
        c.printedError = Math.max(c.printedError, deviation(printed, exact));
        c.correctedError = Math.max(c.correctedError, deviation(corrected, exact));
        s.printedError = Math.max(s.printedError, deviation(printed, scheme));
        s.correctedError = Math.max(s.correctedError, deviation(corrected, scheme));
      }
    }
    return { measure, ...c, scheme: s };
  };
}

/** App. 2's c_i by its recurrence (A.2): c_1 = 3 + √3, c_i = 6 + (7 − 4√3) c_{i−1}; index 0 unused. */
function cSequence(last: number): number[] {
  const c = [Number.NaN, 3 + S];
  for (let i = 2; i <= last; i++) c.push(6 + q * c[i - 1]!);
  return c;
}

/**
 * App. 2, the line after (A.2): the unrolled recurrence, printed with the brace closed after the
 * last term, so c_1 multiplies it all. Reference: c_i as (A.1) defines it from the scheme's back
 * substitution, c_i = −ΔQ_{n−i} / ((√3 − 2)^{n−k−i+1} ΔP_k).
 */
function seriesBrace(): ErratumCheck {
  const n = 20;
  const k = 4;
  const m = schemeMultipliers(n, k, 'open')!;
  const c1 = 3 + S;
  let printedError = 0;
  let correctedError = 0;
  for (let i = 2; i <= n - k; i++) {
    const c = -m[n - i]! / r ** (n - k - i + 1);
    let sum = 0; // 1 + q + … + q^{i−2}
    for (let j = 0; j <= i - 2; j++) sum += q ** j;
    const printed = 6 * (sum + q ** (i - 1)) * c1;
    const corrected = 6 * sum + q ** (i - 1) * c1;
    printedError = Math.max(printedError, Math.abs(printed - c));
    correctedError = Math.max(correctedError, Math.abs(corrected - c));
  }
  return {
    measure: `cᵢ of (A.1) from the paper’s elimination (scheme), n = ${n}, k = ${k}, i = 2…${n - k}`,
    printedError,
    correctedError,
  };
}

/**
 * (A.1), last line: ΔQ_k = (2 − √3)c_{n−k}ΔP_k (the line above it at i = n − k), and by (A.2)
 * c_{n−k} = 6 + (7 − 4√3)c_{n−k−1}, so the brace holds c_{n−k−1}; the print has c_{n−k}. Checked
 * where n − k ≥ 2, so that c_{n−k−1} exists; the effect, (2 − √3)(7 − 4√3)(c_{n−k} − c_{n−k−1}),
 * is 3.1e-2 at k = n − 2 and shrinks by (7 − 4√3) with each further step of n − k.
 */
function a1LastLine(): ErratumCheck {
  const [n0, n1] = [6, 30];
  const c = cSequence(n1);
  let printedError = 0;
  let correctedError = 0;
  for (let n = n0; n <= n1; n++) {
    for (let k = 4; k <= n - 2; k++) {
      const mk = schemeMultipliers(n, k, 'open')![k]!;
      printedError = Math.max(printedError, Math.abs((2 - S) * (6 + q * c[n - k]!) - mk));
      correctedError = Math.max(correctedError, Math.abs((2 - S) * (6 + q * c[n - k - 1]!) - mk));
    }
  }
  return {
    measure: `m_k from the last line of (A.1) with cᵢ of (A.2), against the paper’s elimination (scheme), n = ${n0}…${n1}, k = 4…n−2`,
    printedError,
    correctedError,
  };
}

/**
 * App. 2, back substitution above row k: rows 4 … k − 1 have the pivot 2 + √3, so
 * ΔQ_4 = (√3 − 2)^{k−4} ΔQ_k in the scheme; the print has ΔQ_k on the left. Measured as the
 * residual of each equation, left side minus right, for k ≥ 5 (at k = 4 the two coincide).
 */
function q4LeftSide(): ErratumCheck {
  const [n0, n1] = [6, 30];
  let printedError = 0;
  let correctedError = 0;
  for (let n = n0; n <= n1; n++) {
    for (let k = 5; k <= n - 1; k++) {
      const m = schemeMultipliers(n, k, 'open')!;
      const right = r ** (k - 4) * m[k]!;
      printedError = Math.max(printedError, Math.abs(m[k]! - right));
      correctedError = Math.max(correctedError, Math.abs(m[4]! - right));
    }
  }
  return {
    measure: `left side (ΔQ₄ corrected, ΔQₖ printed) − (√3 − 2)^{k−4} ΔQₖ, in the paper’s elimination (scheme), n = ${n0}…${n1}, k = 5…n−1`,
    printedError,
    correctedError,
  };
}

/**
 * An index range of the print against the system it belongs to, counted: |entries − size| for
 * the printed and the corrected range, with the size of the matrix linearSystem builds.
 */
function dimensionCheck(
  measure: string,
  curve: Curve,
  ns: readonly [number, number],
  printed: (n: number) => number,
  corrected: (n: number) => number,
): () => ErratumCheck {
  return () => {
    let printedError = 0;
    let correctedError = 0;
    for (let n = ns[0]; n <= ns[1]; n++) {
      const size = linearSystem(n, curve).matrix.length;
      printedError = Math.max(printedError, Math.abs(printed(n) - size));
      correctedError = Math.max(correctedError, Math.abs(corrected(n) - size));
    }
    return { measure, printedError, correctedError };
  };
}

/** Forward elimination of e_k on matrix (1), n = 12, k = 6: the ΔP'_i of Sec. 3.1 / App. 2. */
function forwardSign(): ErratumCheck {
  const n = 12;
  const k = 6;
  let d = 5;
  let g = 0;
  let printedError = 0;
  let correctedError = 0;
  for (let i = 1; i <= n - 1; i++) {
    if (i > 1) {
      g = (i === k ? 1 : 0) - g / d;
      d = (i === n - 1 ? 5 : 4) - 1 / d;
    } else g = i === k ? 1 : 0;
    if (i >= k) {
      printedError = Math.max(printedError, Math.abs((2 - S) ** (i - k) - g));
      correctedError = Math.max(correctedError, Math.abs((S - 2) ** (i - k) - g));
    }
  }
  return {
    measure: 'ΔP′ᵢ / ΔPₖ after forward elimination, n = 12, k = 6, i = 6…11',
    printedError,
    correctedError,
  };
}

/** b_i of App. 1 against its recurrence b_i = 4 b_{i−1} − b_{i−2}, b_1 = 1, b_2 = 5, i = 1…10. */
function bSequence(): ErratumCheck {
  let printedError = 0;
  let correctedError = 0;
  let [b0, b1] = [1, 5];
  for (let i = 1; i <= 10; i++) {
    const b = i === 1 ? 1 : i === 2 ? 5 : 4 * b1 - b0;
    if (i > 2) [b0, b1] = [b1, b];
    const printed = ((1 + S) * (2 + S)) ** (i - 1) + ((1 - S) * (2 - S)) ** (i - 1) / 2;
    const corrected = ((1 + S) * (2 + S) ** (i - 1) + (1 - S) * (2 - S) ** (i - 1)) / 2;
    printedError = Math.max(printedError, Math.abs(printed - b));
    correctedError = Math.max(correctedError, Math.abs(corrected - b));
  }
  return { measure: 'bᵢ against 1, 5, 19, 71, 265, …, i = 1…10', printedError, correctedError };
}

/** Asymmetry max |m(k−i) − m(k+i)|: the closed curve (n = 11, k = 6) against an open one off-centre (n = 12, k = 4). */
function symmetry(): ErratumCheck {
  const asym = (n: number, k: number, curve: Curve) => {
    const m = shiftMultipliers(n, k, curve);
    let worst = 0;
    for (let i = 1; k - i >= 1 && k + i <= n - 1; i++)
      worst = Math.max(worst, Math.abs(m[k - i]! - m[k + i]!));
    return worst;
  };
  return {
    measure:
      'max |m(k−i) − m(k+i)|: "exactly symmetric" is closed (n = 11, k = 6) as printed for open (n = 12, k = 4)',
    printedError: asym(12, 4, 'open'),
    correctedError: asym(11, 6, 'closed'),
  };
}

function endValue(k: 1 | 2, approx: number): () => ErratumCheck {
  return () => ({
    measure: `m${k === 1 ? '₁' : '₂'} of an open curve with n = 200 against ${k === 1 ? '90/71' : '120/71'} and against √3 − (2√3 − 3)(2 − √3)${k === 1 ? '⁰' : '²'}`,
    printedError: Math.abs(approx - shiftMultipliers(200, k, 'open')[k]!),
    correctedError: Math.abs(
      S - (2 * S - 3) * (2 - S) ** (2 * (k - 1)) - shiftMultipliers(200, k, 'open')[k]!,
    ),
  });
}

// Where each closed-form erratum is checked. The rule: every n where the print's deviation from
// the paper's scheme exceeds the paper's own approximation there (the corrected form against the
// exact solve: at most 1.7e-4, 4.6e-5 for k = 3), from the smallest n the formula covers, and up
// to 30 (as before) where the effect does not fade with n (figures: tests/spline/paper.test.ts).

/** Eq. (7): 0.43 off at every n (at i = 1, k = n − 1), so from the smallest n with a k ≥ 4. */
const EQ7: FormulaScope = {
  curve: 'open',
  n: [5, 30],
  ks: (n) => range(4, n - 1),
  flag: 'eq7Exponent',
};

/** Eq. (19): it runs i = 2 … n − 4, so from n = 6; 0.077 off at every n. */
const EQ19: FormulaScope = { curve: 'open', n: [6, 30], ks: () => [1], flag: 'eq19Factor' };

/** c_4: it enters m_1 … m_3 at every n, 0.096 off at n = 5 and 0.13 from n = 6 on. */
const C4: FormulaScope = { curve: 'open', n: [5, 30], ks: () => [2], flag: 'c4Square' };

/**
 * Eq. (31): 1.8% of m_{n−2}, which shrinks as (2 − √3)^n: 8.3e-3 at n = 6 (the first n with
 * i = 2), 1.6e-4 at n = 9, then 4.3e-5 at n = 10, under the approximation's 4.6e-5.
 */
const EQ31: FormulaScope = { curve: 'open', n: [6, 9], ks: () => [3], flag: 'eq31Exponent' };

/**
 * c_5: 3.1e-2 at n = 5, 2.2e-3 at n = 6, 1.6e-4 at n = 7; at n = 8 its 1.1e-5 hides under the
 * approximation's 4.6e-5 (so the old n = 8…30 check could not see it).
 */
const C5: FormulaScope = { curve: 'open', n: [5, 7], ks: () => [3], flag: 'c5Exponent' };

/** Eqs. (37), (38): exact once corrected, a third of the value as printed, at every n from 2. */
const EQ37: FormulaScope = {
  curve: 'closed',
  n: [2, 30],
  ks: (n) => range(0, n),
  flag: 'eq37Factor',
};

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
