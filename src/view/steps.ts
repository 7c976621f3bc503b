/**
 * Runs `fn` in a later task, once the browser could paint what is on screen now (a "Loading…"
 * status): after the next animation frame, or after 100 ms where no frame comes (a hidden page).
 * Returns a cancel. A load split this way never blocks the page for its whole length (issue 15).
 */
export function later(win: Window, fn: () => void): () => void {
  let done = false;
  let timer = 0;
  const go = () => {
    if (done) return;
    done = true;
    win.clearTimeout(fallback);
    fn();
  };
  const frame = win.requestAnimationFrame(() => {
    timer = win.setTimeout(go, 0);
  });
  const fallback = win.setTimeout(go, 100);
  return () => {
    done = true;
    win.cancelAnimationFrame(frame);
    win.clearTimeout(timer);
    win.clearTimeout(fallback);
  };
}

/** The phases of a load that `measure` names: read the input, solve the model, draw the widget. */
export type Phase = 'parse' | 'solve' | 'draw';

/**
 * Adds a `performance.measure` entry `knotshift:{phase}` from `start` (a performance.now()) to
 * now, for benchmarks and the browser's performance panel; returns its length in ms. Only each
 * phase's latest entry stays in the timeline (every mount added three, 6,066 after 2,000 mounts
 * and never cleared); a PerformanceObserver and a recorded profile still see each one. Cheap, and
 * silent where the browser has no User Timing.
 */
export function measure(win: Window, phase: Phase, start: number): number {
  const perf = win.performance;
  const end = perf.now();
  const name = `knotshift:${phase}`;
  try {
    perf.clearMeasures(name);
    perf.measure(name, { start, end });
  } catch {
    // No User Timing Level 3 here: the time is still returned.
  }
  return end - start;
}
