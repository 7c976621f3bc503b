import type { Messages } from '../i18n/index.ts';

/**
 * The catalogue of a read-only widget: every string that invites a drag, an arrow key or a Tab
 * ("knot (drag me)", the figure's help text, the prompts of an empty move) says instead that the
 * figure is fixed. The rest is the language's own catalogue, unchanged; the tables and the findings
 * panel, in chunks of their own, take `readonly`'s words themselves.
 */
export function readonlyWords(D: Messages): Messages {
  const R = D.readonly;
  return {
    ...D,
    figure: { ...D.figure, knotHelp: R.knotHelp },
    legend: { ...D.legend, knot: R.legendKnot },
    announce: { ...D.announce, none: R.noMove },
  };
}
