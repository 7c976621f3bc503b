import type { PartMessages } from '../../i18n/index.ts';
import { createExportMenu, type ExportMenu } from '../../view/export/menu.ts';
import type { PartHost } from '../part.ts';
import { exportHandlers } from './exportHandlers.ts';

/**
 * The full toolbar's export menu (SVG, PNG, CSV, state files), in a chunk of its own: a figure
 * with the minimal toolbar never fetches it.
 */
export function addExportMenu(
  host: PartHost,
  box: HTMLElement,
  P: PartMessages,
): ExportMenu | null {
  const figure = host.figure;
  if (!figure) return null;
  return createExportMenu(
    box.querySelector<HTMLElement>('.ks-toolbar') ?? box,
    exportHandlers(host.controller, figure, host.alert, host.strings, P, (s) => host.load(s)),
    P.exportMenu,
  );
}
