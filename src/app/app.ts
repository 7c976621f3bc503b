import '../view/style.css';
import { minKnots } from '../spline/index.ts';
import { Controls } from '../view/controls.ts';
import { createDecayPlot } from '../view/decayPlot.ts';
import { createDifferencesPlot } from '../view/differencesPlot.ts';
import { createErrataPanel } from '../view/errataPanel.ts';
import { Figure } from '../view/figure.ts';
import { createFindingsPanel } from '../view/findingsPanel.ts';
import { Legend } from '../view/legend.ts';
import { focusOverflowingMath } from '../view/math.ts';
import { Tables } from '../view/tables.ts';
import { describeMove } from './announce.ts';
import { type Change, Controller } from './controller.ts';
import { formatLink } from './hash.ts';
import { MAX_KNOTS } from './limits.ts';
import { measuredDifferences, measuredMultipliers } from './model.ts';
import { presets } from './presets.ts';
import { type AppState, cloneState, sameState } from './state.ts';

/** Options of a mounted widget. */
export interface MountOptions {
  /** Called after every completed change with the new state (the page writes it to the URL). */
  onState?(state: AppState): void;
  /** Also take Ctrl+Z / Ctrl+Shift+Z when nothing is focused (the page, not an embedded widget). */
  pageShortcuts?: boolean;
  /** The preset the state came from, if any (shown in the menu until the first edit). */
  preset?: string | null;
}

/** A mounted knotshift widget: the figure, its toolbar and its live tables. */
export interface Mounted {
  controller: Controller;
  /** Shows an error in the widget's alert region. */
  alert(text: string): void;
  /** The current state as a link (without '#'). */
  link(): string;
}

const STEP = 1;
const BIG_STEP = 10;

/** Builds the widget into `root` and wires pointer, keyboard and toolbar to one Controller. */
export function mountApp(
  root: HTMLElement,
  initial: AppState,
  options: MountOptions = {},
): Mounted {
  const controller = new Controller(initial);
  let presetId = options.preset ?? null;
  let arrows = false;
  let loadingPreset = false;
  let lastState = cloneState(controller.state);
  const doc = root.ownerDocument;

  root.classList.add('ks-app');
  const toolbar = doc.createElement('div');
  const alertBox = doc.createElement('div');
  alertBox.className = 'ks-alert';
  alertBox.setAttribute('role', 'alert');
  alertBox.setAttribute('data-testid', 'alert');
  const main = doc.createElement('div');
  main.className = 'ks-main';
  const figurePanel = doc.createElement('section');
  figurePanel.className = 'ks-figure-panel';
  const figureBox = doc.createElement('div');
  figureBox.className = 'ks-figure-box';
  const live = doc.createElement('p');
  live.className = 'ks-live';
  live.setAttribute('aria-live', 'polite');
  live.setAttribute('data-testid', 'announce');
  const status = doc.createElement('p');
  status.className = 'ks-status';
  status.setAttribute('role', 'status');
  status.setAttribute('data-testid', 'status');
  const legendBox = doc.createElement('div');
  figurePanel.append(figureBox, live, legendBox);
  const tablesPanel = doc.createElement('section');
  tablesPanel.className = 'ks-tables';
  const t1 = doc.createElement('div');
  const t2 = doc.createElement('div');
  tablesPanel.append(t1, t2);
  main.append(figurePanel, tablesPanel);
  const lower = doc.createElement('div');
  lower.className = 'ks-lower';
  const plotsBox = doc.createElement('section');
  plotsBox.className = 'ks-plots';
  const findingsBox = doc.createElement('section');
  const errataBox = doc.createElement('section');
  lower.append(plotsBox, findingsBox, errataBox);
  root.append(toolbar, alertBox, status, main, lower);

  const figure = new Figure(figureBox, {
    dragStart: (k) => {
      clearAlert();
      controller.beginGesture(k);
    },
    dragMove: (k, dx, dy) => {
      if (controller.state.k === k) controller.dragBy(dx, dy);
    },
    dragEnd: () => controller.endGesture(),
    focusKnot: (k) => {
      if (controller.selected !== k) {
        controller.selected = k;
        render();
        figure.focusKnot(k);
      }
    },
    keydown: (k, event) => onKnotKey(k, event),
    insert: (segment, t) => controller.insertOnSegment(segment, t),
  });
  new Legend(legendBox);
  const tables = new Tables(t1, t2);
  const decayBox = doc.createElement('div');
  const differencesBox = doc.createElement('div');
  plotsBox.append(decayBox, differencesBox);
  const decayPlot = createDecayPlot(decayBox);
  const differencesPlot = createDifferencesPlot(differencesBox);
  const findingsPanel = createFindingsPanel(findingsBox);
  createErrataPanel(errataBox);
  const controls = new Controls(toolbar, presets, {
    preset: (id) => {
      loadingPreset = true;
      if (controller.loadPreset(id)) presetId = id;
      loadingPreset = false;
      render();
    },
    curve: (c) => controller.setCurve(c),
    knotCount: (n) => controller.setKnotCount(n),
    addKnot: (where) => controller.addKnot(where),
    removeKnot: () => controller.removeSelected(),
    commit: () => controller.commit(),
    reset: () => controller.reset(),
    undo: () => controller.undo(),
    redo: () => controller.redo(),
    copyLink: () => copyLink(),
    arrows: (on) => {
      arrows = on;
      render();
    },
  });

  /** The decay and difference plots; cheap when only the measured values changed (a drag frame). */
  function drawPlots(): void {
    const m = controller.model;
    if (m.k === null || !m.exact) {
      decayPlot.update(null);
      differencesPlot.update(null);
      return;
    }
    const base = { curve: m.curve, n: m.n, k: m.k };
    decayPlot.update({
      ...base,
      exact: m.exact.m,
      paper: m.paper?.m ?? null,
      measured: measuredMultipliers(m),
    });
    differencesPlot.update({
      ...base,
      first: m.first,
      exact: m.exact.D,
      measured: measuredDifferences(m),
    });
  }

  function clearAlert(): void {
    alertBox.textContent = '';
  }

  function render(): void {
    const m = controller.model;
    figure.render(m, controller.selected, { arrows, labels: true });
    tables.render(m);
    drawPlots();
    findingsPanel.update(m.curve, m.n, m.k);
    focusOverflowingMath(lower);
    live.textContent = describeMove(m);
    controls.update(
      {
        curve: m.curve,
        knotCount: m.knotsBefore.length / 2,
        minKnots: minKnots(m.curve),
        maxKnots: MAX_KNOTS,
        hasMove: m.k !== null && (m.d[0] !== 0 || m.d[1] !== 0),
        canUndo: controller.canUndo,
        canRedo: controller.canRedo,
        selected: controller.selected,
      },
      presetId,
    );
  }

  // Drag steps arrive faster than frames: apply them to the model at once (O(1) each), draw once a frame.
  let pending: { from: number; count: number } | null = null;
  let frame = 0;
  const win = doc.defaultView ?? window;
  function onChange(c: Change): void {
    if (c.kind === 'full') {
      if (frame) win.cancelAnimationFrame(frame);
      frame = 0;
      pending = null;
      const changed = !controller.dragging && !sameState(lastState, controller.state);
      if (changed && !loadingPreset) presetId = null;
      render();
      if (changed) {
        lastState = cloneState(controller.state);
        options.onState?.(controller.state);
      }
      return;
    }
    pending =
      pending && (pending.from !== c.from || pending.count !== c.count)
        ? { from: 0, count: controller.model.n + 1 }
        : { from: c.from, count: c.count };
    if (!frame) {
      frame = win.requestAnimationFrame(() => {
        frame = 0;
        if (!pending) return;
        figure.update(controller.model, pending.from, pending.count);
        tables.updateMeasured(controller.model);
        drawPlots();
        live.textContent = describeMove(controller.model);
        pending = null;
      });
    }
  }
  controller.onChange(onChange);
  controller.onNotice((n) => {
    if (n.kind === 'error') alertBox.textContent = n.text;
    else {
      clearAlert();
      status.textContent = n.text;
    }
  });

  function onKnotKey(k: number, event: KeyboardEvent): void {
    const step = event.shiftKey ? BIG_STEP : STEP;
    const moves: Record<string, [number, number]> = {
      ArrowLeft: [-step, 0],
      ArrowRight: [step, 0],
      ArrowUp: [0, step],
      ArrowDown: [0, -step],
    };
    const mv = moves[event.key];
    if (mv && !event.ctrlKey && !event.metaKey && !event.altKey) {
      event.preventDefault();
      clearAlert();
      controller.nudge(k, mv[0], mv[1]);
      figure.focusKnot(k);
    } else if (event.key === 'Enter') {
      event.preventDefault();
      controller.commit();
      figure.focusKnot(k);
    } else if (event.key === 'Escape') {
      event.preventDefault();
      controller.reset();
      figure.focusKnot(k);
    }
  }

  // Undo / redo anywhere in the widget, except where a text field has its own undo.
  function onShortcut(event: KeyboardEvent): void {
    const target = event.target as HTMLElement;
    if (target.closest?.('input, select, textarea')) return;
    if (!(event.ctrlKey || event.metaKey) || event.altKey) return;
    const key = event.key.toLowerCase();
    if (key === 'z' && !event.shiftKey) controller.undo();
    else if ((key === 'z' && event.shiftKey) || key === 'y') controller.redo();
    else return;
    event.preventDefault();
  }
  root.addEventListener('keydown', onShortcut);
  // On the teaching page the widget is the page: shortcuts also work with nothing focused.
  if (options.pageShortcuts) {
    doc.addEventListener('keydown', (event) => {
      if (event.target === doc.body || event.target === doc.documentElement) onShortcut(event);
    });
  }

  // A drag must end cleanly however the pointer goes away.
  figure.element.addEventListener('pointercancel', () => figure.cancelDrag());
  win.addEventListener('blur', () => figure.cancelDrag());
  doc.addEventListener('visibilitychange', () => {
    if (doc.visibilityState === 'hidden') figure.cancelDrag();
  });

  const resize = () => figure.resize(figureBox.clientWidth || 600);
  new ResizeObserver(resize).observe(figureBox);
  new ResizeObserver(() => focusOverflowingMath(lower)).observe(lower);
  resize();
  render();

  async function copyLink(): Promise<void> {
    const href = `${win.location.href.split('#')[0]}#${formatLink(controller.state)}`;
    try {
      await win.navigator.clipboard.writeText(href);
      controller.notify('status', 'Link copied.');
    } catch {
      controller.notify('status', `Copy this link: ${href}`);
    }
  }

  return {
    controller,
    alert: (text) => {
      alertBox.textContent = text;
    },
    link: () => formatLink(controller.state),
  };
}
