import { adoptStyles } from '../view/styles.ts';
import { type Mounted, mountApp } from './app.ts';
import { dictionary } from './dictionary.ts';
import { formatLink, parseLink } from './hash.ts';
import { type Lang, langOf, pickLang } from './i18n.ts';
import { STRINGS_JA } from './page.ja.ts';
import { presetState, presets } from './presets.ts';
import { type AppState, sameState } from './state.ts';
import { loadState, saveState } from './storage.ts';

/** The teaching page's own strings (English; `page.ja.ts` holds the Japanese twin). */
export const STRINGS = {
  title: 'knotshift — moving one knot of a uniform cubic B-spline',
  intro:
    'Move one knot of a uniform cubic B-spline and watch every control point respond — Yamasaki & Aizawa (1987). The moved knot’s control point moves about √3 times as far; each step away multiplies the change by about −(2 − √3) ≈ −1/4.',
  languages: 'Language',
  fallback: (error: string) => `This link could not be read: ${error} Showing Fig. 2 instead.`,
  fallbackSaved: (error: string) =>
    `This link could not be read: ${error} Showing your last figure instead.`,
  restored: 'Your last figure, kept in this browser. Choose Fig. 2 under Example to start over.',
  unchanged: (error: string) => `This link could not be read: ${error} The figure is unchanged.`,
};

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

  const show = (state: AppState, preset: string | null): Mounted => {
    const S = lang === 'ja' ? STRINGS_JA : STRINGS;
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
        win.history.replaceState(null, '', `#${formatLink(s)}`);
      },
    });
  };

  const D = dictionary(lang);
  const S = lang === 'ja' ? STRINGS_JA : STRINGS;
  // A link wins; without one (or with a bad one) the last figure saved here, else Fig. 2.
  const first = win.location.hash.length > 1 ? parseLink(win.location.hash, D.hash) : null;
  const saved = first?.ok ? null : loadState(win);
  if (first?.ok) app = show(first.state, first.preset);
  else if (saved) app = show(saved, presetOf(saved));
  else app = show(presetState('fig2')!, 'fig2');
  if (first && !first.ok) app.alert(saved ? S.fallbackSaved(first.error) : S.fallback(first.error));
  else if (saved) app.controller.notify('status', S.restored);
  // The URL now says what is shown, so a reload does not repeat the error.
  if ((first && !first.ok) || saved) win.history.replaceState(null, '', `#${app.link()}`);

  for (const b of doc.querySelectorAll<HTMLButtonElement>('.lang-switch [data-lang]')) {
    b.addEventListener('click', () => {
      const next = langOf(b.dataset.lang ?? null);
      if (!next || next === lang || !app) return;
      lang = next;
      const state = app.controller.state;
      // The choice goes into the query, so a reload or a copied link keeps the language.
      const url = new URL(win.location.href);
      url.searchParams.set('lang', lang);
      win.history.replaceState(null, '', url);
      app = show(state, presetOf(state));
    });
  }

  win.addEventListener('hashchange', () => {
    if (!app || win.location.hash.slice(1) === app.link()) return;
    const parsed = parseLink(win.location.hash, dictionary(lang).hash);
    if (parsed.ok) app.controller.setState(parsed.state);
    else app.alert((lang === 'ja' ? STRINGS_JA : STRINGS).unchanged(parsed.error));
  });
}
