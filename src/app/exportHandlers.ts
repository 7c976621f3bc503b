import { tablesCsv } from '../formats/csv.ts';
import { parseStateJson, stateToJson } from '../formats/stateFile.ts';
import type { Messages } from '../i18n/index.ts';
import type { ExportHandlers } from '../view/export/menu.ts';
import { exportPng } from '../view/export/png.ts';
import { exportSvg } from '../view/export/svg.ts';
import type { Figure } from '../view/figure/figure.ts';
import type { Controller } from './controller.ts';

/**
 * What the export menu does in a mounted widget: the figure as SVG or PNG, the tables as CSV, the
 * state as JSON, and loading a state file back (an invalid one is explained and changes nothing).
 */
export function exportHandlers(
  controller: Controller,
  figure: Figure,
  alert: (text: string) => void,
  strings: Messages,
): ExportHandlers {
  const svg = () => exportSvg(figure.element, controller.state, { strings: strings.exportSvg });
  return {
    svg,
    png: () => exportPng(svg(), figure.element.ownerDocument, strings.exportPng),
    csv: () => tablesCsv(controller.model),
    json: () => stateToJson(controller.state),
    load: (text) => {
      const parsed = parseStateJson(text, strings.stateFile);
      if (!parsed.ok) {
        alert(strings.exportMenu.loadFailed(parsed.error));
        return false;
      }
      alert('');
      return controller.setState(parsed.state);
    },
    error: (message) => alert(message),
    status: (message) => controller.notify('status', message),
  };
}
