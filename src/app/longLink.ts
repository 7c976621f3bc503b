import { replaceUrl } from './address.ts';

/**
 * A link longer than this (characters of the hash) is handed over to a short navigation: about
 * 4,000 knots at four decimals. Below it, the cost described below is under 0.1 ms a frame.
 */
export const HANDOVER_OVER = 64 * 1024;
/** The query key of a handed-over link, and its session storage key's prefix. */
export const HANDOVER_PARAM = 'knotshift-link';
const KEY = 'knotshift:link:';

/**
 * Why: Chromium copies the URL a document was navigated to in every raster task of its
 * compositor, for as long as the document lives (a `history.replaceState` later does not change
 * it). With a 100,000-knot link (1.7 MB) that was 1.3 ms per task, three tasks a drag frame, and
 * the commit each frame waits for took 3.1 ms instead of 0.5 (a Chromium trace of 200 drag moves,
 * `TileManager::CreateRasterTask`; the same figure opened from a state file: 0.011 ms a task).
 * So a page opened with such a link puts the hash in session storage and navigates once to its
 * own address without it (`?knotshift-link=id`); `takeLongLink` then reads it back and writes the
 * whole link into the address bar again, where the browser only shows it. Returns true when it
 * has navigated: the caller does nothing more.
 *
 * Without session storage (or when it is full) nothing is handed over: the link opens as it is.
 */
export function handOverLongLink(win: Window): boolean {
  const hash = win.location.hash;
  if (hash.length <= HANDOVER_OVER) return false;
  const id = Math.random().toString(36).slice(2, 10);
  try {
    win.sessionStorage.setItem(KEY + id, hash);
  } catch {
    return false;
  }
  const url = new URL(win.location.href);
  url.hash = '';
  url.searchParams.set(HANDOVER_PARAM, id);
  win.location.replace(url.href);
  return true;
}

/**
 * The hash (with its `#`) that `handOverLongLink` handed over to this navigation, taken out of
 * session storage and put back into the address bar without the handover's key; '' when the
 * key names nothing stored (a copied address opened in another tab: the page opens as without a
 * link); null when the address has no handover key.
 */
export function takeLongLink(win: Window): string | null {
  const url = new URL(win.location.href);
  const id = url.searchParams.get(HANDOVER_PARAM);
  if (id === null) return null;
  url.searchParams.delete(HANDOVER_PARAM);
  let hash: string | null = null;
  try {
    hash = win.sessionStorage.getItem(KEY + id);
    win.sessionStorage.removeItem(KEY + id);
  } catch {
    hash = null;
  }
  url.hash = '';
  // `?` left alone by an emptied query is dropped: the address reads as the link it was.
  const base = url.href.replace(/\?$/, '');
  replaceUrl(win, `${base}${hash ?? ''}`);
  return hash ?? '';
}
