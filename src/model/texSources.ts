import { ERRATA_JA } from '../i18n/ja.ts';
import { errata } from '../spline/index.ts';
import { FORMULAS } from './formulas.ts';

// For the build only (scripts/vite-katex.ts renders each of these): kept apart from formulas.ts,
// which the findings part ships, so the Japanese errata texts do not ship with it.

/**
 * Every TeX string the build renders: the page formulas, each erratum's printed and corrected
 * form, and the Japanese forms of the errata whose TeX is prose (`\text{…}`).
 */
export const TEX_SOURCES: readonly string[] = [
  ...new Set([
    ...Object.values(FORMULAS),
    ...errata.flatMap((erratum) => [erratum.printed, erratum.corrected]),
    ...Object.values(ERRATA_JA).flatMap((t) => [t.printed ?? [], t.corrected ?? []].flat()),
  ]),
];
