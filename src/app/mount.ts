import { formatLink } from '../formats/link.ts';
import type { Toolbar } from '../formats/toolbar.ts';
import { type Lang, messages } from '../i18n/index.ts';
import { describeMove } from '../model/announce.ts';
import { Controller } from '../model/controller.ts';
import { isBig, MAX_LINK } from '../model/limits.ts';
import { type AppState, cloneState, sameState } from '../model/state.ts';
import type { Display, PartHost, PartParams } from '../parts/part.ts';
import { DEFAULT_PANELS } from '../parts/registry.ts';
import { buildLayout } from '../view/layout.ts';
import { focusOverflowingMath } from '../view/mathFocus.ts';
import { later, measure } from '../view/steps.ts';
import { linkUrl } from './address.ts';
import { knotKeyHandler, shortcutHandler } from './keys.ts';
import { endShiftOnLeave, Listeners } from './listeners.ts';
import { buildParts } from './partList.ts';
import { presentation } from './present.ts';
import { presetOfCurve } from './presetName.ts';
import { readonlyWords } from './readonlyWords.ts';
import { Redraw } from './redraw.ts';

/** Options of a mounted widget. */
export interface MountOptions {
  /** Called after every completed change with the new state (the page writes it to the URL). */
  onState?(state: AppState): void;
  /** The widget is the page (the teaching page): its shortcuts work with nothing focused, and a part may arrange the page. */
  page?: boolean;
  /** The preset the state came from, if any (shown in the menu until the first edit). */
  preset?: string | null;
  /** Which panels to show, by id (default: DEFAULT_PANELS). */
  panels?: ReadonlySet<string>;
  /** Show the state only: no dragging, no keys, no toolbar (whatever `toolbar` says). */
  readonly?: boolean;
  /**
   * How much toolbar: every control (`full`), Reset, Undo, Redo and ΔQ arrows (`minimal`), or none.
   * Default: `minimal` when the figure is the only panel, else `full`.
   */
  toolbar?: Toolbar;
  /** Offer "Copy link" (the page, whose URL holds the state; default true). */
  copyLink?: boolean;
  /** The language of every string, label and announcement (default English; loaded already). */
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
  /** Where the parts stand at first: the why section's step, the exercise set. */
  params?: PartParams;
  /** A part moved (a step chosen, a set started): the page writes its link, the element its attributes. */
  onParams?(params: PartParams): void;
  /** Memory the parts keep across mountings of the same widget (an exercise set's score). */
  keep?: Map<string, unknown>;
}

/** A mounted knotshift widget: the figure, its toolbar and its parts. */
export interface Mounted {
  controller: Controller;
  /** Shows an error in the widget's alert region (empty text clears it). */
  alert(text: string): void;
  /** The current state as a link (without '#'). */
  link(): string;
  /**
   * Sets a valid state from outside (a link, a file, a message): at once, or, from STEP_KNOTS
   * knots, in a later task after a "Loading n knots…" status, so the task that read the input
   * does not also solve and draw it. A newer load replaces one still waiting. `preset` is the
   * preset it names (for the Example menu).
   */
  load(state: AppState, preset?: string | null): void;
  /** The state a load is waiting to show, else null. */
  readonly loading: AppState | null;
  /** Turns presentation mode on or off (from outside: an attribute, the URL). */
  setPresent(on: boolean): void;
  /** Moves the parts to new params (a hashchange, an attribute). */
  follow(params: Partial<PartParams>): void;
  /** Where the parts stand now. */
  readonly params: PartParams;
  /** Resolves once every chosen part is built (parts in chunks load after the mount). */
  readonly ready: Promise<void>;
  /** Removes the widget and every listener it added outside its root. */
  destroy(): void;
}

/** Builds the widget into `root`: its parts from the list, wired to one Controller. */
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
  const panels = options.panels ?? new Set(DEFAULT_PANELS);
  const onlyFigure = panels.size === 1 && panels.has('figure');
  const toolbar = readonly ? 'none' : (options.toolbar ?? (onlyFigure ? 'minimal' : 'full'));
  const L = buildLayout(root, panels, toolbar !== 'none');
  // Screen readers and the :lang() rules pick the voice and the line breaking from this.
  root.lang = lang;
  const on = new Listeners();
  const params: PartParams = { step: null, exercise: null, ...options.params };
  const display: Display = {
    arrows: false,
    layers: { polygons: true, labels: true, 'q-labels': true, band: true, before: true },
  };
  const alert = (text: string) => {
    L.alert.textContent = text;
  };
  const host: PartHost = {
    controller,
    figure: null,
    layout: L,
    lang,
    strings: D,
    readonly,
    win,
    params,
    setParams(patch) {
      Object.assign(params, patch);
      options.onParams?.({ ...params });
    },
    select(k) {
      controller.selected = k;
      render();
    },
    load: (state, preset) => load(state, preset),
    keep: options.keep ?? new Map(),
    page: options.page ?? false,
    toolbar,
    display,
    preset: presetOfCurve(initial, options.preset ?? null),
    render: () => render(),
    alert,
    knotKey: (k, event) => onKnotKey(k, event),
    copyLink: () => void copyLink(),
    canCopyLink: options.copyLink !== false,
    checkPaper: options.checkPaper ?? false,
    onCheckPaper: (value) => options.onCheckPaper?.(value),
  };
  const parts = buildParts(host, lang, (name) => alert(D.app.partFailed(name)));
  on.add(() => parts.destroy());
  let lastState = cloneState(controller.state);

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

  /** render(), timed for onDrawn. */
  function renderTimed(): number {
    const start = win.performance.now();
    render();
    options.onDrawn?.(win.performance.now() - start, controller.model.knotsBefore.length / 2);
    return start;
  }

  let drawn = false;
  function render(): void {
    drawn = true;
    parts.render();
    checkMath();
    const m = controller.model;
    const k = controller.shifting;
    L.live.textContent =
      k === null
        ? describeMove(m, D.announce)
        : m.mode === 'control'
          ? D.announce.controlMoving(k)
          : D.announce.moving(k);
  }

  const redraw = new Redraw(
    win,
    {
      full() {
        const changed = controller.shifting === null && !sameState(lastState, controller.state);
        if (changed) host.preset = presetOfCurve(controller.state, host.preset);
        renderTimed();
        if (changed) {
          lastState = cloneState(controller.state);
          options.onState?.(controller.state);
        }
      },
      // The live region speaks when the gesture ends (render), not on every frame.
      frame: (from, count) => parts.frame(from, count),
    },
    () => controller.model.n + 1,
  );
  on.add(() => redraw.cancel());
  controller.onChange((c) => redraw.change(c));
  controller.onNotice((n) => {
    if (n.kind === 'error') alert(n.text);
    else {
      alert('');
      L.status.textContent = n.text;
    }
  });

  const onKnotKey = knotKeyHandler(
    controller,
    (k) => host.figure?.focusKnot(k),
    () => alert(''),
  );
  const onShortcut = shortcutHandler(controller, () => host.figure?.fitIfAway());
  if (!readonly) {
    on.listen(root, 'keydown', (e) => onShortcut(e as KeyboardEvent));
    // On the teaching page the widget is the page: shortcuts also work with nothing focused.
    if (options.page) {
      on.listen(doc, 'keydown', (e) => {
        if (e.target === doc.body || e.target === doc.documentElement)
          onShortcut(e as KeyboardEvent);
      });
    }
  }
  // The figure's box, not its svg: during a drag knot-{k} is the overlay's copy, beside the svg.
  if (L.figure) endShiftOnLeave(on, L.figure, () => controller.endShift());
  const setPresent = presentation(root, host, on, options.page ? doc : root, options.onPresent);
  setPresent(options.present ?? false);
  on.resize(L.lower, checkMath);

  // The first render: from STEP_KNOTS knots in a later task, so the task that solved the curve
  // does not also draw it.
  const firstRender = () => {
    if (!drawn) measure(win, 'draw', renderTimed());
  };
  if (!isBig(initial.knots.length / 2)) firstRender();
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
      const previous = host.preset;
      host.preset = preset;
      host.figure?.fitView(false); // a new figure is fitted, whatever the last one's scales
      if (!controller.setState(state)) host.preset = previous;
    };
    const knots = state.knots.length / 2;
    if (!isBig(knots)) {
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
    try {
      await win.navigator.clipboard.writeText(url.href);
      controller.notify('status', D.app.copied);
    } catch {
      controller.notify('status', D.app.copyThis(url.href));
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
    setPresent: (value) => setPresent(value),
    follow(patch) {
      Object.assign(params, patch);
      parts.follow({ ...params });
    },
    get params() {
      return { ...params };
    },
    ready: parts.ready,
    destroy: () => {
      on.dispose();
      root.replaceChildren();
    },
  };
}
