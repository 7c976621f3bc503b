import { curveBasisClosed, curveBasisOpen, curveLinear, curveLinearClosed, line } from 'd3-shape';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { PathWriter } from '../../../src/view/figure/pathWriter.ts';

const shapes = { curveBasisOpen, curveBasisClosed, curveLinear, curveLinearClosed };

/** d3-shape's own path data (its default 3 digits) and PathWriter's, for the same points. */
function both(points: [number, number][], shape: keyof typeof shapes): [string, string] {
  const l = line<[number, number]>().curve(shapes[shape]);
  const d3 = l(points) ?? '';
  const writer = new PathWriter(8); // small, so the buffer grows on the way
  l.context(writer.context())(points);
  return [writer.toString(), d3];
}

describe('PathWriter', () => {
  it('writes exactly what d3-shape writes, for any points and curve', () => {
    const coordinate = fc.oneof(
      fc.double({ min: -5000, max: 5000, noNaN: true }),
      fc.integer({ min: -3000, max: 3000 }).map((v) => v / 1000), // exact thousandths, ties
      fc.integer({ min: -3000, max: 3000 }).map((v) => v / 1000 + 0.0005),
      fc.constantFrom(0, -0, 1e-9, -1e-9, 0.0005, -0.0005, 1e14, -1e14, 1e300, -1e300),
    );
    fc.assert(
      fc.property(
        fc.array(fc.tuple(coordinate, coordinate), { minLength: 0, maxLength: 40 }),
        fc.constantFrom(...(Object.keys(shapes) as (keyof typeof shapes)[])),
        (points, shape) => {
          const [ours, d3] = both(points, shape);
          expect(ours).toBe(d3);
        },
      ),
      { numRuns: 2000 },
    );
  });

  it('writes a 100,000-point curve as d3 does', () => {
    const points = Array.from(
      { length: 100_000 },
      (_, i) => [30 + i * 0.0093, 200 + Math.sin(i / 50) * 150.123456] as [number, number],
    );
    const [ours, d3] = both(points, 'curveBasisOpen');
    expect(ours.length).toBeGreaterThan(3e6);
    expect(ours).toBe(d3);
  });

  it('writes Z only after a point, as d3-path does', () => {
    const w = new PathWriter();
    w.closePath();
    expect(w.toString()).toBe('');
    w.moveTo(1, 2);
    w.closePath();
    w.closePath();
    expect(w.toString()).toBe('M1,2ZZ');
  });
});
