import { select } from 'd3-selection';
import type { Messages, PartMessages } from '../../i18n/index.ts';
import { DEGREES, type Degree, SPACINGS, type Spacing } from '../../model/state.ts';
import { ENDS, type End } from '../../spline/index.ts';
import { uniqueId } from '../marks.ts';
import { arrowsBox, button, type ControlHandlers, LAYERS, radios } from './controls.ts';

/** The toolbar's words and the full toolbar's own (which come with this chunk, PartMessages). */
export type FullControlWords = Messages['controls'] & PartMessages['fullControls'];

/**
 * The full toolbar's own controls, in a chunk of their own (a figure with the minimal toolbar
 * never fetches them): the examples, the Edit curve menu (curve, ends, degree, spacing, drag, knot count, edits,
 * Keep this move), the Save & share menu (Copy link; the export group joins it), Layers, the ΔQ
 * arrows and Catmull–Rom, appended to the toolbar's row `root`. Returns the Save & share panel.
 */
export function addFullControls(
  root: HTMLElement,
  presets: readonly { id: string; label: string; stress?: boolean }[],
  h: ControlHandlers,
  S: FullControlWords,
): HTMLElement {
  const bar = select(root as HTMLDivElement);
  const group = (parent: typeof bar, cls: string) =>
    parent.append('div').attr('class', `ks-group ${cls}`);
  const presetLabel = group(bar, 'ks-group-example').append('label');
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
  // The teacher's controls, each menu one click away: the curve and its edits, the files.
  const edit = menu(bar, 'ks-menu-edit', 'menu-edit', S.editMenu);
  const g1 = group(edit, 'ks-group-shape');
  radios(g1, 'ks-curve-kind', S.curve, 'curve', ['open', 'closed'], S, (c) => h.curve(c));
  /** A labelled menu of `values` in g1 (hook `id`); a choice goes to `on`, read by `parse`. */
  const choice = <T>(
    cls: string,
    label: string,
    id: string,
    help: string,
    values: readonly T[],
    text: (v: T) => string,
    parse: (value: string) => T,
    on: (v: T) => void,
  ) => {
    const l = g1.append('label').attr('class', cls);
    l.append('span').text(label);
    const sel = l.append('select').attr('data-testid', id).attr('title', help);
    for (const v of values) sel.append('option').attr('value', String(v)).text(text(v));
    sel.on('change', (e: Event) => on(parse((e.target as HTMLSelectElement).value)));
  };
  // An open curve's end condition (hidden for a closed curve, which has no ends).
  if (h.end)
    choice(
      'ks-end',
      S.end,
      'end',
      S.endHelp,
      ENDS,
      (e) => S.ends[e],
      (v) => v as End,
      h.end,
    );
  // Issue 27: the degree and the spacing, beyond the paper's uniform cubic (3, uniform).
  if (h.degree)
    choice(
      'ks-degree',
      S.degree,
      'degree',
      S.degreeHelp,
      DEGREES,
      S.degrees,
      (v) => Number(v) as Degree,
      h.degree,
    );
  if (h.spacing)
    choice(
      'ks-spacing',
      S.spacing,
      'spacing',
      S.spacingHelp,
      SPACINGS,
      (p) => S.spacings[p],
      (v) => v as Spacing,
      h.spacing,
    );
  if (h.mode)
    radios(g1, 'ks-mode', S.drag, 'mode', ['knot', 'control'], S.dragNames, h.mode).attr(
      'data-testid',
      'mode',
    );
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
  const g2 = group(edit, 'ks-group-edit');
  button(g2, 'add-knot', S.add, S.addHelp, () => h.addKnot('after-selected'));
  button(g2, 'add-start', S.addStart, S.addStartHelp, () => h.addKnot('start'));
  button(g2, 'add-end', S.addEnd, S.addEndHelp, () => h.addKnot('end'));
  button(g2, 'remove-knot', S.remove, '', () => h.removeKnot());
  button(g2, 'commit', S.commit, S.commitHelp, () => h.commit());
  // The files: Copy link here, the export group's slot after it (parts/toolbar/part.ts).
  const files = menu(bar, 'ks-menu-export', 'menu-export', S.exportMenu);
  button(group(files, 'ks-group-link'), 'copy-link', S.copy, '', () => h.copyLink());
  const g4 = group(bar, 'ks-group-view');
  layersMenu(g4, h, S);
  arrowsBox(g4, h, S);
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
  return files.node()!;
}

/** The Layers menu: a disclosure of one checkbox per layer of the figure. */
function layersMenu(
  parent: ReturnType<typeof select<HTMLDivElement, unknown>>,
  h: ControlHandlers,
  S: FullControlWords,
) {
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

/**
 * A menu of the toolbar: a button (`hook`, aria-expanded) that shows or hides its panel, a row
 * of its own under the toolbar's row (toolbar.css), in the flow, so nothing it shows covers the
 * figure a drag starts on. One panel is open at a time; Escape inside it closes it and gives the
 * focus back to its button.
 */
function menu(
  bar: ReturnType<typeof select<HTMLDivElement, unknown>>,
  cls: string,
  hook: string,
  label: string,
) {
  const id = uniqueId(cls);
  const button = bar
    .append('button')
    .attr('type', 'button')
    .attr('class', 'ks-menu-button')
    .attr('data-testid', hook)
    .attr('aria-expanded', 'false')
    .attr('aria-controls', id)
    .text(label);
  const panel = bar
    .append('div')
    .attr('class', `ks-menu-panel ${cls}`)
    .attr('id', id)
    .attr('role', 'group')
    .attr('aria-label', label)
    .property('hidden', true);
  const show = (open: boolean) => {
    const root = bar.node()!;
    for (const b of root.querySelectorAll<HTMLElement>('.ks-menu-button'))
      b.setAttribute('aria-expanded', String(open && b === button.node()));
    for (const p of root.querySelectorAll<HTMLElement>('.ks-menu-panel'))
      p.hidden = !open || p !== panel.node();
  };
  button.on('click', () => show(panel.property('hidden')));
  panel.on('keydown', (e: KeyboardEvent) => {
    if (e.key !== 'Escape') return;
    e.stopPropagation();
    show(false);
    button.node()?.focus();
  });
  return panel;
}
