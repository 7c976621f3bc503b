import { type Lang, langOf } from '../i18n/index.ts';

/**
 * The language of one widget: its own `lang` attribute, else the document's, else the browser's
 * first supported preference, else English. A declared but unsupported language ('fr') gives
 * English too: the widget says what it can rather than guess another declared language.
 */
export function pickLang(
  attribute: string | null,
  doc: Document,
  nav: Pick<Navigator, 'languages' | 'language'> | undefined = doc.defaultView?.navigator,
): Lang {
  // lang="" means "unknown" in HTML, so it passes the question on instead of answering it.
  const declared = [attribute, doc.documentElement?.getAttribute('lang')].find(
    (tag): tag is string => typeof tag === 'string' && tag.trim() !== '',
  );
  if (declared !== undefined) return langOf(declared) ?? 'en';
  const wanted = nav?.languages?.length ? nav.languages : [nav?.language];
  for (const tag of wanted) {
    const lang = langOf(tag);
    if (lang) return lang;
  }
  return 'en';
}
