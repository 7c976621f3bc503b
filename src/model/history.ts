import { type AppState, cloneState, sameState } from './state.ts';

/** Undo and redo over whole-state snapshots (a state is small: its knots and one move). */
export class History {
  private past: AppState[] = [];
  private future: AppState[] = [];

  constructor(private readonly limit = 200) {}

  /** Records `before` as the state to return to; a new action clears the redo list. */
  push(before: AppState): void {
    const last = this.past[this.past.length - 1];
    if (last && sameState(last, before)) return;
    this.past.push(cloneState(before));
    if (this.past.length > this.limit) this.past.shift();
    this.future = [];
  }

  /** The state to go back to from `current`, or null when there is none. */
  undo(current: AppState): AppState | null {
    const s = this.past.pop();
    if (!s) return null;
    this.future.push(cloneState(current));
    return s;
  }

  /** The state to go forward to from `current`, or null when there is none. */
  redo(current: AppState): AppState | null {
    const s = this.future.pop();
    if (!s) return null;
    this.past.push(cloneState(current));
    return s;
  }

  /** Whether undo / redo would do anything. */
  get canUndo(): boolean {
    return this.past.length > 0;
  }

  get canRedo(): boolean {
    return this.future.length > 0;
  }
}
