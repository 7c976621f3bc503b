import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  type Curve,
  controlFromKnots,
  type End,
  knotsFromControl,
  minKnots,
  moveKnot,
  shiftMultipliers,
} from '../../src/spline/index.ts';
import { expectClose, maxAbs } from '../helpers.ts';

const SEED = 20261214;
const runs = { seed: SEED, numRuns: 150 };
const coord = fc.double({ min: -1000, max: 1000, noNaN: true, noDefaultInfinity: true });
const curveArb = fc.constantFrom<Curve>('open', 'closed');
const knotsArb = (curve: Curve, max = 60) =>
  fc
    .integer({ min: minKnots(curve), max })
    .chain((count) => fc.array(coord, { minLength: 2 * count, maxLength: 2 * count }))
    .map((a) => Float64Array.from(a));
const withKnots = curveArb.chain((curve) => knotsArb(curve).map((p) => ({ curve, p })));
const tol = (p: ArrayLike<number>) => 1e-12 * Math.max(1, maxAbs(p));

function map(p: Float64Array, f: (x: number, y: number) => [number, number]): Float64Array {
  const out = new Float64Array(p.length);
  for (let i = 0; i < p.length; i += 2) [out[i], out[i + 1]] = f(p[i]!, p[i + 1]!);
  return out;
}

describe(`properties (fast-check, seed ${SEED})`, () => {
  it('forward(inverse(P)) = P', () => {
    fc.assert(
      fc.property(withKnots, ({ curve, p }) =>
        expectClose(knotsFromControl(controlFromKnots(p, curve), curve), p, tol(p)),
      ),
      runs,
    );
  });

  it('commutes with translation, rotation and scaling', () => {
    fc.assert(
      fc.property(
        withKnots,
        coord,
        coord,
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        fc.double({ min: 0.01, max: 100, noNaN: true }),
        ({ curve, p }, tx, ty, a, s) => {
          const c = Math.cos(a);
          const si = Math.sin(a);
          const f = (x: number, y: number): [number, number] => [
            s * (c * x - si * y) + tx,
            s * (si * x + c * y) + ty,
          ];
          const lhs = controlFromKnots(map(p, f), curve);
          const rhs = map(controlFromKnots(p, curve), f);
          expectClose(lhs, rhs, 1e-11 * Math.max(1, maxAbs(rhs)));
        },
      ),
      runs,
    );
  });

  it('reversing the knots reverses the control points', () => {
    fc.assert(
      fc.property(withKnots, ({ curve, p }) => {
        const rev = (a: Float64Array) =>
          map(a, () => [0, 0]).map((_, i) => a[a.length - 2 * (i >> 1) - 2 + (i & 1)]!);
        const q = controlFromKnots(p, curve);
        if (curve === 'open') {
          expectClose(controlFromKnots(rev(p), curve), rev(q), tol(p));
        } else {
          // Closed: reversing P_0…P_n as P_n…P_0 reverses Q the same way (the matrix is symmetric).
          expectClose(controlFromKnots(rev(p), curve), rev(q), tol(p));
        }
      }),
      runs,
    );
  });

  it('superposes two moves: ΔQ of a + b is ΔQ of a plus ΔQ of b', () => {
    fc.assert(
      fc.property(
        withKnots,
        coord,
        coord,
        coord,
        coord,
        fc.nat(),
        fc.nat(),
        ({ curve, p }, ax, ay, bx, by, s, t) => {
          const count = p.length / 2;
          const i = s % count;
          const j = t % count;
          const move = (base: Float64Array, dx: number, dy: number, at: number) => {
            const c = base.slice();
            c[2 * at] = c[2 * at]! + dx;
            c[2 * at + 1] = c[2 * at + 1]! + dy;
            return c;
          };
          const q0 = controlFromKnots(p, curve);
          const qa = controlFromKnots(move(p, ax, ay, i), curve);
          const qb = controlFromKnots(move(p, bx, by, j), curve);
          const qab = controlFromKnots(move(move(p, ax, ay, i), bx, by, j), curve);
          const sum = qa.map((v, x) => v + qb[x]! - q0[x]!);
          expectClose(qab, sum, 1e-11 * Math.max(1, maxAbs(qab), maxAbs(sum)));
        },
      ),
      runs,
    );
  });

  it('closed multipliers are symmetric about k, and neighbour ratios tend to −(2 − √3)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 2, max: 200 }), fc.nat(), (n, s) => {
        const k = s % (n + 1);
        const m = shiftMultipliers(n, k, 'closed');
        for (let i = 1; i <= n; i++)
          expect(m[(k + i) % (n + 1)]).toBeCloseTo(m[(k - i + 2 * (n + 1)) % (n + 1)]!, 14);
        if (n >= 40) {
          for (let i = 1; i <= 8; i++)
            expect(m[(k + i) % (n + 1)]! / m[(k + i - 1) % (n + 1)]!).toBeCloseTo(
              Math.sqrt(3) - 2,
              6,
            );
        }
      }),
      runs,
    );
  });

  it('moveKnot equals a full re-solve to 1e-12 relative', () => {
    fc.assert(
      fc.property(
        curveArb.chain((curve) => knotsArb(curve, 200).map((p) => ({ curve, p }))),
        fc.nat(),
        coord,
        coord,
        ({ curve, p }, s, dx, dy) => {
          const count = p.length / 2;
          const j = s % count;
          const k = curve === 'open' ? j + 1 : j;
          const q = controlFromKnots(p, curve);
          moveKnot(q, curve, k, dx, dy);
          const moved = p.slice();
          moved[2 * j] = moved[2 * j]! + dx;
          moved[2 * j + 1] = moved[2 * j + 1]! + dy;
          const full = controlFromKnots(moved, curve);
          expectClose(q, full, 1e-12 * Math.max(1, maxAbs(full)));
        },
      ),
      runs,
    );
  });
});

describe(`properties of the natural and not-a-knot ends (fast-check, seed ${SEED})`, () => {
  const endKnots = fc.constantFrom<End>('natural', 'not-a-knot').chain((end) =>
    fc
      .integer({ min: minKnots('open', end), max: 200 })
      .chain((count) => fc.array(coord, { minLength: 2 * count, maxLength: 2 * count }))
      .map((a) => ({ end, p: Float64Array.from(a) })),
  );
  const solve = (p: Float64Array, end: End) => controlFromKnots(p, 'open', undefined, end);

  it('forward(inverse(P)) = P, and a translation of the knots translates the control points', () => {
    fc.assert(
      fc.property(endKnots, coord, coord, ({ end, p }, tx, ty) => {
        const q = solve(p, end);
        expectClose(knotsFromControl(q, 'open'), p, tol(p));
        const shifted = solve(
          map(p, (x, y) => [x + tx, y + ty]),
          end,
        );
        expectClose(
          shifted,
          map(q, (x, y) => [x + tx, y + ty]),
          1e-11 * Math.max(1, maxAbs(shifted)),
        );
      }),
      runs,
    );
  });

  it('reversing the knots reverses the control points (both ends are the same condition)', () => {
    const rev = (a: Float64Array) => a.map((_, i) => a[a.length - 2 * (i >> 1) - 2 + (i & 1)]!);
    fc.assert(
      fc.property(endKnots, ({ end, p }) =>
        expectClose(solve(rev(p), end), rev(solve(p, end)), tol(p)),
      ),
      runs,
    );
  });

  it('moveKnot equals a full re-solve to 1e-12 relative', () => {
    fc.assert(
      fc.property(endKnots, fc.nat(), coord, coord, ({ end, p }, s, dx, dy) => {
        const j = s % (p.length / 2);
        const q = solve(p, end);
        moveKnot(q, 'open', j + 1, dx, dy, end);
        const moved = p.slice();
        moved[2 * j] = moved[2 * j]! + dx;
        moved[2 * j + 1] = moved[2 * j + 1]! + dy;
        const full = solve(moved, end);
        expectClose(q, full, 1e-12 * Math.max(1, maxAbs(full)));
      }),
      runs,
    );
  });
});
