import { enParts, type PartMessages } from '../i18n/parts/en.ts';
import { parsePanels } from './panels.ts';

/** The toolbar choices a host may lock (`lock=`: their controls are hidden). */
export const LOCKS = ['mode', 'curve', 'end', 'knots', 'edit', 'compare'] as const;

/** Parses a `lock=` comma list (empty: nothing locked); an unknown name gives one sentence. */
export function parseLock(
  text: string,
  sentence: PartMessages['lock'] = enParts.lock,
): { ok: true; panels: Set<string> } | { ok: false; error: string } {
  const lock = (name: string) => sentence(name, LOCKS.join(', '));
  return text.trim()
    ? parsePanels(text, LOCKS, { none: lock, unknown: lock })
    : { ok: true, panels: new Set() };
}
