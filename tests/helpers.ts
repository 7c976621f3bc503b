import { expect } from 'vitest';
import type { Curve } from '../src/spline/index.ts';

/** Asserts two number arrays agree elementwise within `tol` (absolute), like gl-matrix's toBeVec. */
export function expectClose(
  actual: ArrayLike<number>,
  expected: ArrayLike<number>,
  tol: number,
): void {
  expect(actual.length, 'length').toBe(expected.length);
  let worst = 0;
  let at = -1;
  for (let i = 0; i < expected.length; i++) {
    const d = Math.abs(actual[i]! - expected[i]!);
    if (!(d <= worst)) {
      worst = d;
      at = i;
    }
  }
  if (!(worst <= tol)) {
    expect.fail(`index ${at}: ${actual[at]} vs ${expected[at]} (|Δ| = ${worst} > ${tol})`);
  }
}

/** Largest absolute value of an array. */
export function maxAbs(a: ArrayLike<number>): number {
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i]!));
  return m;
}

/** A small seeded generator (mulberry32), so every random test is reproducible. */
export function rng(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** The paper's matrix A as a dense array: eq. (1) for open (size n−1), eq. (35) for closed (size n+1). */
export function denseMatrix(n: number, curve: Curve): number[][] {
  const size = curve === 'open' ? n - 1 : n + 1;
  const a = Array.from({ length: size }, () => new Array<number>(size).fill(0));
  for (let i = 0; i < size; i++) {
    a[i]![i] = 4;
    if (curve === 'open') {
      if (i > 0) a[i]![i - 1] = 1;
      if (i < size - 1) a[i]![i + 1] = 1;
    } else {
      a[i]![(i + size - 1) % size]! += 1;
      a[i]![(i + 1) % size]! += 1;
    }
  }
  if (curve === 'open') {
    a[0]![0] = 5;
    a[size - 1]![size - 1] = size === 1 ? 6 : 5;
  }
  return a;
}

/** Gaussian elimination with partial pivoting: the oracle for the O(n) solvers. */
export function denseSolve(matrix: number[][], rhs: number[]): number[] {
  const n = rhs.length;
  const a = matrix.map((row, i) => [...row, rhs[i]!]);
  for (let c = 0; c < n; c++) {
    let p = c;
    for (let r = c + 1; r < n; r++) if (Math.abs(a[r]![c]!) > Math.abs(a[p]![c]!)) p = r;
    [a[c], a[p]] = [a[p]!, a[c]!];
    for (let r = c + 1; r < n; r++) {
      const f = a[r]![c]! / a[c]![c]!;
      for (let j = c; j <= n; j++) a[r]![j]! -= f * a[c]![j]!;
    }
  }
  const x = new Array<number>(n).fill(0);
  for (let r = n - 1; r >= 0; r--) {
    let s = a[r]![n]!;
    for (let j = r + 1; j < n; j++) s -= a[r]![j]! * x[j]!;
    x[r] = s / a[r]![r]!;
  }
  return x;
}

/** Control points Q_0…Q_n by the dense oracle (both coordinates), as a flat array. */
export function denseControl(knots: ArrayLike<number>, curve: Curve): Float64Array {
  const count = knots.length / 2;
  const n = curve === 'open' ? count + 1 : count - 1;
  const a = denseMatrix(n, curve);
  const xs = denseSolve(
    a,
    Array.from({ length: count }, (_, j) => 6 * knots[2 * j]!),
  );
  const ys = denseSolve(
    a,
    Array.from({ length: count }, (_, j) => 6 * knots[2 * j + 1]!),
  );
  const out = new Float64Array(2 * (n + 1));
  const offset = curve === 'open' ? 1 : 0;
  for (let j = 0; j < count; j++) {
    out[2 * (j + offset)] = xs[j]!;
    out[2 * (j + offset) + 1] = ys[j]!;
  }
  if (curve === 'open') {
    out[0] = out[2]!;
    out[1] = out[3]!;
    out[2 * n] = out[2 * n - 2]!;
    out[2 * n + 1] = out[2 * n - 1]!;
  }
  return out;
}

/** Random knots in [−1, 1]² from a seeded generator. */
export function randomKnots(count: number, random: () => number, scale = 1): Float64Array {
  return Float64Array.from({ length: 2 * count }, () => (2 * random() - 1) * scale);
}

/** ‖A Q − 6 P‖∞ over both coordinates, from the recurrence (no dense matrix). */
export function residual(
  knots: ArrayLike<number>,
  control: ArrayLike<number>,
  curve: Curve,
): number {
  const count = knots.length / 2;
  const nq = control.length / 2;
  let worst = 0;
  for (let j = 0; j < count; j++) {
    const i = curve === 'open' ? j + 1 : j;
    const a = curve === 'open' ? i - 1 : (i + nq - 1) % nq;
    const b = curve === 'open' ? i + 1 : (i + 1) % nq;
    for (let c = 0; c < 2; c++) {
      const lhs = control[2 * a + c]! + 4 * control[2 * i + c]! + control[2 * b + c]!;
      worst = Math.max(worst, Math.abs(lhs - 6 * knots[2 * j + c]!));
    }
  }
  return worst;
}

/** The number a person reads in a shown text: the view writes its minus sign as U+2212. */
export function shownNumber(text: string): number {
  return Number(text.replace('\u2212', '-'));
}
