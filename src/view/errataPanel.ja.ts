import type { Erratum } from '../spline/index.ts';
import type { STRINGS } from './errataPanel.ts';

/** One erratum's texts in Japanese; `printed` / `corrected` replace a TeX form that is prose. */
export interface ErratumTextJa {
  where: string;
  note: string;
  measure: string;
  printed?: string;
  corrected?: string;
}

/**
 * The errata's texts in Japanese, by erratum id (src/spline keeps its English ones). Every id of
 * `errata` needs an entry (tests/app/i18n.test.ts); TeX here is rendered through TEX_SOURCES.
 */
export const ERRATA_JA: Readonly<Record<string, ErratumTextJa>> = {
  'abstract-symmetry': {
    where: '概要、結論 ii)',
    note: '「開曲線」と「閉曲線」が入れ替わっています。本文（式(41)）とあとがきは正しく書かれています。',
    measure:
      '「対称」なのは閉曲線（n = 11, k = 6）か、印刷どおり開曲線（n = 12, k = 4）かを max |m(k−i) − m(k+i)| で比較',
    printed: '\\text{閉曲線：ほぼ対称，開曲線：対称}',
    corrected: '\\text{開曲線：ほぼ対称，閉曲線：対称}',
  },
  'forward-elimination-sign': {
    where: '3.1節と付録2、前進消去',
    note: '前進消去の各段で −1/a′ ≈ −(2 − √3) が掛かりますが、印刷では符号が落ちています。',
    measure: '前進消去後の ΔP′ᵢ / ΔPₖ（n = 12, k = 6, i = 6…11）',
  },
  'eq7-exponent': {
    where: '式(7)',
    note: '中括弧の中の指数は、付録の式(A.3)と同じく 2(i − 1) です。',
    measure: 'm_i（開曲線、n = 8…30, k = 4…n−1）',
  },
  'eq19-factor': {
    where: '式(19)、k = 1',
    note: '先頭の係数は −1/17 ではなく −1/71（b₄ = 71）です。',
    measure: 'm_i（開曲線、n = 8…30, k = 1）',
  },
  'c4-square': {
    where: 'c₄（k = 2）、式(28)の後',
    note: '2乗されるのは 71 だけです。',
    measure: 'm_i（開曲線、n = 8…30, k = 2）',
  },
  'eq31-exponent': {
    where: '式(31)、k = 3',
    note: '印刷された式を厳密解と照合して見つかったものです。指数は、対になる式(19)、(25)と同じく 2(i − 2) です。印刷どおりでは i = n − 2 の m が 1.8% ずれます。',
    measure: 'm_i（開曲線、n = 8…30, k = 3）',
  },
  'eq37-38-factor': {
    where: '式(37)、(38)、閉曲線',
    note: 'どちらも式(39)にある係数 3 が抜けています。これを補うと厳密解と一致します。',
    measure: 'm_i（閉曲線、n = 8…30、すべての k）',
  },
  'appendix1-braces': {
    where: '付録1、b_i の一般項',
    note: '括弧の位置が誤っています。本文の式(4)の下にある形が正しい形です。',
    measure: 'bᵢ と 1, 5, 19, 71, 265, … の比較（i = 1…10）',
  },
  'k1-limit': {
    where: '3.1節 2)、k = 1',
    note: '90/71 は c₃ を省いた値です。n が大きいときの厳密値は 3 − √3 です。',
    measure: 'n = 200 の開曲線の m₁ と、90/71 および √3 − (2√3 − 3)(2 − √3)⁰ との比較',
  },
  'k2-limit': {
    where: '3.1節 3)、k = 2',
    note: '120/71 は c₄ を省いた値です。n が大きいときの厳密値は √3 − (2√3 − 3)(2 − √3)² です。',
    measure: 'n = 200 の開曲線の m₂ と、120/71 および √3 − (2√3 − 3)(2 − √3)² との比較',
  },
};

// An erratum added to the library before its translation is shown in English rather than not at all.
const ja = (e: Erratum): Partial<ErratumTextJa> => ERRATA_JA[e.id] ?? {};

/** The errata panel's words in Japanese: the twin of `STRINGS` in errataPanel.ts. */
export const STRINGS_JA: typeof STRINGS = {
  heading: '正誤表：印刷された式を一つずつ厳密解と照合',
  intro: '各検算では、印刷された式と訂正した式を、連立一次方程式の厳密解と比べて計算し直します。',
  printed: '印刷',
  corrected: '訂正',
  kind: { misprint: '誤植', approximation: '近似' },
  pending: '厳密解と照合しています…',
  result: '印刷の誤差 {printed}、訂正後の誤差 {corrected}',
  approximate: '（論文自身の近似による誤差）',
  exact: '（丸め誤差の範囲で厳密）',
  failed: '検算に失敗しました：{message}',
  checkLine: (measure, result) => `${measure}：${result}`,
  where: (e) => ja(e).where ?? e.where,
  note: (e) => ja(e).note ?? e.note,
  measure: (e, measure) => ja(e).measure ?? measure,
  printedTex: (e) => ja(e).printed ?? e.printed,
  correctedTex: (e) => ja(e).corrected ?? e.corrected,
};
