// The live checks behind each erratum (errata.ts lists the errata themselves): every check
// recomputes the printed and the corrected form against the exact solve or the paper's own scheme.
import { R as r, SQRT3 as S } from './constants.ts';
import type { ErratumCheck, FormulaScope } from './erratumCheck.ts';
import type { Curve } from './indexing.ts';
import { shiftMultipliers } from './multipliers.ts';
import { paperMultipliers } from './paper.ts';
import { linearSystem, schemeMultipliers } from './scheme.ts';

const q = 7 - 4 * S; // (7 − 4√3) = (√3 − 2)², the ratio of App. 2's c_i

export const range = (a: number, b: number) =>
  Array.from({ length: Math.max(0, b - a + 1) }, (_, j) => a + j);

/** Largest |a − b| over two arrays of equal length. */
function deviation(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let worst = 0;
  for (let i = 0; i < a.length; i++) worst = Math.max(worst, Math.abs(a[i]! - b[i]!));
  return worst;
}

/** A closed form's check: printed and corrected against the exact solve and the scheme, over its scope. */
export function formulaCheck(scope: FormulaScope, ks: string): () => ErratumCheck {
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
export function seriesBrace(): ErratumCheck {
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
export function a1LastLine(): ErratumCheck {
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
export function q4LeftSide(): ErratumCheck {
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
export function dimensionCheck(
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
export function forwardSign(): ErratumCheck {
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
export function bSequence(): ErratumCheck {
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
export function symmetry(): ErratumCheck {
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

export function endValue(k: 1 | 2, approx: number): () => ErratumCheck {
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
export const EQ7: FormulaScope = {
  curve: 'open',
  n: [5, 30],
  ks: (n) => range(4, n - 1),
  flag: 'eq7Exponent',
};

/** Eq. (19): it runs i = 2 … n − 4, so from n = 6; 0.077 off at every n. */
export const EQ19: FormulaScope = { curve: 'open', n: [6, 30], ks: () => [1], flag: 'eq19Factor' };

/** c_4: it enters m_1 … m_3 at every n, 0.096 off at n = 5 and 0.13 from n = 6 on. */
export const C4: FormulaScope = { curve: 'open', n: [5, 30], ks: () => [2], flag: 'c4Square' };

/**
 * Eq. (31): 1.8% of m_{n−2}, which shrinks as (2 − √3)^n: 8.3e-3 at n = 6 (the first n with
 * i = 2), 1.6e-4 at n = 9, then 4.3e-5 at n = 10, under the approximation's 4.6e-5.
 */
export const EQ31: FormulaScope = { curve: 'open', n: [6, 9], ks: () => [3], flag: 'eq31Exponent' };

/**
 * c_5: 3.1e-2 at n = 5, 2.2e-3 at n = 6, 1.6e-4 at n = 7; at n = 8 its 1.1e-5 hides under the
 * approximation's 4.6e-5 (so the old n = 8…30 check could not see it).
 */
export const C5: FormulaScope = { curve: 'open', n: [5, 7], ks: () => [3], flag: 'c5Exponent' };

/** Eqs. (37), (38): exact once corrected, a third of the value as printed, at every n from 2. */
export const EQ37: FormulaScope = {
  curve: 'closed',
  n: [2, 30],
  ks: (n) => range(0, n),
  flag: 'eq37Factor',
};
