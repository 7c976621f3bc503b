/** The widget's containers; those of panels not chosen are null. */
export interface Layout {
  toolbar: HTMLElement | null;
  alert: HTMLElement;
  status: HTMLElement;
  figure: HTMLElement | null;
  /** Over the figure, with a toolbar: the line that says what to do and the figure's own bar. */
  figureBar: HTMLElement | null;
  live: HTMLElement;
  legend: HTMLElement | null;
  table1: HTMLElement | null;
  table2: HTMLElement | null;
  decay: HTMLElement | null;
  differences: HTMLElement | null;
  findings: HTMLElement | null;
  errata: HTMLElement | null;
  lower: HTMLElement;
  /** The panel ids the host chose. */
  chosen: ReadonlySet<string>;
  /** Every chosen panel's container by its id (the toolbar's as `toolbar`). */
  slots: ReadonlyMap<string, HTMLElement>;
}

/** The teaching panels (issue 27 added the degrees' comparison), in the order their sections stand under the plots. */
const TEACH_SLOTS = ['exercise', 'why', 'influence', 'degrees'];

/**
 * Builds the widget's skeleton into `root`: toolbar, alerts, figure (with its caption and the
 * status line) and tables side by side, plots, findings and errata below. Each part carries a `part` name so a host page can style it
 * through `::part()` when the widget lives in a shadow root.
 */
export function buildLayout(
  root: HTMLElement,
  panels: ReadonlySet<string>,
  toolbar: boolean,
): Layout {
  const doc = root.ownerDocument;
  const el = (tag: string, cls: string, part?: string) => {
    const e = doc.createElement(tag);
    e.className = cls;
    if (part) e.setAttribute('part', part);
    return e;
  };
  const has = (p: string) => panels.has(p);
  root.classList.add('ks-app');
  const bar = toolbar && has('figure') ? el('div', 'ks-toolbar-box', 'toolbar') : null;
  const alert = el('div', 'ks-alert', 'alert');
  alert.setAttribute('role', 'alert');
  alert.setAttribute('data-testid', 'alert');
  const status = el('p', 'ks-status');
  status.setAttribute('role', 'status');
  status.setAttribute('data-testid', 'status');
  const main = el('div', 'ks-main');
  const live = el('p', 'ks-live');
  live.setAttribute('aria-live', 'polite');
  live.setAttribute('data-testid', 'announce');
  let figure: HTMLElement | null = null;
  let figureBar: HTMLElement | null = null;
  let legend: HTMLElement | null = null;
  if (has('figure')) {
    const panel = el('section', 'ks-figure-panel', 'figure');
    figure = el('div', 'ks-figure-box');
    legend = el('div', 'ks-legend-box', 'legend');
    // The status line under the caption, not above the figure: a sentence that appears as a
    // gesture starts ("Kept the move of knot 6…") and wraps must not push the figure down under
    // the finger (on a phone it did, by a line, mid-drag).
    // The figure and the sentences under it stay in view together while the parts beside or
    // below it are read (issue 22): this box is sticky (app.css), the legend scrolls on.
    const stick = el('div', 'ks-figure-stick');
    if (bar) {
      figureBar = el('div', 'ks-figure-tools', 'figure-tools');
      stick.append(figureBar);
    }
    stick.append(figure, live, status);
    panel.append(stick, legend);
    main.append(panel);
  }
  const table1 = has('table1') ? el('div', 'ks-table-box', 'table1') : null;
  const table2 = has('table2') ? el('div', 'ks-table-box', 'table2') : null;
  if (table1 || table2) {
    const tables = el('section', 'ks-tables');
    tables.append(...[table1, table2].filter((t): t is HTMLElement => t !== null));
    main.append(tables);
  }
  const lower = el('div', 'ks-lower');
  const decay = has('decay') ? el('div', 'ks-plot-slot', 'decay') : null;
  const differences = has('differences') ? el('div', 'ks-plot-slot', 'differences') : null;
  const hasTables = table1 !== null || table2 !== null;
  if (decay || differences) {
    const plots = el('section', decay && differences ? 'ks-plots' : 'ks-plots ks-plots-single');
    plots.append(...[decay, differences].filter((t): t is HTMLElement => t !== null));
    // Beside a figure without tables the plots take the tables' column (stacked), so the right
    // half is not left empty; otherwise they go below.
    if (figure && !hasTables) {
      plots.classList.add('ks-plots-beside');
      main.append(plots);
    } else lower.append(plots);
  }
  // One column where one part is shown: a lone figure or lone tables take the whole width.
  if (main.children.length < 2) main.classList.add('ks-main-single');
  // The teaching sections, each in a slot of its own, between the plots and the findings.
  const teach = TEACH_SLOTS.filter(has).map((name) => {
    const slot = el('section', `ks-teach-slot ks-teach-${name}`, name);
    return [name, slot] as const;
  });
  if (teach.length) {
    const box = el('div', 'ks-teach');
    box.append(...teach.map(([, slot]) => slot));
    lower.append(box);
  }
  const findings = has('findings') ? el('section', 'ks-findings-slot', 'findings') : null;
  const errata = has('errata') ? el('section', 'ks-errata-slot', 'errata') : null;
  lower.append(...[findings, errata].filter((t): t is HTMLElement => t !== null));
  if (!findings || !errata) lower.classList.add('ks-lower-single');
  // Main and lower in one box: from 980 px the figure takes its left column for the whole
  // widget's height and the tables, plots and teaching parts stand beside it (app.css).
  const body = el('div', 'ks-body');
  body.append(main, lower);
  if (figure && (main.children.length > 1 || lower.children.length > 0))
    body.classList.add('ks-follow');
  root.append(...[bar, alert, body].filter((t): t is HTMLElement => t !== null));
  // Without the figure the live description and the status still say what the numbers are about.
  if (!figure) main.prepend(live, status);
  const slots = new Map<string, HTMLElement>(teach);
  for (const [name, slot] of Object.entries({
    toolbar: bar,
    figure,
    table1,
    table2,
    decay,
    differences,
    findings,
    errata,
  }))
    if (slot) slots.set(name, slot);
  return {
    chosen: panels,
    slots,
    toolbar: bar,
    alert,
    status,
    figure,
    figureBar,
    live,
    legend,
    table1,
    table2,
    decay,
    differences,
    findings,
    errata,
    lower,
  };
}
