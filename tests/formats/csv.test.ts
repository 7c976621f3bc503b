import { csvParse } from 'd3-dsv';
import { describe, expect, it } from 'vitest';
import { CSV_COLUMNS, tablesCsv } from '../../src/formats/csv.ts';
import { measuredDifferences, measuredMultipliers } from '../../src/model/measured.ts';
import { buildModel } from '../../src/model/model.ts';
import { presetState } from '../../src/model/presets.ts';
import {
  catmullRomDifferences,
  segmentDifferences,
  shiftMultipliers,
} from '../../src/spline/index.ts';
import { expectClose } from '../helpers.ts';
import { exact, printed } from '../spline/tables.ts';

const cell = (v: string) => (v === '' ? null : Number(v));

describe('tablesCsv', () => {
  for (const [id, curve, n, first] of [
    ['fig2', 'open', 12, 1],
    ['fig3', 'closed', 11, 0],
  ] as const) {
    it(`${id}: parses back to the model's numbers, to full precision`, () => {
      const model = buildModel(presetState(id)!);
      const rows = csvParse(tablesCsv(model));
      expect(rows.columns).toEqual([...CSV_COLUMNS]);
      const m = rows.filter((r) => r.table === 'm');
      const D = rows.filter((r) => r.table === 'D');
      expect(m.map((r) => Number(r.i))).toEqual(Array.from({ length: n + 1 }, (_, i) => i));
      expect(D.map((r) => Number(r.i))).toEqual(Array.from(model.exact!.D, (_, j) => j + first));
      const mm = measuredMultipliers(model)!;
      const md = measuredDifferences(model)!;
      m.forEach((r, i) => {
        expect(Number(r.exact)).toBe(model.exact!.m[i]); // bit for bit, not to 6 decimals
        expect(cell(r.paper!)).toBe(model.paper!.m[i]);
        expect(cell(r.printed!)).toBe(model.printed!.multipliers[i] ?? null);
        expect(Number(r.measured)).toBe(mm[i]);
        expect(Number(r.from_printed)).toBe(model.fromPrinted!.m[i]);
      });
      D.forEach((r, j) => {
        expect(Number(r.exact)).toBe(model.exact!.D[j]);
        expect(cell(r.paper!)).toBe(model.paper!.D[j]);
        expect(cell(r.printed!)).toBe(model.printed!.segments[j] ?? null);
        expect(Number(r.measured)).toBe(md[j]);
        expect(Number(r.from_printed)).toBe(model.fromPrinted!.D[j]);
      });
      // from_printed is Table 1 itself where printed, and rounds to every printed D of Table 2.
      const t2 = curve === 'open' ? printed.t2a : printed.t2b;
      expect(
        D.slice(0, t2.length).map((r) => Math.round(Number(r.from_printed) * 1e4) / 1e4),
      ).toEqual(t2);
      for (const r of m) if (r.printed !== '') expect(r.from_printed).toBe(r.printed);
      // Oracles beyond the model: the spline module and the paper's own tables.
      expectClose(
        m.map((r) => Number(r.exact)),
        shiftMultipliers(n, 6, curve),
        0,
      );
      expectClose(
        D.map((r) => Number(r.exact)),
        segmentDifferences(n, 6, curve),
        1e-15,
      );
      expectClose(
        m.map((r) => Number(r.exact)),
        curve === 'open' ? exact.mOpen : exact.mClosed,
        1e-6,
      );
      const t1 = curve === 'open' ? printed.t1a : printed.t1b;
      expect(m.slice(first, first + t1.length).map((r) => Number(r.printed))).toEqual(t1);
    });
  }

  it('leaves printed empty beyond the paper’s examples, and writes a bare header with no move', () => {
    const other = csvParse(tablesCsv(buildModel(presetState('zigzag')!)));
    expect(other.length).toBeGreaterThan(5);
    expect(other.every((r) => r.printed === '')).toBe(true);
    const still = buildModel({ ...presetState('fig2')!, k: null, d: [0, 0] });
    expect(other.every((r) => r.from_printed === '')).toBe(true);
    expect(tablesCsv(still)).toBe(
      'table,i,exact,printed,paper,measured,from_printed,catmull_rom\n',
    );
  });

  it('always appends catmull_rom: the Catmull–Rom D_i on Table 2’s rows (1, 1, 2/27, 2/27 around k), empty on Table 1’s', () => {
    for (const id of ['fig2', 'fig3', 'zigzag']) {
      const model = buildModel(presetState(id)!);
      const rows = csvParse(tablesCsv(model));
      expect(rows.columns.slice(0, 7)).toEqual([
        'table',
        'i',
        'exact',
        'printed',
        'paper',
        'measured',
        'from_printed',
      ]);
      expect(rows.columns.at(-1)).toBe('catmull_rom');
      expect(rows.filter((r) => r.table === 'm').every((r) => r.catmull_rom === '')).toBe(true);
      const D = rows.filter((r) => r.table === 'D');
      const oracle = catmullRomDifferences(model.knotsBefore.length / 2, model.k!, model.curve);
      expect(D.map((r) => Number(r.catmull_rom))).toEqual([...oracle]);
      const k = model.k!;
      const at = (i: number) => Number(D.find((r) => Number(r.i) === i)!.catmull_rom);
      if (id !== 'zigzag') {
        expect([at(k - 1), at(k)]).toEqual([1, 1]);
        expect(at(k - 2)).toBeCloseTo(2 / 27, 15);
        expect(at(k + 1)).toBeCloseTo(2 / 27, 15);
      }
      expect(D.filter((r) => Number(r.catmull_rom) !== 0).length).toBeLessThanOrEqual(4);
    }
  });
});

describe('tablesCsv in control mode', () => {
  it('leaves catmull_rom empty: Catmull–Rom’s D is a knot move’s, not a control point’s', () => {
    const rows = csvParse(
      tablesCsv(buildModel({ ...presetState('fig2')!, mode: 'control', k: 4, d: [0, 8] })),
    );
    expect(rows.filter((r) => r.table === 'D').every((r) => r.catmull_rom === '')).toBe(true);
    expect(rows.filter((r) => r.table === 'D').some((r) => r.exact !== '0')).toBe(true);
  });
});
