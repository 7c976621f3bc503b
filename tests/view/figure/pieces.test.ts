import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { moveKnot } from '../../../src/spline/index.ts';
import { dragPieces } from '../../../src/view/figure/pieces.ts';

/** The segments (4 indices) or edges (2) a piece draws: consecutive runs of its indices. */
function parts(piece: number[] | 'closed', total: number, width: number): string[] {
  const idx =
    piece === 'closed' ? Array.from({ length: total + width - 1 }, (_, i) => i % total) : piece;
  const out: string[] = [];
  for (let s = 0; s + width <= idx.length; s++) out.push(idx.slice(s, s + width).join(','));
  return out;
}

/** Every segment or edge of the whole curve, as d3's curveBasis(Closed) / curveLinear(Closed) draws it. */
function whole(total: number, closed: boolean, width: number): string[] {
  const count = closed ? total : total - width + 1;
  return Array.from({ length: Math.max(0, count) }, (_, s) =>
    Array.from({ length: width }, (_, c) => (s + c) % total).join(','),
  );
}

const SEED = Number(process.env.PROPERTY_SEED ?? 20261214);

describe(`drag pieces (fast-check, seed ${SEED})`, () => {
  it('local and rest pieces draw every segment and edge exactly once; the rest avoids the window', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 4, max: 90 }),
        fc.boolean(),
        fc.nat(),
        fc.integer({ min: 1, max: 90 }),
        (total, closed, start, length) => {
          const count = Math.min(length, total);
          const from = closed ? start % total : start % (total - count + 1);
          const p = dragPieces(total, closed ? 'closed' : 'open', from, count);
          for (const [width, local, rest] of [
            [4, p.localCurve, p.restCurve],
            [2, p.localPolygon, p.restPolygon],
          ] as const) {
            const drawn = [
              ...parts(local, total, width),
              ...rest.flatMap((r) => parts(r, total, width)),
            ];
            expect(drawn.sort()).toEqual(whole(total, closed, width).sort());
            const inWindow = (i: number) => (i - from + total) % total < count;
            for (const r of rest) expect(r.some(inWindow)).toBe(false);
          }
        },
      ),
      { seed: SEED, numRuns: 2000 },
    );
  });

  it('moveKnot changes nothing that a rest piece draws', () => {
    for (const curve of ['open', 'closed'] as const) {
      const total = 200;
      const q = Float64Array.from({ length: 2 * total }, (_, i) => Math.sin(i));
      const moved = q.slice();
      const { from, count } = moveKnot(moved, curve, 100, 3, -2);
      const p = dragPieces(total, curve, from, count);
      for (const r of [...p.restCurve, ...p.restPolygon])
        for (const i of r)
          expect([moved[2 * i], moved[2 * i + 1]]).toEqual([q[2 * i], q[2 * i + 1]]);
      expect(p.localCurve).not.toBe('closed');
    }
  });

  it('a window that touches every segment of a closed curve leaves no rest', () => {
    const p = dragPieces(8, 'closed', 3, 5);
    expect(p.localCurve).toBe('closed');
    expect(p.restCurve).toEqual([]);
    expect(p.localPolygon).not.toBe('closed');
    expect(dragPieces(8, 'closed', 0, 8).localPolygon).toBe('closed');
  });
});
