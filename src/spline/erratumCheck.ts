// The contract between the errata (errata.ts, what the paper got wrong) and their live checks
// (errataChecks.ts, how each is measured): both import it, neither imports the other for it.
import type { Curve } from './indexing.ts';
import type { AsPrinted } from './paper.ts';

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
