import { csvFormat } from 'd3-dsv';
import { catmullRomD } from '../model/compare.ts';
import { measuredDifferences, measuredMultipliers } from '../model/measured.ts';
import type { Model } from '../model/model.ts';

/**
 * The columns of the tables' CSV, in order; `from_printed` is Table 1 as printed, completed to
 * every i, and the D_i computed from it; `catmull_rom` (Table 2's rows only) the D_i of the
 * uniform Catmull–Rom spline through the same knots, always written. New columns go last, so
 * older readers keep their columns.
 */
export const CSV_COLUMNS = [
  'table',
  'i',
  'exact',
  'printed',
  'paper',
  'measured',
  'from_printed',
  'catmull_rom',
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
    catmullRom: Cell = null,
  ) =>
    rows.push({
      table,
      i,
      exact: exact ?? null,
      printed: printed ?? null,
      paper: paper ?? null,
      measured: measured ?? null,
      from_printed: fromPrinted ?? null,
      catmull_rom: catmullRom ?? null,
    });
  if (model.exact) {
    const mm = measuredMultipliers(model);
    const md = measuredDifferences(model);
    // Catmull–Rom's D is a knot move's: none beside a control point's move.
    const cr = model.mode === 'control' ? null : catmullRomD(model);
    model.exact.m.forEach((v, i) => {
      const fp = model.fromPrinted?.m[i];
      row('m', i, v, model.printed?.multipliers[i], model.paper?.m[i], mm?.[i], fp);
    });
    model.exact.D.forEach((v, j) => {
      const fp = model.fromPrinted?.D[j];
      const i = j + model.first;
      row('D', i, v, model.printed?.segments[j], model.paper?.D[j], md?.[j], fp, cr?.[j]);
    });
  }
  return `${csvFormat(rows, [...CSV_COLUMNS])}\n`;
}
