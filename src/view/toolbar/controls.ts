import { select } from 'd3-selection';
import { en, type Messages } from '../../i18n/index.ts';
import type { Compare } from '../../model/state.ts';
import { type Curve, ENDS, type End, nFromKnotCount } from '../../spline/index.ts';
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
  /** Which layers are on (the Layers menu's boxes; the ΔQ arrows box follows `arrows`). */
  layers?: Record<LayerName, boolean>;
  /** The end condition in force (an open curve's; the menu is hidden for a closed one). */
  end?: End;
  /** The comparison curve. */
  compare?: Compare;
  /** What a drag moves (the Drag switch); absent: knot points. */
  mode?: 'knot' | 'control';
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
  private readonly root: HTMLElement;
  /** The held state's sentence, shown at the toolbar's start (hook `toolbar-locked`). */
  private readonly lockNote: HTMLElement;
  /** The controls a held state turned off, with their own titles to give back. */
  private readonly lockedBy = new Map<HTMLElement, string | null>();

  /** Removes the toolbar (its listeners go with its elements). */
  destroy(): void {
    this.root.remove();
  }

  /**
   * `presets` come with their labels, `strings` are the toolbar's own, in the widget's language.
   * A `minimal` toolbar (a lesson's figure alone) has only the move's and the history's buttons
   * and the ΔQ arrows: Reset, Undo, Redo; no examples, curve, knot count or edits.
   */
  constructor(
    container: HTMLElement,
    presets: readonly { id: string; label: string; stress?: boolean }[],
    h: ControlHandlers,
    private readonly strings: Messages['controls'] = en.controls,
    minimal = false,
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
    const group = (cls: string) => bar.append('div').attr('class', `ks-group ${cls}`);
    if (minimal) {
      const move = group('ks-group-move');
      this.button(move, 'reset', S.reset, S.resetHelp, () => h.reset());
      this.button(move, 'undo', S.undo, 'Ctrl+Z / ⌘Z', () => h.undo());
      this.button(move, 'redo', S.redo, 'Ctrl+Shift+Z / ⌘⇧Z', () => h.redo());
      const view = group('ks-group-view');
      this.arrowsBox(view, h);
      this.fitViewButton(view, h);
      return;
    }
    const g1 = group('ks-group-shape');
    const presetLabel = g1.append('label');
    presetLabel.append('span').text(S.example);
    const sel = presetLabel.append('select').attr('data-testid', 'preset');
    sel.append('option').attr('value', '').text(S.custom).property('disabled', true);
    // A stress preset's option is hidden (not a student's example) unless it is the figure shown.
    for (const p of presets)
      sel
        .append('option')
        .attr('value', p.id)
        .text(p.label)
        .classed('ks-stress', p.stress ?? false)
        .property('hidden', p.stress ?? false);
    sel.on('change', (e: Event) => h.preset((e.target as HTMLSelectElement).value));
    radios(g1, 'ks-curve-kind', S.curve, 'curve', ['open', 'closed'], S, (c) => h.curve(c));
    const onEnd = h.end;
    if (onEnd) {
      // An open curve's end condition (hidden for a closed curve, which has no ends).
      const endLabel = g1.append('label').attr('class', 'ks-end');
      endLabel.append('span').text(S.end);
      const endSel = endLabel.append('select').attr('data-testid', 'end').attr('title', S.endHelp);
      for (const e of ENDS) endSel.append('option').attr('value', e).text(S.ends[e]);
      endSel.on('change', (e: Event) => onEnd((e.target as HTMLSelectElement).value as End));
    }
    if (h.mode) this.modeSwitch(g1, h.mode);
    const countLabel = g1.append('label');
    const countHead = countLabel.append('span').text(S.knots);
    // The paper's n is not the knot count (n − 1 open, n + 1 closed): say both beside it.
    countHead.append('span').attr('class', 'ks-count-note').attr('data-testid', 'count-note');
    countLabel
      .append('input')
      .attr('type', 'number')
      .attr('inputmode', 'numeric')
      .attr('step', 1)
      .attr('data-testid', 'count-knots')
      .on('change', (e: Event) => h.knotCount(Number((e.target as HTMLInputElement).value)));
    const g2 = group('ks-group-edit');
    this.button(g2, 'add-knot', S.add, S.addHelp, () => h.addKnot('after-selected'));
    this.button(g2, 'add-start', S.addStart, S.addStartHelp, () => h.addKnot('start'));
    this.button(g2, 'add-end', S.addEnd, S.addEndHelp, () => h.addKnot('end'));
    this.button(g2, 'remove-knot', S.remove, '', () => h.removeKnot());
    const g3 = group('ks-group-move');
    this.button(g3, 'commit', S.commit, S.commitHelp, () => h.commit());
    this.button(g3, 'reset', S.reset, S.resetHelp, () => h.reset());
    this.button(g3, 'undo', S.undo, 'Ctrl+Z / ⌘Z', () => h.undo());
    this.button(g3, 'redo', S.redo, 'Ctrl+Shift+Z / ⌘⇧Z', () => h.redo());
    const g4 = group('ks-group-view');
    this.button(g4, 'copy-link', S.copy, '', () => h.copyLink());
    this.arrowsBox(g4, h);
    const onCompare = h.compare;
    if (onCompare) {
      const cl = g4.append('label').attr('class', 'ks-check').attr('title', S.compareHelp);
      cl.append('input')
        .attr('type', 'checkbox')
        .attr('data-testid', 'compare')
        .on('change', (e: Event) =>
          onCompare((e.target as HTMLInputElement).checked ? 'catmull-rom' : 'none'),
        );
      cl.append('span').text(S.compare);
    }
    this.layersMenu(g4, h);
    this.fitViewButton(g4, h);
  }

  /** The Drag switch: knot points (the paper's case) or control points (the local case). */
  private modeSwitch(
    parent: ReturnType<typeof select<HTMLDivElement, unknown>>,
    onMode: (mode: 'knot' | 'control') => void,
  ) {
    const S = this.strings;
    radios(parent, 'ks-mode', S.drag, 'mode', ['knot', 'control'], S.dragNames, onMode).attr(
      'data-testid',
      'mode',
    );
  }

  private fitViewButton(
    parent: ReturnType<typeof select<HTMLDivElement, unknown>>,
    h: ControlHandlers,
  ) {
    const fit = h.fitView;
    if (fit) this.button(parent, 'fit-view', this.strings.fitView, this.strings.fitViewHelp, fit);
  }

  /** The Layers menu: a disclosure of one checkbox per layer of the figure. */
  private layersMenu(
    parent: ReturnType<typeof select<HTMLDivElement, unknown>>,
    h: ControlHandlers,
  ) {
    const S = this.strings;
    const menu = parent.append('details').attr('class', 'ks-layers');
    menu.append('summary').attr('data-testid', 'layers').text(S.layers);
    const list = menu.append('div').attr('class', 'ks-layers-list');
    for (const name of LAYERS) {
      const l = list.append('label').attr('class', 'ks-check');
      l.append('input')
        .attr('type', 'checkbox')
        .attr('data-testid', `layer-${name}`)
        .property('checked', name !== 'arrows')
        .on('change', (e: Event) => {
          const on = (e.target as HTMLInputElement).checked;
          if (name === 'arrows') h.arrows(on);
          else h.layer?.(name, on);
        });
      l.append('span').text(S.layerNames[name]);
    }
  }

  private arrowsBox(
    parent: ReturnType<typeof select<HTMLDivElement, unknown>>,
    h: ControlHandlers,
  ) {
    const al = parent.append('label').attr('class', 'ks-check');
    al.append('input')
      .attr('type', 'checkbox')
      .attr('data-testid', 'show-arrows')
      .on('change', (e: Event) => h.arrows((e.target as HTMLInputElement).checked));
    al.append('span').text(this.strings.arrows);
  }

  private button(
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

  /** Hides a control for good (e.g. "Copy link" inside an embedded widget, which has no URL of its own). */
  hide(testId: string): void {
    select(this.root).select(`[data-testid="${testId}"]`).property('hidden', true);
  }

  /** Shows the current state: enabled buttons, curve kind, count, preset. */
  update(s: ControlState, presetId: string | null): void {
    const r = select(this.root);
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
    r.select('[data-testid="end"]').property('value', s.end ?? 'paper');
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
      for (const e of this.root.querySelectorAll<HTMLElement>(`[data-testid="${id}"]`)) {
        // A title set since (update's Remove knot help) is the one to give back.
        const own = e.getAttribute('title');
        if (!this.lockedBy.has(e) || own !== reason) this.lockedBy.set(e, own);
        (e as HTMLButtonElement).disabled = true;
        e.setAttribute('title', reason);
        e.setAttribute('aria-describedby', note.id);
      }
  }
}

/**
 * A fieldset of radio buttons (`{prefix}-{value}` test ids) under `legend`, each labelled
 * `names[value]`, calling `on(value)` when chosen: the toolbar's Curve and Drag switches.
 */
function radios<T extends string>(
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
