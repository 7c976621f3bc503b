import { csvFormat } from 'd3-dsv';
import { measuredDifferences, measuredMultipliers } from '../model/measured.ts';
import type { Model } from '../model/model.ts';

/**
 * The columns of the tables' CSV, in order; `from_printed` (last, so older readers keep their
 * columns) is Table 1 as printed, completed to every i, and the D_i computed from it.
 */
export const CSV_COLUMNS = [
  'table',
  'i',
  'exact',
  'printed',
  'paper',
  'measured',
  'from_printed',
] as const;

type Cell = number | null | undefined;

/**
 * Tables 1 (`m`, i = 0…n) and 2 (`D`, paper segment indices) as CSV, every row (not only the
 * window the page shows), numbers in full precision, empty where there is none.
 */
export function tablesCsv(model: Model): string {
  const rows: Record<string, string | number | null>[] = [];
  const row = (
    table: string,
    i: number,
    exact: Cell,
    printed: Cell,
    paper: Cell,
    measured: Cell,
    fromPrinted: Cell,
  ) =>
    rows.push({
      table,
      i,
      exact: exact ?? null,
      printed: printed ?? null,
      paper: paper ?? null,
      measured: measured ?? null,
      from_printed: fromPrinted ?? null,
    });
  if (model.exact) {
    const mm = measuredMultipliers(model);
    const md = measuredDifferences(model);
    model.exact.m.forEach((v, i) => {
      const fp = model.fromPrinted?.m[i];
      row('m', i, v, model.printed?.multipliers[i], model.paper?.m[i], mm?.[i], fp);
    });
    model.exact.D.forEach((v, j) => {
      const fp = model.fromPrinted?.D[j];
      row('D', j + model.first, v, model.printed?.segments[j], model.paper?.D[j], md?.[j], fp);
    });
  }
  return `${csvFormat(rows, [...CSV_COLUMNS])}\n`;
}
