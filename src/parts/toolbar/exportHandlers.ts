import { tablesCsv } from '../../formats/csv.ts';
import { parseStateJson, stateToJson } from '../../formats/stateFile.ts';
import type { Messages, PartMessages } from '../../i18n/index.ts';
import type { Controller } from '../../model/controller.ts';
import { doubledEnds } from '../../model/doubledEnds.ts';
import { unsolvable } from '../../model/model.ts';
import type { AppState } from '../../model/state.ts';
import { compareOf } from '../../model/state.ts';
import type { ExportHandlers } from '../../view/export/menu.ts';
import { exportPng } from '../../view/export/png.ts';
import { exportSvg } from '../../view/export/svg.ts';
import type { Figure } from '../../view/figure/figure.ts';
import { legendEntries } from '../../view/panels/legendEntries.ts';
import { measure } from '../../view/steps.ts';

/**
 * What the export menu does in a mounted widget: the figure as SVG or PNG, the tables as CSV, the
 * state as JSON, and loading a state file back (an invalid one is explained and changes nothing).
 */
export function exportHandlers(
  controller: Controller,
  figure: Figure,
  alert: (text: string) => void,
  strings: Messages,
  parts: PartMessages,
  load: (state: AppState, note: string | null) => void,
): ExportHandlers {
  // The fitted view, whatever the person's zoom, so a saved figure shows the whole curve; it
  // carries the key the legend panel shows (the same entries and colours) and a caption.
  const svg = (caption = '') =>
    figure.fitted((el) =>
      exportSvg(el, controller.state, {
        strings: parts.exportSvg,
        legend: legendEntries(
          strings.legend,
          compareOf(controller.state),
          doubledEnds(controller.model),
        ),
        caption,
      }),
    );
  return {
    svg,
    png: (caption = '') => exportPng(svg(caption), figure.element.ownerDocument, parts.exportPng),
    csv: () => tablesCsv(controller.model),
    json: () => stateToJson(controller.state),
    load: (text) => {
      const win = figure.element.ownerDocument.defaultView ?? window;
      const start = win.performance.now();
      const parsed = parseStateJson(text, parts.stateFile);
      // Readable is not enough: the curve must also solve (checked in a few ms).
      const problem = parsed.ok ? unsolvable(parsed.state) : null;
      measure(win, 'parse', start);
      if (!parsed.ok) {
        alert(parts.exportMenu.loadFailed(parsed.error));
        return false;
      }
      alert('');
      // The controller refuses it at once, saying why, and keeps the figure.
      if (problem) return controller.setState(parsed.state);
      // A big file is solved and drawn in a later task, after a "Loading…" status (issue 15); a
      // key the file gave and the reader left out is said once it is shown.
      load(parsed.state, parsed.note);
      return true;
    },
    error: (message) => alert(message),
    status: (message) => controller.notify('status', message),
  };
}
