/** Median of an array of numbers. */
export function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m]! : (s[m - 1]! + s[m]!) / 2;
}

/** The p-th percentile (0…100) by nearest rank. */
export function percentile(xs: number[], p: number): number {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.max(0, Math.ceil((p / 100) * s.length) - 1))]!;
}

/**
 * Times `fns` interleaved (a, b, a, b, …) so that machine noise hits both alike: each sample runs a
 * function `reps` times; returns nanoseconds per call for each function, one entry per sample.
 */
export function interleaved(fns: (() => void)[], samples: number, reps: number): number[][] {
  const out = fns.map(() => [] as number[]);
  for (const f of fns) for (let r = 0; r < reps; r++) f(); // warm-up
  for (let s = 0; s < samples; s++) {
    fns.forEach((f, j) => {
      const t0 = performance.now();
      for (let r = 0; r < reps; r++) f();
      out[j]!.push(((performance.now() - t0) * 1e6) / reps);
    });
  }
  return out;
}
