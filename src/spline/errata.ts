import { SQRT3 } from './constants.ts';
import type { Curve } from './indexing.ts';
import { shiftMultipliers } from './multipliers.ts';
import { type AsPrinted, paperMultipliers } from './paper.ts';

/** What an erratum's check measured: the printed and the corrected version against the exact solve. */
export interface ErratumCheck {
  /** What was compared, in words. */
  measure: string;
  /** Largest absolute deviation of the printed version from the exact value. */
  printedError: number;
  /** Largest absolute deviation of the corrected version (only the paper's own approximation remains). */
  correctedError: number;
}

/** One erratum of the paper: where, the printed and the corrected form (TeX), and a live check. */
export interface Erratum {
  id: string;
  /** Where in the paper, e.g. "Eq. (19)". */
  where: string;
  /** `misprint`: the print is wrong; `approximation`: a rounded value the text presents as the result. */
  kind: 'misprint' | 'approximation';
  /** The printed form, TeX. */
  printed: string;
  /** The corrected form, TeX. */
  corrected: string;
  /** One sentence on what is wrong. */
  note: string;
  /** Recomputes the evidence against the exact solve (a few ms). */
  check(): ErratumCheck;
}

const S = SQRT3;

/** Largest |paper − exact| over a grid of n (and the given k's), with some printed forms put back. */
function formulaError(curve: Curve, ks: (n: number) => number[], printed: AsPrinted): number {
  let worst = 0;
  for (let n = 8; n <= 30; n++) {
    for (const k of ks(n)) {
      const exact = shiftMultipliers(n, k, curve);
      const paper = paperMultipliers(n, k, curve, printed)!;
      for (let i = 0; i <= n; i++) worst = Math.max(worst, Math.abs(paper[i]! - exact[i]!));
    }
  }
  return worst;
}

function formulaCheck(
  measure: string,
  curve: Curve,
  ks: (n: number) => number[],
  flag: keyof AsPrinted,
): () => ErratumCheck {
  return () => ({
    measure,
    printedError: formulaError(curve, ks, { [flag]: true }),
    correctedError: formulaError(curve, ks, {}),
  });
}

const range = (a: number, b: number) =>
  Array.from({ length: Math.max(0, b - a + 1) }, (_, j) => a + j);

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

/** The errata of Yamasaki & Aizawa (1987), each with a check against the exact solve. */
export const errata: readonly Erratum[] = [
  {
    id: 'abstract-symmetry',
    where: 'Abstract, finding ii',
    kind: 'misprint',
    printed: '\\text{closed: nearly symmetric; open: symmetric}',
    corrected: '\\text{open: nearly symmetric; closed: symmetric}',
    note: '"Open" and "closed" are swapped; the body (eq. (41)) and the conclusion have it right.',
    check: symmetry,
  },
  {
    id: 'forward-elimination-sign',
    where: 'Sec. 3.1 and App. 2, forward elimination',
    kind: 'misprint',
    printed: "\\Delta P'_i = (2-\\sqrt{3})^{i-k}\\,\\Delta P_k",
    corrected: "\\Delta P'_i = (\\sqrt{3}-2)^{i-k}\\,\\Delta P_k",
    note: 'Each elimination step multiplies by −1/a′ ≈ −(2 − √3): the print drops the sign.',
    check: forwardSign,
  },
  {
    id: 'eq7-exponent',
    where: 'Eq. (7)',
    kind: 'misprint',
    printed: '\\{\\sqrt{3}+2-(\\sqrt{3}-2)^{2(n-k-i+1)}\\}',
    corrected: '\\{\\sqrt{3}+2-(\\sqrt{3}-2)^{2(i-1)}\\}',
    note: 'The exponent inside the braces is 2(i − 1), as in the appendix eq. (A.3).',
    check: formulaCheck(
      'm_i, open, n = 8…30, k = 4…n−1',
      'open',
      (n) => range(4, n - 1),
      'eq7Exponent',
    ),
  },
  {
    id: 'eq19-factor',
    where: 'Eq. (19), k = 1',
    kind: 'misprint',
    printed: '(-1/17)',
    corrected: '(-1/71)',
    note: 'The leading factor is −1/71 (b₄ = 71), not −1/17.',
    check: formulaCheck('m_i, open, n = 8…30, k = 1', 'open', () => [1], 'eq19Factor'),
  },
  {
    id: 'c4-square',
    where: 'c₄ (k = 2), after eq. (28)',
    kind: 'misprint',
    printed: 'c_4 = (5/71)^2(\\sqrt{3}-2)\\{\\cdots\\}',
    corrected: 'c_4 = (5/71^2)(\\sqrt{3}-2)\\{\\cdots\\}',
    note: 'Only 71 is squared.',
    check: formulaCheck('m_i, open, n = 8…30, k = 2', 'open', () => [2], 'c4Square'),
  },
  {
    id: 'eq31-exponent',
    where: 'Eq. (31), k = 3',
    kind: 'misprint',
    printed: '(7\\sqrt{3}-12)(\\sqrt{3}-2)^{2(i-1)}',
    corrected: '(7\\sqrt{3}-12)(\\sqrt{3}-2)^{2(i-2)}',
    note: 'Found by checking the print against the exact solve: the exponent is 2(i − 2), as in its twins (19) and (25); as printed, m at i = n − 2 is 1.8% off.',
    check: formulaCheck('m_i, open, n = 8…30, k = 3', 'open', () => [3], 'eq31Exponent'),
  },
  {
    id: 'eq37-38-factor',
    where: 'Eqs. (37), (38), closed curve',
    kind: 'misprint',
    printed: '\\Delta Q_{k-i} = [(-1)^i\\{R_{n-i+1}-(-1)^nR_i\\}/c_6]\\,\\Delta P_k',
    corrected: '\\Delta Q_{k-i} = [3(-1)^i\\{R_{n-i+1}-(-1)^nR_i\\}/c_6]\\,\\Delta P_k',
    note: 'Both lack the factor 3 that eq. (39) has; with it they equal the exact solve.',
    check: formulaCheck(
      'm_i, closed, n = 8…30, every k',
      'closed',
      (n) => range(0, n),
      'eq37Factor',
    ),
  },
  {
    id: 'appendix1-braces',
    where: 'App. 1, closed form of b_i',
    kind: 'misprint',
    printed:
      'b_i = \\{(1+\\sqrt{3})(2+\\sqrt{3})\\}^{i-1} + \\{(1-\\sqrt{3})(2-\\sqrt{3})\\}^{i-1}/2',
    corrected: 'b_i = \\{(1+\\sqrt{3})(2+\\sqrt{3})^{i-1} + (1-\\sqrt{3})(2-\\sqrt{3})^{i-1}\\}/2',
    note: 'The braces are misplaced; the body’s form below eq. (4) is right.',
    check: bSequence,
  },
  {
    id: 'k1-limit',
    where: 'Sec. 3.1 2), k = 1',
    kind: 'approximation',
    printed: '\\Delta Q_1 \\approx (90/71)\\,\\Delta P_1',
    corrected: '\\Delta Q_1 \\to (3-\\sqrt{3})\\,\\Delta P_1 = 1.267949\\ldots\\,\\Delta P_1',
    note: '90/71 drops c₃; for large n the exact value is 3 − √3.',
    check: endValue(1, 90 / 71),
  },
  {
    id: 'k2-limit',
    where: 'Sec. 3.1 3), k = 2',
    kind: 'approximation',
    printed: '\\Delta Q_2 \\approx (120/71)\\,\\Delta P_2',
    corrected: '\\Delta Q_2 \\to 1.698730\\ldots\\,\\Delta P_2',
    note: '120/71 drops c₄; for large n the exact value is √3 − (2√3 − 3)(2 − √3)².',
    check: endValue(2, 120 / 71),
  },
];
