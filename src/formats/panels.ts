import { en, type Messages } from '../i18n/index.ts';

/** One choosable part of the widget, by the id a host names in `panels=`. */
export type Panel = string;

/**
 * Parses a comma list of panels against the `known` ids (the part list's); an unknown name or an
 * empty list gives one clear sentence in `strings`' language.
 */
export function parsePanels(
  text: string,
  known: readonly string[],
  strings: Messages['panels'] = en.panels,
): { ok: true; panels: Set<Panel> } | { ok: false; error: string } {
  const names = text
    .split(',')
    .map((s) => s.trim())
    .filter((s) => s !== '');
  if (names.length === 0) return { ok: false, error: strings.none(known.join(', ')) };
  const out = new Set<Panel>();
  for (const name of names) {
    if (!known.includes(name)) {
      const shown = name.length > 30 ? `${name.slice(0, 30)}…` : name;
      return { ok: false, error: strings.unknown(shown, known.join(', ')) };
    }
    out.add(name);
  }
  return { ok: true, panels: out };
}
