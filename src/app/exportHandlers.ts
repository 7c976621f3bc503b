import type { ExportHandlers, STRINGS as MENU } from '../view/exportMenu.ts';
import { exportPng } from '../view/exportPng.ts';
import { exportSvg, type STRINGS as SVG } from '../view/exportSvg.ts';
import type { Figure } from '../view/figure.ts';
import type { Controller } from './controller.ts';
import { parseStateJson, stateToJson, tablesCsv } from './exportData.ts';

/**
 * What the export menu does in a mounted widget: the figure as SVG or PNG, the tables as CSV, the
 * state as JSON, and loading a state file back (an invalid one is explained and changes nothing).
 */
export function exportHandlers(
  controller: Controller,
  figure: Figure,
  alert: (text: string) => void,
  strings: { menu: typeof MENU; svg: typeof SVG },
): ExportHandlers {
  const svg = () => exportSvg(figure.element, controller.state, { strings: strings.svg });
  return {
    svg,
    png: () => exportPng(svg()),
    csv: () => tablesCsv(controller.model),
    json: () => stateToJson(controller.state),
    load: (text) => {
      const parsed = parseStateJson(text);
      if (!parsed.ok) {
        alert(strings.menu.loadFailed(parsed.error));
        return false;
      }
      alert('');
      return controller.setState(parsed.state);
    },
    error: (message) => alert(message),
  };
}
