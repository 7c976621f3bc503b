import { pickLang } from '../app/lang.ts';
import { type Mounted, mountApp } from '../app/mount.ts';
import { parseLink } from '../formats/link.ts';
import { ALL_PANELS, type Panel, parsePanels } from '../formats/panels.ts';
import { fromPlain, type PlainState, toPlain } from '../formats/plainState.ts';
import { parseToolbar, type Toolbar } from '../formats/toolbar.ts';
import type { Lang } from '../i18n/index.ts';
import { type Messages, messages } from '../i18n/index.ts';
import { unsolvable } from '../model/model.ts';
import { presetState } from '../model/presets.ts';
import type { AppState } from '../model/state.ts';
import { knotRange } from '../spline/index.ts';
import { adoptStyles } from '../view/styles/index.ts';

/** The attributes that describe the figure; same names and syntax as the page's URL hash. */
const STATE_ATTRIBUTES = ['preset', 'curve', 'knots', 'k', 'd'] as const;

/** The element's own box: a block that sizes itself from its container's width. */
const HOST_CSS = `:host { display: block; container-type: inline-size; }
:host([hidden]) { display: none; }`;

/** What `knotshift-change` carries: the new state and both sets of control points Q_0…Q_n. */
export interface KnotShiftChangeDetail {
  state: PlainState;
  controlBefore: [number, number][];
  controlAfter: [number, number][];
}

const pairs = (a: Float64Array) => toPlain({ curve: 'open', knots: a, k: null, d: [0, 0] }).knots;

/**
 * `<knot-shift-demo>`: the teaching widget as a custom element with an open shadow root, for
 * course pages. Attributes `curve`, `knots`, `k`, `d`, `preset` (as in the URL hash), `panels`
 * (comma list), `toolbar` (none | minimal | full), `readonly`, `lang`. Invalid attributes show a message inside and keep the last
 * good state. Each element has its own state, undo history, keyboard focus and language (`lang`,
 * else the nearest ancestor's or the document's, else the browser's). Errors thrown by its
 * JavaScript API stay English: they are for the host page's developer, not for the reader.
 */
export class KnotShiftDemo extends HTMLElement {
  static readonly observedAttributes = [
    ...STATE_ATTRIBUTES,
    'panels',
    'toolbar',
    'readonly',
    'lang',
  ];
  private app: Mounted | null = null;
  private lastGood: AppState | null = null;
  private readonly root: ShadowRoot;

  constructor() {
    super();
    this.root = this.attachShadow({ mode: 'open' });
    adoptStyles(this.root, HOST_CSS);
  }

  connectedCallback(): void {
    if (!this.app) this.mount();
  }

  disconnectedCallback(): void {
    if (this.app) this.lastGood = this.app.controller.state;
    this.app?.destroy();
    // The emptied container too: a moved element (a framework reordering a list disconnects and
    // connects it) mounts a new one, and would otherwise collect one empty container per move.
    this.root.replaceChildren();
    this.app = null;
  }

  attributeChangedCallback(name: string, old: string | null, value: string | null): void {
    if (!this.app || old === value) return;
    if ((STATE_ATTRIBUTES as readonly string[]).includes(name)) this.applyStateAttributes();
    else this.remount();
  }

  /** The current state as plain data (a copy). */
  get state(): PlainState {
    return toPlain(this.app?.controller.state ?? this.lastGood ?? this.attributeState().state);
  }

  /** Replaces the state; throws a TypeError saying what is wrong and keeps the old one. */
  set state(value: unknown) {
    const s = fromPlain(value);
    if (typeof s === 'string') throw new TypeError(s);
    // Readable is not enough: the curve must also solve (huge magnitudes overflow).
    const problem = unsolvable(s);
    if (problem) throw new TypeError(this.strings().link.unsolvable(problem));
    if (this.app) this.app.controller.setState(s);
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

  /** The state the attributes describe, or the default (Fig. 2) with a message. */
  private attributeState(): { state: AppState; preset: string | null; error: string | null } {
    const parts: string[] = [];
    for (const name of STATE_ATTRIBUTES) {
      const v = this.getAttribute(name);
      if (v !== null) parts.push(`${name}=${encodeURIComponent(v)}`);
    }
    if (parts.length === 0) return { state: presetState('fig2')!, preset: 'fig2', error: null };
    const r = parseLink(parts.join('&'), this.strings().link);
    if (r.ok) return { state: r.state, preset: r.preset, error: null };
    return { state: this.lastGood ?? presetState('fig2')!, preset: null, error: r.error };
  }

  /** The panels the attribute lists. Not named after the attribute: React and Vue assign an
   * attribute's value to the property of the same name when the element has one. */
  private panelsAttribute(): { panels: Set<Panel>; error: string | null } {
    const text = this.getAttribute('panels');
    if (text === null) return { panels: new Set(ALL_PANELS), error: null };
    const r = parsePanels(text, this.strings().panels);
    return r.ok
      ? { panels: r.panels, error: null }
      : { panels: new Set(ALL_PANELS), error: r.error };
  }

  /** The `toolbar` attribute: unset gives the widget's default; a bad value, that and a message. */
  private toolbarAttribute(): { toolbar: Toolbar | undefined; error: string | null } {
    const text = this.getAttribute('toolbar');
    if (text === null) return { toolbar: undefined, error: null };
    const r = parseToolbar(text, this.strings().toolbarOption);
    return r.ok ? { toolbar: r.toolbar, error: null } : { toolbar: undefined, error: r.error };
  }

  private mount(state?: AppState): void {
    const attr = this.attributeState();
    const { panels, error } = this.panelsAttribute();
    const bar = this.toolbarAttribute();
    const container = document.createElement('div');
    this.root.append(container);
    this.app = mountApp(container, state ?? this.lastGood ?? attr.state, {
      preset: state ? null : attr.preset,
      panels,
      toolbar: bar.toolbar,
      readonly: this.hasAttribute('readonly'),
      copyLink: false,
      lang: this.widgetLang(),
      onState: (s) => this.changed(s),
    });
    const problem = error ?? bar.error ?? (state ? null : attr.error);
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
    const attr = this.attributeState();
    if (attr.error) this.app?.alert(this.strings().element.unchanged(attr.error));
    else if (this.app?.controller.setState(attr.state)) this.app.alert('');
  }

  private changed(s: AppState): void {
    this.lastGood = s;
    const m = this.app?.controller.model;
    const detail: KnotShiftChangeDetail = {
      state: toPlain(s),
      controlBefore: m ? pairs(m.controlBefore) : [],
      controlAfter: m ? pairs(m.controlAfter) : [],
    };
    this.dispatchEvent(
      new CustomEvent('knotshift-change', { detail, bubbles: true, composed: true }),
    );
  }
}
