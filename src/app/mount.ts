import { formatLink } from '../formats/link.ts';
import { messages } from '../i18n/index.ts';
import { describeMove } from '../model/announce.ts';
import { Controller } from '../model/controller.ts';
import { isBig } from '../model/limits.ts';
import { type AppState, cloneState, isPaperCubic, sameState } from '../model/state.ts';
import type { Display, PartHost, PartParams } from '../parts/part.ts';
import { DEFAULT_PANELS } from '../parts/registry.ts';
import { chunk } from '../view/figure/chunk.ts';
import { buildLayout } from '../view/layout.ts';
import { mathChecker } from '../view/mathFocus.ts';
import { later, measure } from '../view/steps.ts';
import { copyLink } from './copyLink.ts';
import { knotKeyHandler, listenShortcuts } from './keys.ts';
import type { Lesson } from './lesson.ts';
import { endShiftOnLeave, Listeners } from './listeners.ts';
import type { Mounted, MountOptions } from './mountOptions.ts';
import { buildParts } from './partList.ts';
import { presentation } from './present.ts';
import { presetOfCurve } from './presetName.ts';
import { readonlyWords } from './readonlyWords.ts';
import { Redraw } from './redraw.ts';
import { stateLoader } from './stateLoader.ts';

export type { Mounted, MountOptions } from './mountOptions.ts';

/** The caption's words beyond the paper's uniform cubic (issue 27), fetched when first needed. */
const beyondWords = chunk(() => import('../model/announceBeyond.ts'));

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
    load: (state, preset, note) => load(state, preset, note),
    keep: options.keep ?? new Map(),
    page: options.page ?? false,
    toolbar,
    display,
    preset: presetOfCurve(initial, options.preset ?? null),
    render: () => render(),
    alert,
    exercised: (detail) => options.onExercise?.(detail),
    knotKey: (k, event) => onKnotKey(k, event),
    copyLink: () => void copyLink(win, controller, D.app),
    canCopyLink: options.copyLink !== false,
    checkPaper: options.checkPaper ?? false,
    onCheckPaper: (value) => options.onCheckPaper?.(value),
  };
  // The figure's width before the parts fill the page: read now, it lays out the page's frame
  // alone; read after, every part's new DOM (issue 23: Fig. 2's opening task). The observer
  // sizes it again if the parts' content moved it.
  const openWidth = L.figure?.clientWidth;
  const parts = buildParts(host, lang, (name) => alert(D.app.partFailed(name)));
  on.add(() => parts.destroy());
  // Every part built and drawn (they draw after the figure, one to a task): a host or a test
  // that reads the whole widget waits for this attribute.
  // (A destroyed list never resolves it.)
  void parts.ready.then(() => root.setAttribute('data-parts-drawn', ''));
  on.add(() => root.removeAttribute('data-parts-drawn'));
  let lastState = cloneState(controller.state);

  const checkMath = mathChecker(win, L.lower);
  on.add(() => checkMath.cancel());

  /** render(), timed for onDrawn. */
  function renderTimed(): number {
    const start = win.performance.now();
    render();
    options.onDrawn?.(win.performance.now() - start, controller.model.knotsBefore.length / 2);
    return start;
  }

  let drawn = false;
  /** Counts captions: one beyond the cubic that comes after a newer caption is dropped. */
  let captions = 0;
  on.add(() => void captions++);
  function render(): void {
    drawn = true;
    parts.render();
    checkMath();
    const m = controller.model;
    const k = controller.shifting;
    const s = controller.state;
    const ask = ++captions;
    if (k !== null)
      L.live.textContent =
        m.mode === 'control' ? D.announce.controlMoving(k) : D.announce.moving(k);
    else if (isPaperCubic(s) || m.mode === 'control') {
      L.live.style.minHeight = '';
      L.live.textContent = describeMove(m, D.announce);
    } else {
      // The curve the figure draws at this degree and spacing, not the cubic model's numbers;
      // the moving words keep their height until the sentence comes.
      const say = (w: typeof import('../model/announceBeyond.ts')) => {
        if (ask !== captions) return;
        L.live.style.minHeight = '';
        L.live.textContent = w.describeBeyondMove(s, D.announce) ?? '';
      };
      const here = beyondWords.here;
      if (here) say(here);
      else beyondWords.load().then(say, () => {});
    }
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
  if (!readonly)
    listenShortcuts(on, root, options.page ?? false, controller, () => host.figure?.fitIfAway());
  // The figure's box, not its svg: during a drag knot-{k} is the overlay's copy, beside the svg.
  if (L.figure) endShiftOnLeave(on, L.figure, () => controller.endShift());
  // The lesson a clicker steps through while presenting: a chunk of its own (with its strings),
  // loaded the first time presentation mode goes on.
  let lesson: Promise<Lesson> | null = null;
  const startLesson = (value: boolean) => {
    if (!value && !lesson) return;
    lesson ??= import('./lesson.ts').then((m) =>
      m.createLesson(
        host,
        root,
        !!options.page,
        (patch) => {
          Object.assign(params, patch);
          parts.follow({ ...params });
        },
        on,
      ),
    );
    lesson.then(
      (l) => root.isConnected && l.present(value),
      () => {
        lesson = null; // not loaded: the next presentation asks again
      },
    );
  };
  const setPresent = presentation(
    root,
    host,
    on,
    options.page ? doc : root,
    options.onPresent,
    startLesson,
    openWidth,
  );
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

  const loader = stateLoader(controller, host, D.app.loading);
  on.add(() => loader.cancel());
  const load = loader.load;

  return {
    controller,
    alert,
    link: () => formatLink(controller.state),
    load,
    get loading() {
      return loader.waiting;
    },
    setPresent: (value) => setPresent(value),
    follow(patch) {
      Object.assign(params, patch);
      parts.follow({ ...params });
      void lesson?.then((l) => l.follow({ ...params }));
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
