import { later } from './steps.ts';

/** The longest a write waits for an idle moment (ms) before it is run at the next chance. */
export const IDLE_TIMEOUT = 1000;

/**
 * Runs `fn` once the page is idle (`requestIdleCallback`, at most IDLE_TIMEOUT later), else in a
 * task after the next frame. Returns a cancel.
 */
export function whenIdle(win: Window, fn: () => void): () => void {
  if (typeof win.requestIdleCallback !== 'function') return later(win, fn);
  const id = win.requestIdleCallback(fn, { timeout: IDLE_TIMEOUT });
  return () => win.cancelIdleCallback(id);
}

/** One write that waits for the page to be idle: the newest replaces any still waiting. */
export interface IdleWriter {
  /** Waits to run `write`; a write still waiting is dropped (only the newest state matters). */
  schedule(write: () => void): void;
  /** Runs the waiting write now (the page goes away). */
  flush(): void;
  /** Drops the waiting write. */
  cancel(): void;
  /** Whether a write waits. */
  readonly pending: boolean;
}

/**
 * Writes that a change asks for (the address bar, storage) but that no frame or gesture should
 * pay for: run in an idle callback (`requestIdleCallback`, else a task after the next frame),
 * coalesced, and put off while `busy()` says a gesture is on. At 100,000 knots such a write
 * formats megabytes of text; done on every change it made the first move after a release wait.
 */
export function idleWriter(win: Window, busy: () => boolean): IdleWriter {
  let waiting: (() => void) | null = null;
  let disarm: (() => void) | null = null;
  const run = () => {
    disarm = null;
    if (!waiting) return;
    if (busy()) {
      arm(); // the gesture's end schedules again; this keeps the write from being lost meanwhile
      return;
    }
    const write = waiting;
    waiting = null;
    write();
  };
  const arm = () => {
    disarm = whenIdle(win, run);
  };
  const drop = () => {
    disarm?.();
    disarm = null;
  };
  return {
    schedule(write) {
      waiting = write;
      if (!disarm) arm();
    },
    flush() {
      drop();
      const write = waiting;
      waiting = null;
      write?.();
    },
    cancel() {
      drop();
      waiting = null;
    },
    get pending() {
      return waiting !== null;
    },
  };
}
