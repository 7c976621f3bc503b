import { formatLink } from '../formats/link.ts';
import { ALL_PANELS, type Panel } from '../formats/panels.ts';
import type { Toolbar } from '../formats/toolbar.ts';
import { messages } from '../i18n/index.ts';
import type { Lang } from '../i18n/lang.ts';
import { describeMove } from '../model/announce.ts';
import { MAX_KNOTS, MAX_LINK, STEP_KNOTS } from '../model/limits.ts';
import { measuredDifferences, measuredMultipliers } from '../model/measured.ts';
import { hasMove } from '../model/model.ts';
import { type PresetId, presets } from '../model/presets.ts';
import { type AppState, cloneState, compareOf, sameState } from '../model/state.ts';
import { createExportMenu } from '../view/export/menu.ts';
import { Figure } from '../view/figure/figure.ts';
import { fitViewButton } from '../view/figure/zoom.ts';
import { buildLayout } from '../view/layout.ts';
import { focusOverflowingMath } from '../view/math.ts';
import { EndsView } from '../view/panels/endsView.ts';
import { createErrataPanel } from '../view/panels/errataPanel.ts';
import { createFindingsPanel } from '../view/panels/findingsPanel.ts';
import { Legend } from '../view/panels/legend.ts';
import { Tables } from '../view/panels/tables.ts';
import { createDecayPlot } from '../view/plots/decayPlot.ts';
import { createDifferencesPlot } from '../view/plots/differencesPlot.ts';
import { decayIndices, differencesIndices } from '../view/plots/plotFrame.ts';
import { Controls } from '../view/toolbar/controls.ts';
import { linkUrl } from './address.ts';
import { Controller } from './controller.ts';
import { exportHandlers } from './exportHandlers.ts';
import type { ExtrasFactory } from './extras.ts';
import { knotKeyHandler, shortcutHandler } from './keys.ts';
import { endShiftOnLeave, Listeners } from './listeners.ts';
import { presetOfCurve } from './presetName.ts';
import { readonlyWords } from './readonlyWords.ts';
import { Redraw } from './redraw.ts';
import { later, measure } from './steps.ts';

/** Options of a mounted widget. */
export interface MountOptions {
  /** Called after every completed change with the new state (the page writes it to the URL). */
  onState?(state: AppState): void;
  /** Also take Ctrl+Z / Ctrl+Shift+Z when nothing is focused (the page, not an embedded widget). */
  pageShortcuts?: boolean;
  /** The preset the state came from, if any (shown in the menu until the first edit). */
  preset?: string | null;
  /** Which parts to show (default: all). */
  panels?: ReadonlySet<Panel>;
  /** Show the state only: no dragging, no keys, no toolbar (whatever `toolbar` says). */
  readonly?: boolean;
  /**
   * How much toolbar: every control (`full`), Reset, Undo, Redo and ΔQ arrows (`minimal`), or none.
   * Default: `minimal` when the figure is the only panel, else `full`.
   */
  toolbar?: Toolbar;
  /** Offer "Copy link" (the page, whose URL holds the state; default true). */
  copyLink?: boolean;
  /** The language of every string, label and announcement (default English). */
  lang?: Lang;
  /** Called after every full render with its time in ms and the knot count (the page keeps it). */
  onDrawn?(ms: number, knots: number): void;
  /** Start in presentation mode: the figure full width and larger, large text, compact toolbar. */
  present?: boolean;
  /** Called when the person turns presentation mode on or off (button, Escape). */
  onPresent?(on: boolean): void;
  /** Show the tables' paper columns (printed, from printed Table 1, formula); default off. */
  checkPaper?: boolean;
  /** Called when the person turns "check the paper" on or off (the page remembers it). */
  onCheckPaper?(on: boolean): void;
  /** Page-only parts (the teaching page's, issue 12), built after the widget's own. */
  extras?: ExtrasFactory;
}

/** A mounted knotshift widget: the figure, its toolbar and its live tables. */
export interface Mounted {
  controller: Controller;
  /** Shows an error in the widget's alert region (empty text clears it). */
  alert(text: string): void;
  /** The current state as a link (without '#'). */
  link(): string;
  /**
   * Sets a valid state from outside (a link, a file, a message): at once, or, from STEP_KNOTS
   * knots, in a later task after a "Loading n knots…" status, so the task that read the input
   * does not also solve and draw it (issue 15). A newer load replaces one still waiting. `preset`
   * is the preset it names (for the Example menu).
   */
  load(state: AppState, preset?: string | null): void;
  /** The state a load is waiting to show, else null. */
  readonly loading: AppState | null;
  /** Turns presentation mode on or off (from outside: an attribute, the URL). */
  setPresent(on: boolean): void;
  /** Removes the widget and every listener it added outside its root. */
  destroy(): void;
}

/** Builds the widget into `root` and wires pointer, keyboard and toolbar to one Controller. */
export function mountApp(
  root: HTMLElement,
  initial: AppState,
  options: MountOptions = {},
): Mounted {
  const lang = options.lang ?? 'en';
  const doc = root.ownerDocument;
  const win = doc.defaultView ?? window;
  const readonly = options.readonly ?? false;
  const D = readonly ? readonlyWords(messages(lang)) : messages(lang);
  const solveStart = win.performance.now();
  const controller = new Controller(initial, D.controller);
  measure(win, 'solve', solveStart);
  const panels = options.panels ?? new Set(ALL_PANELS);
  const onlyFigure = panels.size === 1 && panels.has('figure');
  const toolbar = readonly ? 'none' : (options.toolbar ?? (onlyFigure ? 'minimal' : 'full'));
  const L = buildLayout(root, panels, toolbar !== 'none');
  // Screen readers and the :lang() rules pick the voice and the line breaking from this.
  root.lang = lang;
  const on = new Listeners();
  // Which formulas overflow (and so get a tab stop) needs a layout: read in the next frame, where
  // the browser lays out anyway, not forced in the task that rendered (100,000 knots: ~0.6 s).
  let mathFrame = 0;
  const checkMath = () => {
    if (mathFrame) return;
    mathFrame = win.requestAnimationFrame(() => {
      mathFrame = 0;
      focusOverflowingMath(L.lower);
    });
  };
  on.add(() => win.cancelAnimationFrame(mathFrame));
  let presetId = presetOfCurve(initial, options.preset ?? null);
  let arrows = false;
  // The figure's layers (the toolbar's Layers menu), kept across renders like `arrows`.
  const layers = { polygons: true, labels: true, 'q-labels': true, band: true, before: true };
  let lastState = cloneState(controller.state);

  const clearAlert = () => {
    L.alert.textContent = '';
  };
  const figure = L.figure
    ? new Figure(
        L.figure,
        {
          shifting: () => controller.shifting,
          shiftStart: (k) => {
            clearAlert();
            controller.beginShift(k);
            // The numbers come on release (render); until then the words say what is going on.
            L.live.textContent =
              controller.model.mode === 'control'
                ? D.announce.controlMoving(k)
                : D.announce.moving(k);
          },
          // The figure reports only the shifting knot's moves (it asks `shifting` first).
          shift: (_k, dx, dy) => controller.shiftBy(dx, dy),
          shiftEnd: () => controller.endShift(),
          focusKnot: (k) => {
            if (controller.selected !== k) {
              controller.selected = k;
              render();
              figure?.focusKnot(k);
            }
          },
          keydown: (k, event) => onKnotKey(k, event),
          insert: (segment, t) => controller.insertOnSegment(segment, t),
        },
        D.figure,
      )
    : null;
  const legend = L.legend ? new Legend(L.legend, D.legend) : null;
  const tables =
    L.table1 || L.table2
      ? new Tables(L.table1, L.table2, D.tables, {
          checkPaper: options.checkPaper ?? false,
          onCheckPaper: (on) => options.onCheckPaper?.(on),
        })
      : null;
  // The three end conditions side by side, under Table 1 (in its section).
  const endsView = L.table1 ? new EndsView(L.table1.parentElement ?? L.table1, D.ends) : null;
  const decayPlot = L.decay ? createDecayPlot(L.decay, D.decayPlot) : null;
  const differencesPlot = L.differences
    ? createDifferencesPlot(L.differences, D.differencesPlot)
    : null;
  const findingsPanel = L.findings
    ? createFindingsPanel(L.findings, D.findingsPanel, D.findings)
    : null;
  const errataPanel = L.errata ? createErrataPanel(L.errata, D.errataPanel) : null;
  const labelled = presets.map((p) => ({
    id: p.id,
    label: D.presets[p.id as PresetId] ?? p.label,
    stress: p.stress ?? false,
  }));
  const controls = L.toolbar
    ? new Controls(
        L.toolbar,
        labelled,
        {
          preset: (id) => {
            figure?.fitView(false); // a new figure is fitted, whatever the last one's scales
            if (controller.loadPreset(id)) presetId = id;
            render();
          },
          curve: (c) => controller.setCurve(c) || updateControls(),
          end: (e) => controller.setEnd(e) || updateControls(),
          compare: (c) => controller.setCompare(c),
          knotCount: (n) => controller.setKnotCount(n),
          addKnot: (where) => controller.addKnot(where),
          removeKnot: () => controller.removeSelected(),
          commit: () => controller.commit(),
          reset: () => controller.reset(),
          undo: () => {
            controller.undo();
            figure?.fitIfAway();
          },
          redo: () => {
            controller.redo();
            figure?.fitIfAway();
          },
          copyLink: () => void copyLink(),
          arrows: (on) => {
            arrows = on;
            render();
          },
          fitView: () => figure?.fitView(),
          mode: (m) => controller.setMode(m),
          layer: (name, on) => {
            if (name === 'arrows') arrows = on;
            else layers[name] = on;
            render();
          },
        },
        D.controls,
        toolbar === 'minimal',
      )
    : null;

  if (options.copyLink === false) controls?.hide('copy-link');
  // No toolbar (read-only): Fit view under the figure, since zoom and pan are not edits.
  if (figure && L.figure && !controls)
    fitViewButton(L.figure, D.controls.fitView, D.controls.fitViewHelp, () => figure.fitView());

  // Presentation mode: a class on the root (app.css: sizes from CSS variables) and a figure drawn
  // at 1/scale of its box's width, then stretched to it, so labels, marks and lines grow alike.
  let present = false;
  const figureScale = (): number => {
    if (!present) return 1;
    // Read on the figure's box: a phone's column sets a smaller scale there (app.css).
    const box = L.figure ?? root;
    const v = Number.parseFloat(win.getComputedStyle(box).getPropertyValue('--_present-scale'));
    return Number.isFinite(v) && v >= 1 ? v : 1;
  };
  const resizeFigure = () => {
    if (figure && L.figure) figure.resize((L.figure.clientWidth || 600) / figureScale());
  };
  function setPresent(on: boolean, byPerson = false): void {
    if (on === present) return;
    present = on;
    root.classList.toggle('ks-present', on);
    resizeFigure();
    if (byPerson) options.onPresent?.(on);
  }
  const alert = (text: string) => {
    L.alert.textContent = text;
  };
  const exportMenu =
    L.toolbar && figure && toolbar === 'full'
      ? createExportMenu(
          L.toolbar.querySelector<HTMLElement>('.ks-toolbar') ?? L.toolbar,
          exportHandlers(controller, figure, alert, D, (s) => load(s)),
          D.exportMenu,
        )
      : null;
  const extras =
    options.extras?.({
      controller,
      figure,
      layout: L,
      lang,
      win,
      select: (k) => {
        controller.selected = k;
        render();
      },
      load: (state, preset) => load(state, preset),
    }) ?? null;
  // Every part, so destroy removes each (and what it listens to) before the root is emptied.
  for (const part of [
    figure,
    legend,
    tables,
    endsView,
    decayPlot,
    differencesPlot,
    findingsPanel,
    errataPanel,
    controls,
    exportMenu,
    extras,
  ])
    if (part) on.add(() => part.destroy());

  /** The decay and difference plots; cheap when only the measured values changed (a drag frame). */
  function drawPlots(): void {
    const m = controller.model;
    if (m.k === null || !m.exact) {
      decayPlot?.update(null);
      differencesPlot?.update(null);
      return;
    }
    const base = { curve: m.curve, n: m.n, k: m.k };
    // Measured values only where the plots show them (an O(n) pass would dominate a drag frame).
    decayPlot?.update({
      ...base,
      exact: m.exact.m,
      paper: m.paper?.m ?? null,
      measured: measuredMultipliers(m, decayIndices(m.curve, m.n, m.k)),
    });
    differencesPlot?.update({
      ...base,
      first: m.first,
      exact: m.exact.D,
      measured: measuredDifferences(m, differencesIndices(m.curve, m.first, m.exact.D.length, m.k)),
    });
  }

  /** render(), timed for onDrawn. */
  function renderTimed(): number {
    const start = win.performance.now();
    render();
    const ms = win.performance.now() - start;
    options.onDrawn?.(ms, controller.model.knotsBefore.length / 2);
    return start;
  }

  /** The toolbar shows the current state (also after a refused choice, which changed nothing). */
  function updateControls(): void {
    const m = controller.model;
    controls?.update(
      {
        curve: m.curve,
        knotCount: m.knotsBefore.length / 2,
        minKnots: controller.fewest,
        end: controller.state.end,
        compare: controller.state.compare,
        mode: m.mode,
        maxKnots: MAX_KNOTS,
        hasMove: hasMove(m),
        canUndo: controller.canUndo,
        canRedo: controller.canRedo,
        selected: controller.selected,
        layers: { ...layers, arrows },
      },
      presetId,
    );
  }

  let drawn = false;
  function render(): void {
    drawn = true;
    const m = controller.model;
    const compare = compareOf(controller.state);
    legend?.setCompare(compare);
    tables?.setCompare(compare);
    figure?.render(m, controller.selected, {
      compare,
      arrows,
      labels: layers.labels,
      qLabels: layers['q-labels'],
      polygons: layers.polygons,
      band: layers.band,
      before: layers.before,
      readonly,
    });
    tables?.render(m);
    endsView?.render(m);
    drawPlots();
    findingsPanel?.update(
      m.curve,
      m.n,
      m.k,
      m.mode === 'control' ? describeMove(m, D.announce) : null,
      m.end,
    );
    checkMath();
    const k = controller.shifting;
    L.live.textContent =
      k === null
        ? describeMove(m, D.announce)
        : m.mode === 'control'
          ? D.announce.controlMoving(k)
          : D.announce.moving(k);
    updateControls();
    extras?.render();
  }

  const redraw = new Redraw(
    win,
    {
      full() {
        const changed = controller.shifting === null && !sameState(lastState, controller.state);
        if (changed) presetId = presetOfCurve(controller.state, presetId);
        renderTimed();
        if (changed) {
          lastState = cloneState(controller.state);
          options.onState?.(controller.state);
        }
      },
      frame(from, count) {
        figure?.update(controller.model, from, count);
        tables?.updateMeasured(controller.model);
        drawPlots();
        extras?.frame();
        // The live region speaks when the gesture ends (render), not on every frame.
      },
    },
    () => controller.model.n + 1,
  );
  on.add(() => redraw.cancel());
  controller.onChange((c) => redraw.change(c));
  controller.onNotice((n) => {
    if (n.kind === 'error') L.alert.textContent = n.text;
    else {
      clearAlert();
      L.status.textContent = n.text;
    }
  });

  const onKnotKey = knotKeyHandler(controller, (k) => figure?.focusKnot(k), clearAlert);
  const onShortcut = shortcutHandler(controller, () => figure?.fitIfAway());
  if (!readonly) {
    on.listen(root, 'keydown', (e) => onShortcut(e as KeyboardEvent));
    // On the teaching page the widget is the page: shortcuts also work with nothing focused.
    if (options.pageShortcuts) {
      on.listen(doc, 'keydown', (e) => {
        if (e.target === doc.body || e.target === doc.documentElement)
          onShortcut(e as KeyboardEvent);
      });
    }
  }

  if (figure && L.figure) {
    const box = L.figure;
    // The figure's box, not its svg: during a drag knot-{k} is the overlay's copy, beside the svg.
    endShiftOnLeave(on, box, () => controller.endShift());
    on.resize(box, resizeFigure, true);
  }
  setPresent(options.present ?? false);
  // Escape leaves presentation mode (on a knot it resets the move, and goes no further).
  on.listen(options.pageShortcuts ? doc : root, 'keydown', (e) => {
    const key = e as KeyboardEvent;
    // Not an Escape that closes something else: the Share dialog, a text field, the Layers menu.
    const from = key.target as Element | null;
    if (from?.closest?.('dialog, input, textarea, select, details')) return;
    if (present && key.key === 'Escape' && !key.defaultPrevented) setPresent(false, true);
  });
  on.resize(L.lower, checkMath);
  // The whole first render of the widget: figure, tables, plots and panels. From STEP_KNOTS
  // knots in a later task, so the task that solved the curve does not also draw it (issue 15:
  // solve and draw of 100,000 knots in one task came near its one-second budget).
  const firstRender = () => {
    if (!drawn) measure(win, 'draw', renderTimed());
  };
  if (initial.knots.length / 2 < STEP_KNOTS) firstRender();
  else {
    const text = D.app.loading(initial.knots.length / 2);
    L.status.textContent = text;
    on.add(
      later(win, () => {
        firstRender();
        if (L.status.textContent === text) L.status.textContent = '';
      }),
    );
  }

  let loading: { state: AppState; cancel: () => void } | null = null;
  on.add(() => loading?.cancel());
  function load(state: AppState, preset: string | null = null): void {
    loading?.cancel();
    loading = null;
    // The preset it names shows in the Example menu from the first render of the new state.
    const apply = () => {
      const previous = presetId;
      presetId = preset;
      figure?.fitView(false); // a new figure is fitted, whatever the last one's scales
      if (!controller.setState(state)) presetId = previous;
    };
    const knots = state.knots.length / 2;
    if (knots < STEP_KNOTS) {
      apply();
      return;
    }
    const text = D.app.loading(knots);
    controller.notify('status', text);
    const cancel = later(win, () => {
      loading = null;
      apply();
      // The status said "Loading…"; unless the load said something else since, it is done.
      if (L.status.textContent === text) L.status.textContent = '';
    });
    loading = { state, cancel };
  }

  async function copyLink(): Promise<void> {
    const url = linkUrl(win, formatLink(controller.state));
    if ('tooLong' in url) {
      controller.notify('status', D.app.linkTooLong(url.tooLong, MAX_LINK));
      return;
    }
    const href = url.href;
    try {
      await win.navigator.clipboard.writeText(href);
      controller.notify('status', D.app.copied);
    } catch {
      controller.notify('status', D.app.copyThis(href));
    }
  }

  return {
    controller,
    alert,
    link: () => formatLink(controller.state),
    load,
    get loading() {
      return loading?.state ?? null;
    },
    setPresent: (on) => setPresent(on),
    destroy: () => {
      on.dispose();
      root.replaceChildren();
    },
  };
}
