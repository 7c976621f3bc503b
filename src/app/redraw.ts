import type { Change } from '../model/controller.ts';

/** What a redraw draws: everything, or one frame of a shift (the changed control points). */
export interface Draw {
  full(): void;
  frame(from: number, count: number): void;
}

/**
 * Redraw scheduling. A full change draws at once. Shift steps arrive faster than frames: the model
 * takes each at once (O(1) with moveKnot) and the view draws once per animation frame, the
 * control-point window of that frame's steps (the whole curve if two windows differ).
 */
export class Redraw {
  private pending: { from: number; count: number } | null = null;
  private frameId = 0;

  constructor(
    private readonly win: Window,
    private readonly draw: Draw,
    /** The number of control points, n + 1: the window that covers them all. */
    private readonly total: () => number,
  ) {}

  /** Takes one change of the controller. */
  change(c: Change): void {
    if (c.kind === 'full') {
      this.cancel();
      this.draw.full();
      return;
    }
    const p = this.pending;
    this.pending =
      p && (p.from !== c.from || p.count !== c.count)
        ? { from: 0, count: this.total() }
        : { from: c.from, count: c.count };
    if (!this.frameId) {
      this.frameId = this.win.requestAnimationFrame(() => {
        this.frameId = 0;
        const q = this.pending;
        this.pending = null;
        if (q) this.draw.frame(q.from, q.count);
      });
    }
  }

  /** Drops a frame not yet drawn. */
  cancel(): void {
    if (this.frameId) this.win.cancelAnimationFrame(this.frameId);
    this.frameId = 0;
    this.pending = null;
  }
}
