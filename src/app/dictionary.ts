import { STRINGS_JA as CONTROLS_JA } from '../view/controls.ja.ts';
import { STRINGS as CONTROLS } from '../view/controls.ts';
import { STRINGS_JA as DECAY_JA } from '../view/decayPlot.ja.ts';
import { STRINGS as DECAY } from '../view/decayPlot.ts';
import { STRINGS_JA as DIFFERENCES_JA } from '../view/differencesPlot.ja.ts';
import { STRINGS as DIFFERENCES } from '../view/differencesPlot.ts';
import { STRINGS_JA as ERRATA_JA } from '../view/errataPanel.ja.ts';
import { STRINGS as ERRATA } from '../view/errataPanel.ts';
import { STRINGS_JA as EXPORT_MENU_JA } from '../view/exportMenu.ja.ts';
import { STRINGS as EXPORT_MENU } from '../view/exportMenu.ts';
import { STRINGS_JA as EXPORT_SVG_JA } from '../view/exportSvg.ja.ts';
import { STRINGS as EXPORT_SVG } from '../view/exportSvg.ts';
import { STRINGS_JA as FIGURE_JA } from '../view/figure.ja.ts';
import { STRINGS as FIGURE } from '../view/figure.ts';
import { STRINGS_JA as FINDINGS_PANEL_JA } from '../view/findingsPanel.ja.ts';
import { STRINGS as FINDINGS_PANEL } from '../view/findingsPanel.ts';
import { STRINGS_JA as LEGEND_JA } from '../view/legend.ja.ts';
import { STRINGS as LEGEND } from '../view/legend.ts';
import { STRINGS_JA as TABLES_JA } from '../view/tables.ja.ts';
import { STRINGS as TABLES } from '../view/tables.ts';
import { STRINGS_JA as ANNOUNCE_JA } from './announce.ja.ts';
import { STRINGS as ANNOUNCE } from './announce.ts';
import { STRINGS_JA as CONTROLLER_JA } from './controller.ja.ts';
import { STRINGS as CONTROLLER } from './controller.ts';
import { STRINGS_JA as FINDINGS_JA } from './findings.ja.ts';
import { STRINGS as FINDINGS } from './findings.ts';
import { STRINGS_JA as LINK_JA } from './hash.ja.ts';
import { STRINGS as LINK } from './hash.ts';
import type { Lang } from './i18n.ts';
import { STRINGS_JA as PANELS_JA } from './panels.ja.ts';
import { STRINGS as PANELS } from './panels.ts';
import { STRINGS_JA as PLAIN_STATE_JA } from './plainState.ja.ts';
import { STRINGS as PLAIN_STATE } from './plainState.ts';
import { STRINGS_JA as PRESETS_JA } from './presets.ja.ts';
import { STRINGS as PRESETS } from './presets.ts';

// The entry points (app.ts, page.ts, KnotShiftDemo.ts) pick their own few strings: listing them
// here would make this module import its importers.
const EN = {
  figure: FIGURE,
  tables: TABLES,
  controls: CONTROLS,
  legend: LEGEND,
  decayPlot: DECAY,
  differencesPlot: DIFFERENCES,
  findingsPanel: FINDINGS_PANEL,
  errataPanel: ERRATA,
  announce: ANNOUNCE,
  findings: FINDINGS,
  controller: CONTROLLER,
  hash: LINK,
  plainState: PLAIN_STATE,
  panels: PANELS,
  presets: PRESETS,
  exportMenu: EXPORT_MENU,
  exportSvg: EXPORT_SVG,
};

/** The strings of every part of the widget in one language, by module name. */
export type Dictionary = typeof EN;

const JA: Dictionary = {
  figure: FIGURE_JA,
  tables: TABLES_JA,
  controls: CONTROLS_JA,
  legend: LEGEND_JA,
  decayPlot: DECAY_JA,
  differencesPlot: DIFFERENCES_JA,
  findingsPanel: FINDINGS_PANEL_JA,
  errataPanel: ERRATA_JA,
  announce: ANNOUNCE_JA,
  findings: FINDINGS_JA,
  controller: CONTROLLER_JA,
  hash: LINK_JA,
  plainState: PLAIN_STATE_JA,
  panels: PANELS_JA,
  presets: PRESETS_JA,
  exportMenu: EXPORT_MENU_JA,
  exportSvg: EXPORT_SVG_JA,
};

/** Both dictionaries, by language (the i18n test walks them side by side). */
export const DICTIONARIES: Readonly<Record<Lang, Dictionary>> = { en: EN, ja: JA };

/** The widget's strings in `lang`. */
export function dictionary(lang: Lang): Dictionary {
  return DICTIONARIES[lang];
}
