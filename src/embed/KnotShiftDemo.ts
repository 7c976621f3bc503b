import { pickLang } from '../app/lang.ts';
import { type Mounted, mountApp } from '../app/mount.ts';
import { parseLinkParams, STATE_KEYS } from '../formats/link.ts';
import { type Panel, parsePanels } from '../formats/panels.ts';
import { fromPlain, type PlainState, toPlain } from '../formats/plainState.ts';
import { splitTeachLink, type TeachLink } from '../formats/teachLink.ts';
import { parseToolbar, type Toolbar } from '../formats/toolbar.ts';
import type { Lang } from '../i18n/index.ts';
import { loadLang, type Messages, messages } from '../i18n/index.ts';
import type { KnotShiftExerciseDetail } from '../model/exerciseEvent.ts';
import { EXERCISE_SET_IDS } from '../model/exerciseIds.ts';
import { isBig, STEP_TEXT, WHY_STEPS } from '../model/limits.ts';
import { unsolvable } from '../model/model.ts';
import { presetState } from '../model/presets.ts';
import type { AppState } from '../model/state.ts';
import { DEFAULT_PANELS, PANEL_IDS } from '../parts/registry.ts';
import { knotRange } from '../spline/index.ts';
import { later, measure } from '../view/steps.ts';
import { adoptStyles } from '../view/styles/index.ts';
import { type Reflected, reflectAttributes } from './attributes.ts';

/** What the state attributes say: a state (the default with an error when they cannot be read). */
type Read = { state: AppState; preset: string | null; error: string | null };

/** The attributes that describe the figure; same names and syntax as the page's URL hash. */
const STATE_ATTRIBUTES = STATE_KEYS;

/** The element's own box: a block that sizes itself from its container's width. */
const HOST_CSS = `:host { display: block; container-type: inline-size; }
:host([hidden]) { display: none; }`;

/** What `knotshift-change` carries: the new state and both sets of control points Q_0…Q_n. */
export interface KnotShiftChangeDetail {
  state: PlainState;
  controlBefore: [number, number][];
  controlAfter: [number, number][];
}

/** The element's own events, with their `detail` (for `addEventListener`'s types). */
export interface KnotShiftDemoEventMap extends HTMLElementEventMap {
  /** After every completed change. */
  'knotshift-change': CustomEvent<KnotShiftChangeDetail>;
  /** A question of an exercise set revealed, or the set's end. */
  'knotshift-exercise': CustomEvent<KnotShiftExerciseDetail>;
}

/** Every attribute the element reads; each is also a property that reflects it (attributes.ts). */
const ATTRIBUTES = [
  ...STATE_ATTRIBUTES,
  'panels',
  'toolbar',
  'readonly',
  'lang',
  'present',
  'step',
  'exercise',
  'exercise-set',
  'exercise-src',
  'lock',
  'lesson',
  'lesson-steps',
] as const;

/** The element's typed events and its attributes as properties (defined by reflectAttributes). */
export interface KnotShiftDemo extends Reflected<(typeof ATTRIBUTES)[number]> {
  addEventListener<K extends keyof KnotShiftDemoEventMap>(
    type: K,
    listener: (this: KnotShiftDemo, ev: KnotShiftDemoEventMap[K]) => unknown,
    options?: boolean | AddEventListenerOptions,
  ): void;
  addEventListener(
    type: string,
    listener: EventListenerOrEventListenerObject,
    options?: boolean | AddEventListenerOptions,
  ): void;
  removeEventListener<K extends keyof KnotShiftDemoEventMap>(
    type: K,
    listener: (this: KnotShiftDemo, ev: KnotShiftDemoEventMap[K]) => unknown,
    options?: boolean | EventListenerOptions,
  ): void;
  removeEventListener(
    type: string,
    listener: EventListenerOrEventListenerObject,
    options?: boolean | EventListenerOptions,
  ): void;
}

const pairs = (a: Float64Array) => toPlain({ curve: 'open', knots: a, k: null, d: [0, 0] }).knots;

/**
 * `<knot-shift-demo>`: the teaching widget as a custom element with an open shadow root, for
 * course pages. Attributes `curve`, `knots`, `k`, `d`, `preset`, `mode`, `end`, `compare`, `degree`, `spacing` (as in the URL hash), `panels`
 * (comma list), `toolbar` (none | minimal | full), `readonly`, `lang`, `present` (presentation mode). Invalid attributes show a message inside and keep the last
 * good state. Each attribute is also a property that reflects it (`el.panels`, `el.readonly`). Each element has its own state, undo history, keyboard focus and language (`lang`,
 * else the nearest ancestor's or the document's, else the browser's). Errors thrown by its
 * JavaScript API stay English: they are for the host page's developer, not for the reader.
 */
// biome-ignore lint/suspicious/noUnsafeDeclarationMerging: the interface above adds types only; reflectAttributes defines its properties below the class
export class KnotShiftDemo extends HTMLElement {
  static readonly observedAttributes = ATTRIBUTES;
  private app: Mounted | null = null;
  private lastGood: AppState | null = null;
  /** Cancels a read of big attributes (or a first mount) still waiting for its task. */
  private cancelLoad: (() => void) | null = null;
  private readonly root: ShadowRoot;
  /** What the parts keep across this element's mountings (an exercise set's score). */
  private readonly keep = new Map<string, unknown>();
  /** Set while the widget writes `step`/`exercise` itself (a step chosen in the why part). */
  private writing = false;

  constructor() {
    super();
    this.root = this.attachShadow({ mode: 'open' });
    adoptStyles(this.root, HOST_CSS);
  }

  connectedCallback(): void {
    if (!this.app && !this.cancelLoad) this.mount();
  }

  disconnectedCallback(): void {
    this.cancelLoad?.();
    this.cancelLoad = null;
    this.root.querySelector(':scope > .ks-loading')?.remove();
    if (this.app) this.lastGood = this.app.loading ?? this.app.controller.state;
    this.app?.destroy();
    // The emptied container too: a moved element (a framework reordering a list disconnects and
    // connects it) mounts a new one, and would otherwise collect one empty container per move.
    this.root.replaceChildren();
    this.app = null;
  }

  attributeChangedCallback(name: string, old: string | null, value: string | null): void {
    if (!this.app || old === value) return;
    // Presentation mode is a class and a figure scale: no remount (the undo history stays).
    if (name === 'present') this.app.setPresent(value !== null);
    // Where the parts stand: they follow, with the undo history kept.
    else if (name === 'step' || name.startsWith('exercise') || name.startsWith('lesson')) {
      if (this.writing) return;
      const p = this.paramsAttribute();
      if (p.error) this.app.alert(p.error);
      this.app.follow(p.params);
    } else if ((STATE_ATTRIBUTES as readonly string[]).includes(name)) this.applyStateAttributes();
    else this.remount();
  }

  /** The current state as plain data (a copy). */
  get state(): PlainState {
    const app = this.app;
    return toPlain(
      (app && (app.loading ?? app.controller.state)) ??
        this.lastGood ??
        this.attributeState().state,
    );
  }

  /** Replaces the state; throws a TypeError saying what is wrong and keeps the old one. */
  set state(value: unknown) {
    const start = performance.now();
    const s = fromPlain(value);
    if (typeof s === 'string') throw new TypeError(s);
    // Readable is not enough: the curve must also solve (huge magnitudes overflow).
    const problem = unsolvable(s);
    measure(window, 'parse', start);
    if (problem) throw new TypeError(this.strings().link.unsolvable(problem));
    // A big state is drawn in a later task (Mounted.load); the getter already returns it.
    if (this.app) this.app.load(s);
    else this.lastGood = s;
  }

  /** Back to the state before the move in progress. */
  reset(): void {
    this.app?.controller.reset();
  }

  /** Makes the moved curve the new "before". */
  commit(): void {
    this.app?.controller.commit();
  }

  /** Moves knot k (paper index) by (dx, dy) model units, as one move; throws a RangeError for a bad k or d. */
  moveKnot(k: number, dx: number, dy: number): void {
    const c = this.app?.controller;
    if (!c) throw new Error('moveKnot needs the element to be in a document');
    const [lo, hi] = knotRange(c.model.n, c.state.curve);
    if (!Number.isInteger(k) || k < lo || k > hi)
      throw new RangeError(`k must be a whole number from ${lo} to ${hi}`);
    if (!Number.isFinite(dx) || !Number.isFinite(dy))
      throw new RangeError('dx and dy must be finite numbers');
    c.shiftOnce(k, dx, dy);
  }

  /** The widget's language: its own `lang`, else the nearest ancestor's, else the document's. */
  private widgetLang(): Lang {
    return pickLang(this.closest('[lang]')?.getAttribute('lang') ?? null, document);
  }

  /** The strings of the widget's language. */
  private strings(): Messages {
    return messages(this.widgetLang());
  }

  /** Whether the state attributes are long enough to be read in a task of their own. */
  private bigAttributes(): boolean {
    let length = 0;
    for (const name of STATE_ATTRIBUTES) length += this.getAttribute(name)?.length ?? 0;
    return length >= STEP_TEXT;
  }

  /** The state the attributes describe, or the default (Fig. 2) with a message. */
  private attributeState(): Read {
    const start = performance.now();
    try {
      return this.readAttributes();
    } finally {
      measure(window, 'parse', start);
    }
  }

  private readAttributes(): Read {
    const params = new Map<string, string>();
    for (const name of STATE_ATTRIBUTES) {
      const v = this.getAttribute(name);
      if (v !== null) params.set(name, v);
    }
    if (params.size === 0) return { state: presetState('fig2')!, preset: 'fig2', error: null };
    const r = parseLinkParams(params, this.strings().link);
    if (r.ok) return { state: r.state, preset: r.preset, error: null };
    return { state: this.lastGood ?? presetState('fig2')!, preset: null, error: r.error };
  }

  /** The panels the attribute lists. Not named after the attribute: React and Vue assign an
   * attribute's value to the property of the same name when the element has one. */
  private panelsAttribute(): { panels: Set<Panel>; error: string | null } {
    const text = this.getAttribute('panels');
    if (text === null) return { panels: new Set(DEFAULT_PANELS), error: null };
    const r = parsePanels(text, PANEL_IDS, this.strings().panels);
    return r.ok
      ? { panels: r.panels, error: null }
      : { panels: new Set(DEFAULT_PANELS), error: r.error };
  }

  /** The `step`, `exercise`, `lock`, `lesson`, `lesson-steps`, `exercise-set` and `exercise-src` attributes; a bad one is left unset and said. */
  private paramsAttribute(): { params: TeachLink; error: string | null } {
    const text = (['step', 'exercise', 'lock', 'lesson', 'lesson-steps'] as const)
      .map((k) => [k, this.getAttribute(k)] as const)
      .filter(([, v]) => v !== null)
      .map(([k, v]) => `${k}=${encodeURIComponent(v!)}`)
      .join('&');
    const r = splitTeachLink(
      text,
      { steps: WHY_STEPS, sets: EXERCISE_SET_IDS },
      this.strings().partParams,
    );
    // A teacher's set, checked by the exercise part (its reader is in that part's chunk).
    const params = {
      ...r.teach,
      set: this.getAttribute('exercise-set'),
      src: this.getAttribute('exercise-src'),
    };
    return { params, error: r.error };
  }

  /** A part moved (a step chosen, a set started or left): the attributes say so, no remount. */
  private paramsChanged(p: TeachLink): void {
    this.writing = true;
    try {
      const set = (name: string, v: string | null) => {
        if (v === null) this.removeAttribute(name);
        else this.setAttribute(name, v);
      };
      set('step', p.step === null ? null : String(p.step));
      set('exercise', p.exercise);
      if (p.lesson !== undefined) set('lesson', p.lesson === null ? null : String(p.lesson));
    } finally {
      this.writing = false;
    }
  }

  /** The `toolbar` attribute: unset gives the widget's default; a bad value, that and a message. */
  private toolbarAttribute(): { toolbar: Toolbar | undefined; error: string | null } {
    const text = this.getAttribute('toolbar');
    if (text === null) return { toolbar: undefined, error: null };
    const r = parseToolbar(text, this.strings().toolbarOption);
    return r.ok ? { toolbar: r.toolbar, error: null } : { toolbar: undefined, error: r.error };
  }

  /**
   * A first mount from big attributes, in steps (issue 15): "Loading…" now, the attributes read in
   * the next task, the figure solved and drawn in the one after, so no task does all three.
   */
  private mountInSteps(): void {
    const note = document.createElement('p');
    note.className = 'ks-status ks-loading';
    note.setAttribute('role', 'status');
    note.setAttribute('data-testid', 'status');
    const S = this.strings();
    const kept = this.lastGood;
    note.textContent = kept ? S.app.loading(kept.knots.length / 2) : S.element.loading;
    this.root.append(note);
    const draw = (attr: Read | undefined) => {
      this.cancelLoad = later(window, () => {
        this.cancelLoad = null;
        note.remove();
        this.mount(undefined, attr, true);
      });
    };
    // A state kept from before (set while disconnected, or drawn before a move) needs no read.
    if (kept) {
      draw(undefined);
      return;
    }
    this.cancelLoad = later(window, () => {
      const attr = this.attributeState();
      note.textContent = S.app.loading(attr.state.knots.length / 2);
      draw(attr);
    });
  }

  private mount(state?: AppState, read?: Read, stepped = false, langTried = false): void {
    // Another language's strings come first (a chunk of their own), then the widget in them;
    // if they cannot be fetched, the widget speaks English.
    const lang = langTried ? null : loadLang(this.widgetLang());
    if (lang) {
      let live = true;
      this.cancelLoad = () => {
        live = false;
      };
      const go = () => {
        if (!live) return;
        this.cancelLoad = null;
        this.mount(state, read, stepped, true);
      };
      lang.then(go, go);
      return;
    }
    const big = this.lastGood ? isBig(this.lastGood.knots.length / 2) : this.bigAttributes();
    if (!state && !read && !stepped && big) {
      this.mountInSteps();
      return;
    }
    const attr = read ?? this.attributeState();
    const { panels, error } = this.panelsAttribute();
    const bar = this.toolbarAttribute();
    const params = this.paramsAttribute();
    const container = document.createElement('div');
    this.root.append(container);
    this.app = mountApp(container, state ?? this.lastGood ?? attr.state, {
      preset: state ? null : attr.preset,
      panels,
      toolbar: bar.toolbar,
      readonly: this.hasAttribute('readonly'),
      present: this.hasAttribute('present'),
      // Escape left presentation mode: the attribute says so, so a remount keeps it off.
      onPresent: (on) => {
        if (this.hasAttribute('present') !== on) this.toggleAttribute('present', on);
      },
      copyLink: false,
      lang: this.widgetLang(),
      onState: (s) => this.changed(s),
      params: params.params,
      onParams: (p) => this.paramsChanged(p),
      onExercise: (detail) => this.fire('knotshift-exercise', detail),
      keep: this.keep,
    });
    const problem = error ?? bar.error ?? params.error ?? (state ? null : attr.error);
    if (problem) this.app.alert(problem);
    this.lastGood = this.app.controller.state;
  }

  private remount(): void {
    const state = this.app?.controller.state;
    this.app?.destroy();
    this.root.replaceChildren();
    this.app = null;
    this.mount(state);
  }

  private applyStateAttributes(): void {
    if (!this.bigAttributes()) {
      this.applyNow();
      return;
    }
    // Big attributes are read in a task of their own, once for all set in the same task.
    if (this.cancelLoad) return;
    this.app?.controller.notify('status', this.strings().element.loading);
    this.cancelLoad = later(window, () => {
      this.cancelLoad = null;
      this.applyNow();
    });
  }

  private applyNow(): void {
    const attr = this.attributeState();
    if (attr.error) {
      // A "Loading the figure…" status goes with the refusal.
      if (this.bigAttributes()) this.app?.controller.notify('status', '');
      this.app?.alert(this.strings().element.unchanged(attr.error));
      return;
    }
    const app = this.app;
    if (!app) return;
    if (isBig(attr.state.knots.length / 2)) app.load(attr.state);
    else if (app.controller.setState(attr.state)) app.alert('');
  }

  private changed(s: AppState): void {
    this.lastGood = s;
    const m = this.app?.controller.model;
    const detail: KnotShiftChangeDetail = {
      state: toPlain(s),
      controlBefore: m ? pairs(m.controlBefore) : [],
      controlAfter: m ? pairs(m.controlAfter) : [],
    };
    this.fire('knotshift-change', detail);
  }

  /** Fires one of the element's events, bubbling and composed (a listener on the page hears it). */
  private fire(name: string, detail: unknown): void {
    this.dispatchEvent(new CustomEvent(name, { detail, bubbles: true, composed: true }));
  }
}

reflectAttributes(KnotShiftDemo.prototype, ATTRIBUTES);
