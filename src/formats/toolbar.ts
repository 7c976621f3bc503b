import { en, type Messages } from '../i18n/index.ts';

/** How much toolbar a widget shows (`toolbar=` on the element or in embed.html's query). */
export const TOOLBARS = ['none', 'minimal', 'full'] as const;

/** `none`: no toolbar; `minimal`: Reset, Undo, Redo and ΔQ arrows; `full`: every control. */
export type Toolbar = (typeof TOOLBARS)[number];

/** Parses a `toolbar=` value; anything else gives one sentence in `strings`' language. */
export function parseToolbar(
  text: string,
  strings: Messages['toolbarOption'] = en.toolbarOption,
): { ok: true; toolbar: Toolbar } | { ok: false; error: string } {
  const t = text.trim();
  if ((TOOLBARS as readonly string[]).includes(t)) return { ok: true, toolbar: t as Toolbar };
  const shown = t.length > 30 ? `${t.slice(0, 30)}…` : t;
  return { ok: false, error: strings.unknown(shown, TOOLBARS.join(', ')) };
}
