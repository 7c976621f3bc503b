import { parseStateJson, stateToJson } from '../formats/stateFile.ts';
import { isBig, TASK_BUDGET } from '../model/limits.ts';
import { unsolvable } from '../model/model.ts';
import type { AppState } from '../model/state.ts';

/** The local-storage key of the teaching page's last figure. */
export const STORAGE_KEY = 'knotshift:state';

/**
 * The browser's local storage, or null where it is not allowed: reading `localStorage` itself
 * throws in a sandboxed iframe without allow-same-origin, with cookies blocked, and in some
 * private modes.
 */
function storage(win: Window): Storage | null {
  try {
    return win.localStorage ?? null;
  } catch {
    return null;
  }
}

/** A storage write refused for want of room (Firefox names it NS_ERROR_DOM_QUOTA_REACHED). */
const isQuota = (e: unknown) =>
  e instanceof DOMException &&
  (e.name === 'QuotaExceededError' || e.name === 'NS_ERROR_DOM_QUOTA_REACHED');

/** How a save went: written, no storage here or a refused write (nothing to say), or full (said). */
export type Saved = 'saved' | 'unavailable' | 'full';

/**
 * Saves the state (as a state file's JSON) where allowed. When it does not fit (storage full, or
 * the browser refuses the write), the copy saved before is left as it was: the last figure that
 * could be kept is better than none, and the page says once that this one was not kept.
 */
export function saveState(win: Window, state: AppState): Saved {
  const s = storage(win);
  if (!s) return 'unavailable';
  try {
    s.setItem(STORAGE_KEY, stateToJson(state));
    return 'saved';
  } catch (e) {
    return isQuota(e) ? 'full' : 'unavailable';
  }
}

/**
 * The saved state, or null when there is none, storage is not allowed, or what is stored is not a
 * valid, drawable state (it is untrusted input too: it is checked like a state file). What cannot
 * be read is left alone (a newer version's file, say) until the next save replaces it.
 */
export function loadState(win: Window): AppState | null {
  const s = storage(win);
  if (!s) return null;
  let text: string | null;
  try {
    text = s.getItem(STORAGE_KEY);
  } catch {
    return null;
  }
  if (text === null) return null;
  const parsed = parseStateJson(text);
  return parsed.ok && unsolvable(parsed.state) === null ? parsed.state : null;
}

/** The key of how long the page last took to draw a big figure: `{"knots": n, "ms": t}`. */
export const DRAWN_KEY = 'knotshift:drawn';
/** The key set while a big figure is being opened and removed once it is drawn: its knot count. */
export const OPENING_KEY = 'knotshift:opening';

/** How long drawing a figure of `knots` knots took. */
export interface DrawTime {
  knots: number;
  ms: number;
}

/** Sets or (with null) removes one small item; storage that refuses is left alone. */
function put(win: Window, key: string, value: string | null): void {
  const s = storage(win);
  try {
    if (value === null) s?.removeItem(key);
    else s?.setItem(key, value);
  } catch {
    // Full or refused: the worst outcome is one more question before a big figure opens.
  }
}

/** One small item, or null. */
function get(win: Window, key: string): string | null {
  try {
    return storage(win)?.getItem(key) ?? null;
  } catch {
    return null;
  }
}

/** The key of the tables' "check the paper" switch: "1" while it is on (removed when off). */
export const CHECK_PAPER_KEY = 'knotshift:check-paper';

/** Remembers the tables' "check the paper" switch (where storage is allowed). */
export function saveCheckPaper(win: Window, on: boolean): void {
  put(win, CHECK_PAPER_KEY, on ? '1' : null);
}

/** Whether the person last left "check the paper" on (off where nothing is kept). */
export function loadCheckPaper(win: Window): boolean {
  return get(win, CHECK_PAPER_KEY) === '1';
}

/** Keeps how long drawing a big figure took (STEP_KNOTS knots or more; smaller ones say little). */
export function saveDrawTime(win: Window, t: DrawTime): void {
  if (isBig(t.knots)) put(win, DRAWN_KEY, JSON.stringify({ knots: t.knots, ms: t.ms }));
}

/** The last kept draw time, or null. */
export function loadDrawTime(win: Window): DrawTime | null {
  try {
    const v = JSON.parse(get(win, DRAWN_KEY) ?? 'null') as Partial<DrawTime> | null;
    const ok = (x: unknown): x is number => typeof x === 'number' && Number.isFinite(x) && x > 0;
    return v && ok(v.knots) && ok(v.ms) ? { knots: v.knots, ms: v.ms } : null;
  } catch {
    return null;
  }
}

/**
 * Marks that a figure of `knots` knots is being opened (null: it is drawn). A mark still there on
 * the next visit means that opening never finished: the page was closed while it froze.
 */
export function markOpening(win: Window, knots: number | null): void {
  put(win, OPENING_KEY, knots === null ? null : String(knots));
}

/** The knot count of an opening that never finished, or null. */
export function unfinishedOpening(win: Window): number | null {
  const v = Number(get(win, OPENING_KEY) ?? Number.NaN);
  return Number.isInteger(v) && v > 0 ? v : null;
}

/** What to do with a stored figure: draw it, or ask first, saying why. */
export type RestorePlan =
  | { ask: false }
  | { ask: true; why: 'unfinished' }
  | { ask: true; why: 'slow'; ms: number }
  | { ask: true; why: 'big' };

/**
 * Whether a stored figure of `knots` knots may be drawn unasked (issue 15: a figure restored
 * from storage must never lock the page on every visit). Small ones always; a big one only when
 * the last opening finished and the kept draw time, scaled to its size, fits in three quarters of
 * TASK_BUDGET (the rest is for the solve); without a kept time a big one is asked about.
 */
export function restorePlan(
  knots: number,
  drawn: DrawTime | null,
  unfinished: number | null,
): RestorePlan {
  if (!isBig(knots)) return { ask: false };
  if (unfinished !== null) return { ask: true, why: 'unfinished' };
  if (!drawn) return { ask: true, why: 'big' };
  const ms = (drawn.ms * knots) / drawn.knots;
  return ms <= 0.75 * TASK_BUDGET ? { ask: false } : { ask: true, why: 'slow', ms };
}
