import { csvFormatRows } from 'd3-dsv';
import type { Degree, Seam, Spacing } from '../spline/degrees.ts';
import {
  type Curve,
  type End,
  firstIndex,
  paperMultipliers,
  paperSegmentDifferences,
  printedTable,
  segmentDifferences,
  shiftMultipliers,
} from '../spline/index.ts';

/** One row of Table 1 or 2: paper index, exact value, the paper's corrected formula (null if none). */
export interface TableRow {
  i: number;
  exact: number;
  paper: number | null;
}

/**
 * The data of Tables 1 and 2 for any n and k (the CLI's JSON contract). With an end other than
 * the paper's, or a degree other than 3, or a spacing other than uniform, `paper` is null on
 * every row: the paper has formulas for its own curve only.
 */
export interface TableData {
  curve: Curve;
  end: End;
  /** The B-spline's degree: 3 is the paper's. */
  degree: Degree;
  /** The knots' parameters: uniform is the paper's. */
  spacing: Spacing;
  /** A closed curve of even degree: where its knots go (mid-points, or scipy's). */
  seam?: Seam;
  n: number;
  k: number;
  multipliers: TableRow[];
  segments: TableRow[];
}

/** Computes Tables 1 and 2 for a move of knot k; throws SplineError on bad arguments. */
export function tableData(curve: Curve, n: number, k: number, end: End = 'paper'): TableData {
  const m = shiftMultipliers(n, k, curve, undefined, end);
  const d = segmentDifferences(n, k, curve, undefined, end);
  const paper = end === 'paper';
  const pm = paper ? paperMultipliers(n, k, curve) : null;
  const pd = paper ? paperSegmentDifferences(n, k, curve) : null;
  const first = firstIndex(curve);
  return {
    curve,
    end,
    degree: 3,
    spacing: 'uniform',
    n,
    k,
    multipliers: Array.from(m, (exact, i) => ({ i, exact, paper: pm ? pm[i]! : null })),
    segments: Array.from(d, (exact, j) => ({ i: j + first, exact, paper: pd ? pd[j]! : null })),
  };
}

export type Format = 'json' | 'csv' | 'md';

const fixed = (v: number | null | undefined, digits = 6) =>
  v === null || v === undefined ? '—' : v.toFixed(digits);

/** Renders the tables as JSON (full precision), CSV (full precision) or Markdown (6 decimals, plus the print). */
export function formatTable(t: TableData, format: Format): string {
  if (format === 'json') return `${JSON.stringify(t, null, 2)}\n`;
  const own = t.degree === 3 && t.spacing === 'uniform';
  const printed = t.end === 'paper' && own ? printedTable(t.n, t.k, t.curve) : null;
  const first = firstIndex(t.curve);
  if (format === 'csv') {
    const rows: (string | number)[][] = [['table', 'i', 'exact', 'paper', 'printed']];
    const cell = (v: number | null | undefined) => (v === null || v === undefined ? '' : v);
    for (const r of t.multipliers)
      rows.push(['m', r.i, r.exact, cell(r.paper), cell(printed?.multipliers[r.i])]);
    for (const r of t.segments)
      rows.push(['D', r.i, r.exact, cell(r.paper), cell(printed?.segments[r.i - first])]);
    return `${csvFormatRows(rows.map((r) => r.map(String)))}\n`;
  }
  const beyond = [
    ...(t.degree === 3 ? [] : [`degree ${t.degree}`]),
    ...(t.spacing === 'uniform' ? [] : [`${t.spacing} spacing`]),
    ...(t.seam === undefined ? [] : [`${t.seam} knots`]),
    ...(t.end === 'paper' || t.curve === 'closed' ? [] : [`${t.end} ends`]),
  ];
  const ends = beyond.length ? `, ${beyond.join(', ')} (the paper's columns do not apply)` : '';
  const head = `${t.curve} curve${ends}, n = ${t.n}, k = ${t.k}`;
  const lines = [
    `Table 1 — multipliers m_i (ΔQ_i = m_i ΔP_k), ${head}`,
    '',
    '| i | exact | paper (formula) | printed |',
    '|---:|---:|---:|---:|',
    ...t.multipliers.map(
      (r) =>
        `| ${r.i} | ${fixed(r.exact)} | ${fixed(r.paper)} | ${fixed(printed?.multipliers[r.i], 4)} |`,
    ),
    '',
    `Table 2 — segment differences D_i = max |P'_i(t) − P_i(t)| / |ΔP_k|, ${head}`,
    '',
    '| i | exact | paper (formula) | printed |',
    '|---:|---:|---:|---:|',
    ...t.segments.map(
      (r) =>
        `| ${r.i} | ${fixed(r.exact)} | ${fixed(r.paper)} | ${fixed(printed?.segments[r.i - first], 4)} |`,
    ),
    '',
  ];
  return lines.join('\n');
}
