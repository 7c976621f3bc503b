/**
 * Languages of the widget. Each module keeps its English strings in `STRINGS` and their Japanese
 * twin in `STRINGS_JA: typeof STRINGS` (its `*.ja.ts` file), so TypeScript refuses a missing or
 * an extra key; `dictionary.ts` gathers both sets and `mountApp` hands one to every part.
 */

/** A language the widget speaks. */
export type Lang = 'en' | 'ja';

/** The supported language of a BCP 47 tag ('ja', 'ja-JP' → 'ja'; 'en-GB' → 'en'), or null. */
export function langOf(tag: string | null | undefined): Lang | null {
  const primary = tag?.trim().toLowerCase().split(/[-_]/)[0];
  return primary === 'ja' || primary === 'en' ? primary : null;
}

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

/** The space between two sentences: none after a Japanese full stop or closing bracket, else one. */
export function sentenceGap(previous: string): string {
  return /[。！？）」]$/.test(previous) ? '' : ' ';
}

/** Sentences joined as the language writes them: "One. Two." but "一つ。二つ。". */
export function joinSentences(parts: readonly string[]): string {
  let text = '';
  for (const part of parts) text += text === '' ? part : sentenceGap(text) + part;
  return text;
}
