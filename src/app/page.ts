import { formatLink, parseLink } from '../formats/link.ts';
import { type Lang, langOf, messages } from '../i18n/index.ts';
import { MAX_LINK } from '../model/limits.ts';
import { presetState, presets } from '../model/presets.ts';
import { type AppState, sameState } from '../model/state.ts';
import { adoptStyles } from '../view/styles/index.ts';
import { replaceUrl, writeAddress } from './address.ts';
import { pickLang } from './lang.ts';
import { type Mounted, mountApp } from './mount.ts';
import { loadState, saveState } from './storage.ts';

/** The preset a state still is (unedited), so a language switch keeps the menu's choice. */
function presetOf(state: AppState): string | null {
  return presets.find((p) => sameState(presetState(p.id)!, state))?.id ?? null;
}

/**
 * The teaching page: the widget, its state in the URL hash (a link reproduces the figure) and
 * in local storage where allowed (a visit without a link continues the last figure), and a
 * language switch. The language comes from `?lang=`, else `<html lang>`; switching sets both and
 * mounts the widget again in the other language with the same figure.
 */
export function startPage(doc: Document): void {
  const win = doc.defaultView!;
  const root = doc.getElementById('app')!;
  adoptStyles(doc);
  const query = langOf(new URLSearchParams(win.location.search).get('lang'));
  let lang: Lang = pickLang(query, doc);
  let app: Mounted | null = null;

  /** The figure into the address bar; when it cannot go there, says so (the hash is dropped). */
  const address = (link: string): void => {
    const r = writeAddress(win, link);
    if (r.ok || !app) return;
    const S = messages(lang).page;
    const text = r.why === 'tooLong' ? S.addressTooLong(r.length, MAX_LINK) : S.addressRefused;
    app.controller.notify('status', text);
  };

  const show = (state: AppState, preset: string | null): Mounted => {
    const S = messages(lang).page;
    doc.documentElement.lang = lang;
    doc.title = S.title;
    const intro = doc.getElementById('page-intro');
    if (intro) intro.textContent = S.intro;
    const legend = doc.querySelector('.lang-switch legend');
    if (legend) legend.textContent = S.languages;
    for (const b of doc.querySelectorAll<HTMLButtonElement>('.lang-switch [data-lang]'))
      b.setAttribute('aria-pressed', String(b.dataset.lang === lang));
    app?.destroy();
    return mountApp(root, state, {
      preset,
      pageShortcuts: true,
      lang,
      onState: (s) => {
        saveState(win, s);
        address(formatLink(s));
      },
    });
  };

  const D = messages(lang);
  const S = D.page;
  // A link wins; without one (or with a bad one) the last figure saved here, else Fig. 2.
  const first = win.location.hash.length > 1 ? parseLink(win.location.hash, D.link) : null;
  const saved = first?.ok ? null : loadState(win);
  if (first?.ok) app = show(first.state, first.preset);
  else if (saved) app = show(saved, presetOf(saved));
  else app = show(presetState('fig2')!, 'fig2');
  if (first && !first.ok) app.alert(saved ? S.fallbackSaved(first.error) : S.fallback(first.error));
  else if (saved) app.controller.notify('status', S.restored);
  // The URL now says what is shown, so a reload does not repeat the error.
  if ((first && !first.ok) || saved) address(app.link());

  for (const b of doc.querySelectorAll<HTMLButtonElement>('.lang-switch [data-lang]')) {
    b.addEventListener('click', () => {
      const next = langOf(b.dataset.lang ?? null);
      if (!next || next === lang || !app) return;
      lang = next;
      const state = app.controller.state;
      // The choice goes into the query, so a reload or a copied link keeps the language.
      const url = new URL(win.location.href);
      url.searchParams.set('lang', lang);
      replaceUrl(win, url);
      app = show(state, presetOf(state));
    });
  }

  win.addEventListener('hashchange', () => {
    if (!app || win.location.hash.slice(1) === app.link()) return;
    const parsed = parseLink(win.location.hash, messages(lang).link);
    if (parsed.ok) app.load(parsed.state, parsed.preset);
    else app.alert(messages(lang).page.unchanged(parsed.error));
  });
}
