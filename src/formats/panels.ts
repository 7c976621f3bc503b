import { en, type Messages } from '../i18n/index.ts';
/** The parts of the widget a host page can choose with `panels=` (the element's attribute or embed.html). */
export const ALL_PANELS = [
  'figure',
  'table1',
  'table2',
  'decay',
  'differences',
  'findings',
  'errata',
] as const;

/** One choosable part of the widget. */
export type Panel = (typeof ALL_PANELS)[number];

/** Parses a comma list of panels; unknown or empty lists give one clear sentence in `strings`' language. */
export function parsePanels(
  text: string,
  strings: Messages['panels'] = en.panels,
): { ok: true; panels: Set<Panel> } | { ok: false; error: string } {
  const names = text
    .split(',')
    .map((s) => s.trim())
    .filter((s) => s !== '');
  if (names.length === 0) return { ok: false, error: strings.none(ALL_PANELS.join(', ')) };
  const out = new Set<Panel>();
  for (const name of names) {
    if (!(ALL_PANELS as readonly string[]).includes(name)) {
      const shown = name.length > 30 ? `${name.slice(0, 30)}…` : name;
      return { ok: false, error: strings.unknown(shown, ALL_PANELS.join(', ')) };
    }
    out.add(name as Panel);
  }
  return { ok: true, panels: out };
}
