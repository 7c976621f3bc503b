import { MAX_LINK } from '../model/limits.ts';

/** What became of a figure's link in the address bar. */
export type AddressResult =
  { ok: true } | { ok: false; why: 'tooLong'; length: number } | { ok: false; why: 'refused' };

/** The page's URL with `link` as its hash, or its length when that is over MAX_LINK. */
export function linkUrl(win: Window, link: string): { href: string } | { tooLong: number } {
  const href = `${win.location.href.split('#')[0]}#${link}`;
  return href.length > MAX_LINK ? { tooLong: href.length } : { href };
}

/** history.replaceState that reports, instead of throwing, what the browser refuses. */
export function replaceUrl(win: Window, url: string | URL): boolean {
  try {
    win.history.replaceState(null, '', url);
    return true;
  } catch {
    // Firefox throws a SecurityError for a URL over 1 MiB; Safari for too many calls at once.
    return false;
  }
}

/**
 * Writes the figure's link into the address bar. A figure too big for a link (or a URL the
 * browser refuses) drops the hash instead, so the address never shows an earlier figure: a
 * reload then continues the figure from local storage.
 */
export function writeAddress(win: Window, link: string): AddressResult {
  const url = linkUrl(win, link);
  if ('href' in url && replaceUrl(win, url.href)) return { ok: true };
  replaceUrl(win, win.location.href.split('#')[0]!);
  return 'tooLong' in url
    ? { ok: false, why: 'tooLong', length: url.tooLong }
    : { ok: false, why: 'refused' };
}
