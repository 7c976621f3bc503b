import type { PartMessages } from '../../i18n/index.ts';
import { createExportMenu, type ExportMenu } from '../../view/export/menu.ts';
import { lazy } from '../lazy.ts';

export { addFullControls } from '../../view/toolbar/fullControls.ts';

import type { PartHost } from '../part.ts';

/** The export's code (SVG, PNG, CSV, state files): fetched by the first click on the menu. */
const loadHandlers = lazy(() => import('./exportHandlers.ts'));

/**
 * The full toolbar's export menu (SVG, PNG, CSV, state files), in a chunk of its own: a figure
 * with the minimal toolbar never fetches it, and the code that writes the files comes with the
 * first click.
 */
export function addExportMenu(
  host: PartHost,
  box: HTMLElement,
  P: PartMessages,
): ExportMenu | null {
  const figure = host.figure;
  if (!figure) return null;
  return createExportMenu(
    box,
    () =>
      Promise.resolve(loadHandlers()).then(
        (m) =>
          m.exportHandlers(host.controller, figure, host.alert, host.strings, P, (s, note) =>
            host.load(s, null, note),
          ),
        (e: unknown) => {
          host.alert(host.strings.app.partFailed('export'));
          throw e;
        },
      ),
    P.exportMenu,
  );
}
