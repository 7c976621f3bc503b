/**
 * knotshift/spline/paper — what the paper printed, as data: Tables 1 and 2 as printed and the
 * errata, each with a check against the exact solve, and the paper's own approximate elimination
 * that its closed forms transcribe (the package's `./spline/paper` entry).
 */
export { type Erratum, type ErratumId, errata } from './errata.ts';
export type { ErratumCheck, FormulaScope } from './erratumCheck.ts';
export {
  differencesFromPrinted,
  PRINTED_EXAMPLES,
  type PrintedTable,
  type Provenance,
  printedMultipliers,
  printedTable,
  type Reproduced,
  reproduces,
  round4,
  table2Provenance,
} from './printed.ts';
export { type LinearSystem, linearSystem, schemeMultipliers } from './scheme.ts';
