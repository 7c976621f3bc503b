import { parseStateJson, stateToJson } from '../formats/stateFile.ts';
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

/**
 * Saves the state (as a state file's JSON) where allowed; false where not, or when it does not
 * fit (then the older saved state is removed, so a reload never brings back a stale figure).
 */
export function saveState(win: Window, state: AppState): boolean {
  const s = storage(win);
  if (!s) return false;
  try {
    s.setItem(STORAGE_KEY, stateToJson(state));
    return true;
  } catch {
    try {
      s.removeItem(STORAGE_KEY);
    } catch {
      // Nothing more to do: storage refuses even that.
    }
    return false;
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
