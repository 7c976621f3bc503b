// The languages of the catalogues (en.ts, ja.ts) and how each writes a run of sentences.

/** A language the widget speaks. */
export type Lang = 'en' | 'ja';

/** The supported language of a BCP 47 tag ('ja', 'ja-JP' → 'ja'; 'en-GB' → 'en'), or null. */
export function langOf(tag: string | null | undefined): Lang | null {
  const primary = tag?.trim().toLowerCase().split(/[-_]/)[0];
  return primary === 'ja' || primary === 'en' ? primary : null;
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
