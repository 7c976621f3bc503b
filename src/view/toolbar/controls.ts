import { select, selectAll } from 'd3-selection';
import { en, type Messages } from '../../i18n/index.ts';
import { MAGNIFY_FACTORS } from '../../model/magnify.ts';
import type { Compare, Degree, Spacing } from '../../model/state.ts';
import { type Curve, type End, nFromKnotCount } from '../../spline/index.ts';
import { uniqueId } from '../marks.ts';

/** What the toolbar asks of the page. */
export interface ControlHandlers {
  preset(id: string): void;
  curve(curve: Curve): void;
  knotCount(count: number): void;
  addKnot(where: 'after-selected' | 'start' | 'end'): void;
  removeKnot(): void;
  commit(): void;
  reset(): void;
  undo(): void;
  redo(): void;
  copyLink(): void;
  arrows(on: boolean): void;
  /** Fits the figure's view to the curve again (zoom and pan are view state, not an edit). */
  fitView?(): void;
  /** A layer of the figure switched on or off (the Layers menu). */
  layer?(name: LayerName, on: boolean): void;
  /** The open curve's end condition chosen (the Ends menu). */
  end?(end: End): void;
  /** The Catmull–Rom comparison switched on or off. */
  compare?(compare: Compare): void;
  /** What a drag moves: knot points or control points. */
  mode?(mode: 'knot' | 'control'): void;
  /** The B-spline's degree chosen (issue 27). */
  degree?(degree: Degree): void;
  /** The knots' parameter spacing chosen (issue 27). */
  spacing?(spacing: Spacing): void;
}

/** The figure's layers the Layers menu switches, in its order (`layer-…` test ids). */
export const LAYERS = ['polygons', 'labels', 'q-labels', 'band', 'before', 'arrows'] as const;
/** One of LAYERS. */
export type LayerName = (typeof LAYERS)[number];

/** What the toolbar shows. */
export interface ControlState {
  curve: Curve;
  knotCount: number;
  minKnots: number;
  maxKnots: number;
  hasMove: boolean;
  canUndo: boolean;
  canRedo: boolean;
  selected: number | null;
  /** The moved knot's (control mode: control point's) paper index, drawn in orange; or null. */
  moved?: number | null;
  /** Which layers are on (the Layers menu's boxes; the ΔQ arrows box follows `arrows`). */
  layers?: Record<LayerName, boolean>;
  /** The end condition the curve is solved with (an open curve's; the menu is hidden for a closed one). */
  end?: End;
  /** The ends this degree and spacing can have (state.ts's endsFor); absent: all three. */
  ends?: readonly End[];
  /** The comparison curve. */
  compare?: Compare;
  /** What a drag moves (the Drag switch); absent: knot points. */
  mode?: 'knot' | 'control';
  /** The degree; absent: 3. */
  degree?: Degree;
  /** The parameter spacing; absent: uniform. */
  spacing?: Spacing;
  /** Why the state is held (an exercise's question is open): the controls that edit it are off. */
  locked?: string | null;
}

/**
 * The controls a held state turns off (`data-testid`s): everything that edits the state or starts
 * from the moved curve, and every export that would carry the move out (Save SVG / PNG draw the
 * after-curve, tables and state files give it in numbers, Copy link and Load state leave it).
 */
export const LOCKABLE = [
  'preset',
  'curve-open',
  'curve-closed',
  'end',
  'degree',
  'spacing',
  'mode-knot',
  'mode-control',
  'count-knots',
  'add-knot',
  'add-start',
  'add-end',
  'remove-knot',
  'commit',
  'reset',
  'undo',
  'redo',
  'copy-link',
  'export-svg',
  'export-png',
  'export-csv',
  'export-json',
  'import-json',
] as const;
/** Those whose enabled state `update` sets itself (a held state gives them back to it). */
const OWN_STATE = new Set<string>(['commit', 'reset', 'undo', 'redo']);

/** The toolbar above the figure: presets, curve kind, knot count, edits, move and history buttons. */
export class Controls {
  /** The toolbar's row (the full toolbar's chunk adds its controls to it). */
  readonly root: HTMLElement;
  /** The held state's sentence, shown at the toolbar's start (hook `toolbar-locked`). */
  private readonly lockNote: HTMLElement;
  /** The one line that says what to do (hook `instruction`). */
  private readonly hint: HTMLElement;
  /** The bar on the figure: Reset, Undo, Redo, Fit view (hook `figure-bar`'s buttons). */
  readonly bar: HTMLElement;
  /** The controls a held state turned off, with their own titles to give back. */
  private readonly lockedBy = new Map<HTMLElement, string | null>();

  /** Removes the toolbar (its listeners go with its elements). */
  destroy(): void {
    this.root.remove();
    this.hint.remove();
    this.bar.remove();
  }

  /**
   * `strings` are the toolbar's own, in the widget's language. The line that says what to do and
   * the figure's bar (Reset, Undo, Redo, Fit view; the magnifier's switch with `magnify`) go into
   * `figureBar` (the toolbar's row without one). A `minimal` toolbar (a lesson's figure alone)
   * adds the ΔQ arrows to the bar and no more; the full toolbar's examples, menus and layers
   * come later, in a chunk (addFullControls, fullControls.ts), into `root`.
   */
  constructor(
    container: HTMLElement,
    h: ControlHandlers,
    private readonly strings: Messages['controls'] = en.controls,
    minimal = false,
    figureBar: HTMLElement | null = null,
    magnify = false,
  ) {
    const S = strings;
    const bar = select(container)
      .append('div')
      .attr('class', minimal ? 'ks-toolbar ks-toolbar-minimal' : 'ks-toolbar')
      .attr('role', 'toolbar')
      .attr('aria-label', S.toolbar);
    this.root = bar.node()!;
    this.lockNote = bar
      .append('p')
      .attr('class', 'ks-toolbar-locked')
      .attr('id', uniqueId('ks-toolbar-locked'))
      .attr('data-testid', 'toolbar-locked')
      .property('hidden', true)
      .node()!;
    // What a student uses while looking (issue 22): one line that says what to do, then Reset,
    // Undo, Redo and Fit view on the figure itself (the magnifier joins them); without a place
    // on the figure, at the toolbar's start.
    const onFigure = figureBar ? select(figureBar) : bar;
    this.hint = onFigure
      .append('p')
      .attr('class', 'ks-instruction')
      .attr('data-testid', 'instruction')
      .node()!;
    const move = onFigure
      .append('div')
      .attr('class', 'ks-figure-bar ks-group ks-group-move')
      .attr('role', figureBar ? 'toolbar' : null)
      .attr('aria-label', figureBar ? S.figureBar : null);
    this.bar = move.node()!;
    button(move, 'reset', S.reset, S.resetHelp, () => h.reset());
    button(move, 'undo', S.undo, 'Ctrl+Z / ⌘Z', () => h.undo());
    button(move, 'redo', S.redo, 'Ctrl+Shift+Z / ⌘⇧Z', () => h.redo());
    const fit = h.fitView;
    if (fit) button(move, 'fit-view', S.fitView, S.fitViewHelp, fit);
    // The magnifier's switch, which its part (a chunk) wires: here from the start, so the bar
    // does not grow under a first touch when the part arrives.
    if (magnify) {
      const names = { 1: '×1', 10: '×10', 100: '×100' };
      radios(move, 'ks-magnify-switch', S.magnify, 'magnify', MAGNIFY_FACTORS, names, () => {})
        .attr('data-testid', 'magnify')
        .select('input')
        .property('checked', true);
    }
    // The full toolbar's examples, menus and layers come in a chunk of their own (fullControls.ts).
    if (minimal) arrowsBox(move, h, S);
  }

  /** Hides a control for good (e.g. "Copy link" inside an embedded widget, which has no URL of its own). */
  hide(testId: string): void {
    selectAll([this.root, this.bar]).select(`[data-testid="${testId}"]`).property('hidden', true);
  }

  /** Shows the current state: enabled buttons, curve kind, count, preset. */
  update(s: ControlState, presetId: string | null): void {
    const r = selectAll([this.root, this.bar]);
    const hint = this.strings.instruction(s.mode ?? 'knot', s.moved ?? null);
    if (this.hint.textContent !== hint) this.hint.textContent = hint;
    // A held state (an exercise's question is open) has its own instructions: no drag to ask for.
    this.hint.hidden = (s.locked ?? null) !== null;
    r.selectAll<HTMLOptionElement, unknown>('[data-testid="preset"] option.ks-stress').property(
      'hidden',
      function () {
        return this.value !== presetId;
      },
    );
    r.select<HTMLSelectElement>('[data-testid="preset"]').property('value', presetId ?? '');
    r.selectAll<HTMLInputElement, unknown>('.ks-curve-kind input').property('checked', function () {
      return this.value === s.curve;
    });
    r.selectAll<HTMLInputElement, unknown>('.ks-mode input').property('checked', function () {
      return this.value === (s.mode ?? 'knot');
    });
    r.select('[data-testid="count-note"]').text(
      this.strings.countNote(s.curve, nFromKnotCount(s.knotCount, s.curve)),
    );
    r.select('[data-testid="count-knots"]')
      .attr('min', s.minKnots)
      .attr('max', s.maxKnots)
      .property('value', s.knotCount);
    r.selectAll('[data-testid="add-start"], [data-testid="add-end"]').property(
      'hidden',
      s.curve !== 'open',
    );
    r.select('.ks-end').property('hidden', s.curve !== 'open');
    // Beyond the paper's uniform cubic some ends do not exist: off, with the reason as their title.
    const ends = s.ends;
    const unavailable = this.strings.endUnavailable;
    r.selectAll<HTMLOptionElement, unknown>('[data-testid="end"] option').each(function () {
      const off = ends !== undefined && !ends.includes(this.value as End);
      if (this.disabled !== off) this.disabled = off;
      if (off) this.title = unavailable(this.value as End);
      else this.removeAttribute('title');
    });
    r.select('[data-testid="end"]').property('value', s.end ?? 'paper');
    r.select('[data-testid="degree"]').property('value', String(s.degree ?? 3));
    r.select('[data-testid="spacing"]').property('value', s.spacing ?? 'uniform');
    r.select('[data-testid="compare"]').property('checked', (s.compare ?? 'none') !== 'none');
    r.select('[data-testid="commit"]').property('disabled', !s.hasMove);
    r.select('[data-testid="reset"]').property('disabled', !s.hasMove);
    r.select('[data-testid="undo"]').property('disabled', !s.canUndo);
    r.select('[data-testid="redo"]').property('disabled', !s.canRedo);
    if (s.layers)
      for (const name of LAYERS)
        r.selectAll<HTMLInputElement, unknown>(
          name === 'arrows'
            ? '[data-testid="layer-arrows"], [data-testid="show-arrows"]'
            : `[data-testid="layer-${name}"]`,
        ).property('checked', s.layers[name]);
    r.select('[data-testid="remove-knot"]').attr('title', this.strings.removeHelp(s.selected));
    this.lock(s.locked ?? null);
  }

  /**
   * Turns the LOCKABLE controls off with `reason` as their title and description (the sentence
   * also stands at the toolbar's start), or, with null, gives them back as they were. Controls
   * that came later (the export menu's chunk) are taken at the next update.
   */
  lock(reason: string | null): void {
    const note = this.lockNote;
    note.textContent = reason ?? '';
    note.hidden = reason === null;
    if (reason === null) {
      for (const [e, title] of this.lockedBy) {
        const id = e.getAttribute('data-testid') ?? '';
        if (title === null) e.removeAttribute('title');
        else e.setAttribute('title', title);
        e.removeAttribute('aria-describedby');
        if (!OWN_STATE.has(id)) (e as HTMLButtonElement).disabled = false;
      }
      this.lockedBy.clear();
      return;
    }
    for (const id of LOCKABLE)
      for (const e of [this.root, this.bar].flatMap((r) => [
        ...r.querySelectorAll<HTMLElement>(`[data-testid="${id}"]`),
      ])) {
        // A title set since (update's Remove knot help) is the one to give back.
        const own = e.getAttribute('title');
        if (!this.lockedBy.has(e) || own !== reason) this.lockedBy.set(e, own);
        (e as HTMLButtonElement).disabled = true;
        e.setAttribute('title', reason);
        e.setAttribute('aria-describedby', note.id);
      }
  }
}

/** A button (`id` its hook) that calls `onClick`. */
export function button(
  parent: ReturnType<typeof select<HTMLDivElement, unknown>>,
  id: string,
  text: string,
  help: string,
  onClick: () => void,
): void {
  parent
    .append('button')
    .attr('type', 'button')
    .attr('data-testid', id)
    .attr('title', help || null)
    .text(text)
    .on('click', onClick);
}

/** The ΔQ arrows' box. */
export function arrowsBox(
  parent: ReturnType<typeof select<HTMLDivElement, unknown>>,
  h: ControlHandlers,
  S: Messages['controls'],
) {
  const al = parent.append('label').attr('class', 'ks-check');
  al.append('input')
    .attr('type', 'checkbox')
    .attr('data-testid', 'show-arrows')
    .on('change', (e: Event) => h.arrows((e.target as HTMLInputElement).checked));
  al.append('span').text(S.arrows);
}

/**
 * A fieldset of radio buttons (`{prefix}-{value}` test ids) under `legend`, each labelled
 * `names[value]`, calling `on(value)` when chosen: the toolbar's Curve and Drag switches.
 */
export function radios<T extends string | number>(
  parent: ReturnType<typeof select<HTMLDivElement, unknown>>,
  cls: string,
  legend: string,
  prefix: string,
  values: readonly T[],
  names: Record<T, string>,
  on: (value: T) => void,
) {
  const fs = parent.append('fieldset').attr('class', cls);
  fs.append('legend').text(legend);
  const name = uniqueId(cls);
  for (const v of values) {
    const l = fs.append('label');
    l.append('input')
      .attr('type', 'radio')
      .attr('name', name)
      .attr('value', v)
      .attr('data-testid', `${prefix}-${v}`)
      .on('change', () => on(v));
    l.append('span').text(names[v]);
  }
  return fs;
}
