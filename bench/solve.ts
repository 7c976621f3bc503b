// npm run bench — ns per knot of controlFromKnots against a plain two-pass loop over the same arrays,
// and the time of one moveKnot as n grows. Figures are medians; compare ratios, not absolutes.
import { type Curve, controlFromKnots, moveKnot } from '../src/spline/index.ts';
import { interleaved, median } from './measure.ts';

const R = Math.sqrt(3) - 2;
let sink = 0;

/** The floor for any O(n) solve: read P forward writing a scratch array, then a backward pass writing Q. */
function twoPass(p: Float64Array, scratch: Float64Array, q: Float64Array): void {
  const n = p.length >> 1;
  let x = 0;
  let y = 0;
  for (let i = 0; i < n; i++) {
    x = 6 * p[2 * i]! + R * x;
    y = 6 * p[2 * i + 1]! + R * y;
    scratch[2 * i] = x;
    scratch[2 * i + 1] = y;
  }
  x = 0;
  y = 0;
  for (let i = n - 1; i >= 0; i--) {
    x = scratch[2 * i]! + R * x;
    y = scratch[2 * i + 1]! + R * y;
    q[2 * i] = x;
    q[2 * i + 1] = y;
  }
}

function knots(count: number): Float64Array {
  const p = new Float64Array(2 * count);
  for (let j = 0; j < count; j++) {
    p[2 * j] = j;
    p[2 * j + 1] = Math.sin(j * 0.01) * 100;
  }
  return p;
}

/**
 * The solve table. Run twice, printing the second: the first pass tiers up the JIT for every
 * configuration (measured first, n = 1e3 came out 1.5-1.8x slower than the same case later).
 */
function solveTable(print: boolean): void {
  const log = print ? console.log : () => {};
  log('controlFromKnots: ns per knot, median of 21 interleaved samples');
  log('curve   n          solve   two-pass  ratio');
  for (const curve of ['open', 'closed'] as Curve[]) {
    for (const count of [1e3, 1e5, 1e6]) {
      const p = knots(count);
      const q = new Float64Array(curve === 'open' ? 2 * (count + 2) : 2 * count);
      const scratch = new Float64Array(2 * count);
      const q2 = new Float64Array(2 * count);
      const reps = Math.max(1, Math.round(2e6 / count));
      const [solve, base] = interleaved(
        [() => controlFromKnots(p, curve, q), () => twoPass(p, scratch, q2)],
        21,
        reps,
      );
      sink += q[7]! + q2[7]!;
      const s = median(solve!) / count;
      const b = median(base!) / count;
      log(
        `${curve.padEnd(7)} ${String(count).padEnd(10)} ${s.toFixed(2).padStart(6)}  ${b.toFixed(2).padStart(8)}  ${(s / b).toFixed(2).padStart(5)}`,
      );
    }
  }
}
solveTable(false);
solveTable(true);

console.log('\nmoveKnot: ns per call (middle knot), median of 15 samples of 100000 calls');
console.log('curve   n          ns/call');
for (const curve of ['open', 'closed'] as Curve[]) {
  for (const count of [1e2, 1e4, 1e6]) {
    const q = controlFromKnots(knots(count), curve);
    const k = count >> 1;
    let sign = 1;
    const [t] = interleaved(
      [
        () => {
          moveKnot(q, curve, k, sign * 1e-3, 0);
          sign = -sign;
        },
      ],
      15,
      100_000,
    );
    sink += q[2 * k]!;
    console.log(
      `${curve.padEnd(7)} ${String(count).padEnd(10)} ${median(t!).toFixed(0).padStart(7)}`,
    );
  }
}
if (Number.isNaN(sink)) console.log('');
