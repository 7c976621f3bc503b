import { R as r, SQRT3 as S } from './constants.ts';
import { differencesFromMultipliers } from './differences.ts';
import { assertCurve, assertK, assertN, type Curve } from './indexing.ts';

/**
 * The paper's own closed forms for the multipliers, errata corrected (see errata.ts), so that the
 * page can set "what the paper's formula gives" beside the exact solve. For an open curve they are
 * approximations: the paper treats the eliminated diagonal as 2 + √3 from row 4 on (eq. (6)), which
 * leaves them within 1.8e-4 of the exact values for every n ≥ 5. Corrected, each equals the
 * paper's own elimination (scheme.ts) to rounding; for a closed curve they are exact.
 */

/** Switches that put a printed (uncorrected) formula back, for the errata checks. */
export interface AsPrinted {
  /** Eq. (7): exponent `2(n−k−i+1)` inside the braces instead of `2(i−1)`. */
  eq7Exponent?: boolean;
  /** Eq. (19): leading factor `−1/17` instead of `−1/71`. */
  eq19Factor?: boolean;
  /** c_4 (k = 2): `(5/71)²` instead of `5/71²`. */
  c4Square?: boolean;
  /** Eq. (31) (k = 3): exponent `2(i−1)` inside the braces instead of `2(i−2)`. */
  eq31Exponent?: boolean;
  /** c_5 (k = 3), after eq. (34): exponent `2(n−5)` instead of `2(n−6)`. */
  c5Exponent?: boolean;
  /** Eqs. (37), (38): without the factor 3. */
  eq37Factor?: boolean;
}

/** `(√3 − 2)^e` for any integer e (negative exponents appear for small n). */
const p = (e: number) => r ** e;

/**
 * The paper's multipliers `m_i`, `i = 0 … n`, from its corrected closed forms: open curve eqs.
 * (7)–(14) for `k ≥ 4`, (18)–(22) for `k = 1`, (24)–(28) for `k = 2`, (30)–(34) for `k = 3`;
 * closed curve eqs. (37)–(40). Null where the paper gives no formula: an open curve with n < 5,
 * where its index ranges (1…3, 4…n−2, n−1) overlap.
 */
export function paperMultipliers(
  n: number,
  k: number,
  curve: Curve,
  printed: AsPrinted = {},
): Float64Array | null {
  assertCurve(curve);
  assertN(n, curve);
  assertK(k, n, curve);
  if (curve === 'closed') return closedForms(n, k, printed);
  if (n < 5) return null;
  const m = new Float64Array(n + 1);
  if (k >= 4) generalOpen(m, n, k, printed);
  else startOpen(m, n, k, printed);
  m[0] = m[1]!; // end conditions Q_0 = Q_1, Q_n = Q_{n−1}
  m[n] = m[n - 1]!;
  return m;
}

/** Eqs. (7)–(12) for `k ≥ 4` (and k up to n − 1). */
function generalOpen(m: Float64Array, n: number, k: number, printed: AsPrinted): void {
  // Eq. (7), i = 1 … n−k gives Q_{n−i} = Q_{n−1} … Q_k. Erratum: exponent 2(i−1), as in (A.3).
  for (let i = 1; i <= n - k; i++) {
    const e = printed.eq7Exponent ? 2 * (n - k - i + 1) : 2 * (i - 1);
    m[n - i] = -S * p(n - k - i + 1) * (S + 2 - p(e));
  }
  const c1 = S + 2 - p(2 * (n - k - 1)); // eq. (12)
  const c2 = p(k - 3) / 71;
  for (let i = 1; i <= k - 4; i++) m[k - i] = -S * p(i + 1) * c1; // eq. (8)
  m[3] = 19 * S * c1 * c2; // eq. (9)
  m[2] = -5 * S * c1 * c2; // eq. (10)
  m[1] = S * c1 * c2; // eq. (11)
}

/** Eqs. (18)–(22) (k = 1), (24)–(28) (k = 2), (30)–(34) (k = 3). */
function startOpen(m: Float64Array, n: number, k: number, printed: AsPrinted): void {
  const tail = k === 1 ? -1 / 71 : k === 2 ? 5 / 71 : -19 / 71; // eqs. (18), (24), (30)
  m[n - 1] = tail * (3 - S) * p(n - 5);
  for (let i = 2; i <= n - 4; i++) {
    if (k === 1) {
      // Eq. (19). Erratum: the leading factor is −1/71, not −1/17.
      const lead = printed.eq19Factor ? -1 / 17 : -1 / 71;
      m[n - i] = lead * p(n - i - 3) * (-3 - 2 * S + (7 * S - 12) * p(2 * (i - 2)));
    } else if (k === 2) {
      m[n - i] = (-5 / 71) * p(n - i - 3) * (3 + 2 * S + (12 - 7 * S) * p(2 * (i - 2))); // eq. (25)
    } else {
      // Eq. (31). Erratum (ours): exponent 2(i−2), as in its twins (19) and (25), not 2(i−1).
      const e = printed.eq31Exponent ? 2 * (i - 1) : 2 * (i - 2);
      m[n - i] = (-19 / 71) * p(n - i - 3) * (-3 - 2 * S + (7 * S - 12) * p(e));
    }
  }
  if (k === 1) {
    const c3 = (1 / 71) ** 2 * (S + (45 - 26 * S) * p(2 * (n - 6)));
    m[3] = 6 / 71 + 19 * c3; // eq. (20)
    m[2] = -(24 / 71 + 5 * c3); // eq. (21)
    m[1] = 90 / 71 + c3; // eq. (22)
  } else if (k === 2) {
    // Erratum: c_4 = (5/71²)(√3 − 2){…}, not (5/71)²(√3 − 2){…}.
    const lead = printed.c4Square ? (5 / 71) ** 2 : 5 / 71 ** 2;
    const c4 = lead * r * (3 + 2 * S + (12 - 7 * S) * p(2 * (n - 6)));
    m[3] = -(30 / 71 - 19 * c4); // eq. (26)
    m[2] = 5 * (24 / 71 - c4); // eq. (27)
    m[1] = -(24 / 71 - c4); // eq. (28)
  } else {
    // c_5 = (6 − ΔQ_4)/71, ΔQ_4 from eq. (31) at i = n − 4. Erratum (ours): so its exponent is
    // 2(n−6), as in c_3 and c_4, not the printed 2(n−5) (which follows from the printed (31)).
    const e = printed.c5Exponent ? 2 * (n - 5) : 2 * (n - 6);
    const c5 = (1 / 71) * (6 + (19 / 71) * (S + (45 - 26 * S) * p(e)));
    m[3] = 19 * c5; // eq. (32)
    m[2] = -5 * c5; // eq. (33)
    m[1] = c5; // eq. (34)
  }
}

/**
 * Eqs. (37)–(40), closed curve. Erratum: (37) and (38) lack a factor 3 ((39) has it). The
 * `R_i = (√3/6){(2+√3)^i − (2−√3)^i}` overflow for n past ~540, so every R and c_6 is evaluated
 * divided by `(2+√3)^{n+1}` — the same quotients, computed without overflow.
 */
function closedForms(n: number, k: number, printed: AsPrinted): Float64Array {
  const g = 2 + S;
  const h = 2 - S;
  const Rs = (i: number) => (S / 6) * (g ** (i - n - 1) - h ** i * g ** (-n - 1)); // R_i / (2+√3)^{n+1}
  const sign = (e: number) => (e % 2 === 0 ? 1 : -1);
  const c6 = 2 * Rs(n + 1) - Rs(n) + sign(n) * g ** (-n - 1); // eq. (40), scaled alike
  const f = printed.eq37Factor ? 1 : 3;
  const m = new Float64Array(n + 1);
  m[k] = (3 * Rs(n + 1)) / c6; // eq. (39)
  for (let i = 1; i <= k; i++) m[k - i] = (f * sign(i) * (Rs(n - i + 1) - sign(n) * Rs(i))) / c6; // eq. (37)
  for (let i = 1; i <= n - k; i++) {
    m[k + i] = (f * sign(n - i + 1) * (Rs(i) - sign(n) * Rs(n - i + 1))) / c6; // eq. (38)
  }
  return m;
}

/** D_i from the paper's (corrected) multipliers, indexed like `segmentDifferences`; null where those are. */
export function paperSegmentDifferences(n: number, k: number, curve: Curve): Float64Array | null {
  const m = paperMultipliers(n, k, curve);
  return m && differencesFromMultipliers(m, curve);
}
