import { csvFormat } from 'd3-dsv';
import { measuredDifferences, measuredMultipliers } from '../model/measured.ts';
import type { Model } from '../model/model.ts';

/** The columns of the tables' CSV, in order. */
export const CSV_COLUMNS = ['table', 'i', 'exact', 'printed', 'paper', 'measured'] as const;

type Cell = number | null | undefined;

/**
 * Tables 1 (`m`, i = 0…n) and 2 (`D`, paper segment indices) as CSV, every row (not only the
 * window the page shows), numbers in full precision, empty where there is none.
 */
export function tablesCsv(model: Model): string {
  const rows: Record<string, string | number | null>[] = [];
  const row = (table: string, i: number, exact: Cell, printed: Cell, paper: Cell, measured: Cell) =>
    rows.push({
      table,
      i,
      exact: exact ?? null,
      printed: printed ?? null,
      paper: paper ?? null,
      measured: measured ?? null,
    });
  if (model.exact) {
    const mm = measuredMultipliers(model);
    const md = measuredDifferences(model);
    model.exact.m.forEach((v, i) => {
      row('m', i, v, model.printed?.multipliers[i], model.paper?.m[i], mm?.[i]);
    });
    model.exact.D.forEach((v, j) => {
      row('D', j + model.first, v, model.printed?.segments[j], model.paper?.D[j], md?.[j]);
    });
  }
  return `${csvFormat(rows, [...CSV_COLUMNS])}\n`;
}
