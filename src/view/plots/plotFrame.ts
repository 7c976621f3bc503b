import { axisBottom, axisLeft } from 'd3-axis';
import { type ScaleLinear, type ScaleLogarithmic, scaleLinear, scaleLog } from 'd3-scale';
import { setChanged } from '../changed.ts';

export { setChanged };

import { type BaseType, type Selection, select } from 'd3-selection';
import { indexRun, runIndices } from '../../spline/moveKnot.ts';
import { scientific, significant } from '../format.ts';

/** A d3 selection of one element with no bound data, the unit every plot layer is built from. */
export type Sel<E extends BaseType = SVGGElement> = Selection<E, unknown, null, undefined>;

/** The x scale of both plots: display slot to x. */
export type X = ScaleLinear<number, number>;
/** The log y scale of both plots: |value| to y, clamped at the axis ends. */
export type Y = ScaleLogarithmic<number, number>;

/** Width of the viewBox: 380 units, so 12-unit text is still ≥ 11 px in a 358 px phone column. */
export const W = 380;
/** The plot area in viewBox units, inside margins left 46 (y ticks), right 38 (rule labels). */
export const PLOT = { x: 46, y: 26, w: W - 46 - 38, h: 190 } as const;
/** How many indices a plot shows each side of k before it switches to a window. */
export const HALF = 25;

const LEGEND_Y = PLOT.h + 50; // below the tick labels and the x title
const ROW = 17; // legend row
const LINE = 15; // caption line
let serial = 0; // clip-path and pattern ids must be unique on the page

/** Appends a `tag` child with the given attributes: one line per element instead of a chain. */
export function el<E extends BaseType = SVGGElement>(
  parent: { append<C extends BaseType>(tag: string): Sel<C> },
  tag: string,
  attrs: Record<string, string | number> = {},
): Sel<E> {
  const child = parent.append<E>(tag);
  for (const [name, value] of Object.entries(attrs)) child.attr(name, value);
  return child;
}

/** Builds the plot skeleton inside `container`; the wrapper div is the box container queries see. */
export function createFrame(container: HTMLElement, testid: string, titles: [string, string]) {
  const id = `ks-plot-${++serial}`;
  const box = el<HTMLDivElement>(select(container), 'div', { class: 'ks-plot-box' });
  const svg = el<SVGSVGElement>(box, 'svg', { class: `ks-plot ks-${testid}`, role: 'img' });
  svg.attr('data-testid', testid).attr('width', '100%').attr('viewBox', `0 0 ${W} 320`);
  const defs = el(svg, 'defs');
  el(el(defs, 'clipPath', { id: `${id}-clip` }), 'rect', { width: PLOT.w, height: PLOT.h });
  const body = el(svg, 'g', { transform: `translate(${PLOT.x},${PLOT.y})` });
  const grid = el(body, 'g', { class: 'ks-grid', 'aria-hidden': 'true' });
  const clipped = el(body, 'g', { 'clip-path': `url(#${id}-clip)` });
  const xAxis = el(body, 'g', { class: 'ks-axis', transform: `translate(0,${PLOT.h})` });
  const yAxis = el(body, 'g', { class: 'ks-axis' });
  const marks = el(body, 'g');
  el(body, 'text', { class: 'ks-title', x: 2 - PLOT.x, y: -10 }).text(titles[1]);
  const at = { x: PLOT.w / 2, y: PLOT.h + 34, 'text-anchor': 'middle' };
  el(body, 'text', { class: 'ks-title', ...at }).text(titles[0]);
  const legend = el(body, 'g', { class: 'ks-legend' });
  legend.attr('transform', `translate(${8 - PLOT.x},${LEGEND_Y})`);
  const caption = el<SVGTextElement>(body, 'text', { class: 'ks-caption', x: 8 - PLOT.x });
  const middle = { x: W / 2, y: PLOT.y + PLOT.h / 2, 'text-anchor': 'middle' };
  const empty = el<SVGTextElement>(svg, 'text', { class: 'ks-empty', ...middle });
  const layers = { grid, clipped, xAxis, yAxis, marks, legend, caption, empty };
  return { id, svg, defs, body, ...layers, key: '' };
}

/** The skeleton shared by both plots: axes, grid, layers, legend, caption, empty state. */
export type Frame = ReturnType<typeof createFrame>;

/** Shows `message` instead of the plot, or the plot again when `message` is null. */
export function setEmpty(frame: Frame, message: string | null): void {
  frame.body.attr('display', message === null ? null : 'none');
  frame.empty.attr('display', message === null ? 'none' : null).text(message ?? '');
  if (message !== null) frame.svg.attr('aria-label', message);
}

/** The fields that fix a plot's static layers; a drag changes none of them, only `measured`. */
export type Model = { curve: string; n: number; k: number; exact: Float64Array; paper?: unknown };

/** Whether two updates share their static layers (same curve, n, k and the same arrays). */
export function sameModel(a: Model | null, b: Model | null): boolean {
  if (a === null || b === null) return false;
  const same = a.curve === b.curve && a.n === b.n && a.k === b.k;
  return same && a.exact === b.exact && a.paper === b.paper;
}

/** A plot of the page: `update` with its data (null: the prompt), `destroy` to remove it. */
export interface Plot<D> {
  update(data: D | null): void;
  readonly element: SVGSVGElement;
  destroy(): void;
}

/**
 * The lifecycle both plots share: the prompt with no data; the static layers redrawn only when the
 * curve, n, k or the exact values change (a drag frame changes only the measured marks); the marks
 * layers emptied with no data.
 */
export function plotLifecycle<D extends Model & { measured: Float64Array | null }>(
  frame: Frame,
  empty: string,
  marks: Sel[],
  drawStatic: (d: D) => void,
  drawMeasured: (m: Float64Array | null) => void,
): Plot<D> {
  let last: D | null = null;
  setEmpty(frame, empty);
  return {
    element: frame.svg.node()!,
    update(d) {
      setEmpty(frame, d ? null : empty);
      if (!d) for (const g of marks) g.selectAll('*').remove();
      if (d && !sameModel(last, d)) drawStatic(d);
      if (d) drawMeasured(d.measured);
      last = d;
    },
    destroy() {
      frame.svg.remove();
    },
  };
}

/** Paper indices `from … to` inside `[lo, hi]`: wrapped for a closed curve, else slid inside. */
function windowOf(lo: number, hi: number, from: number, to: number, wrap: boolean): number[] {
  // An open curve has nothing past its ends, so its window slides to keep its width.
  return runIndices(lo, hi, indexRun(lo, hi, from, to, wrap ? 'wrap' : 'slide'));
}

/** The control points (paper i) the decay plot shows for a move of knot k: k ± HALF. */
export function decayIndices(curve: 'open' | 'closed', n: number, k: number): number[] {
  return windowOf(0, n, k - HALF, k + HALF, curve === 'closed');
}

/** The segments (paper i) the differences plot shows: 2·HALF of them around knot k. */
export function differencesIndices(
  curve: 'open' | 'closed',
  first: number,
  count: number,
  k: number,
): number[] {
  return windowOf(first, first + count - 1, k - HALF, k + HALF - 1, curve === 'closed');
}

/** A scale from display slot (0 … len−1) to x, one slot per index, slot centres inside the plot. */
export function slotScale(len: number): X {
  return scaleLinear([-0.5, len - 0.5], [0, PLOT.w]);
}

/** Log scale over positive values: lo a power of ten but ≥ 1e−7 × max, hi = max × headroom. */
export function logScale(values: number[], headroom: number): Y {
  const ok = values.filter((v) => v > 0 && v < Number.POSITIVE_INFINITY);
  const max = Math.max(0, ...ok);
  const floor = Math.max(Math.min(...ok) / 1.5, max * 1e-7);
  const dom = max > 0 ? [10 ** Math.floor(Math.log10(floor)), max * headroom] : [1e-7, 1];
  return scaleLog(dom, [PLOT.h, 0]).clamp(true);
}

/** Whether |v| is below the log axis (zero included), so it is drawn on the bottom edge. */
export function isClipped(y: Y, v: number): boolean {
  return !(Math.abs(v) >= y.domain()[0]!);
}

/** y of |v|, or the bottom edge for a clipped value. */
export const yOf = (y: Y, v: number): number => (isClipped(y, v) ? PLOT.h : y(Math.abs(v)));

/** One mark: paper index i, display slot s, value v. */
export type Pt = { i: number; s: number; v: number };

/** Points `{ i, s, v }` of an array over a window, skipping values that are not finite. */
export function points(values: ArrayLike<number> | null, idx: number[], at = (i: number) => i) {
  if (!values) return [];
  return idx.flatMap((i, s) =>
    Number.isFinite(values[at(i)]) ? [{ i, s, v: values[at(i)]! }] : [],
  );
}

/** Keyed join of one mark per index with the test hooks `data-testid="{id}-{i}"`, `data-value`. */
export function joinMarks(g: Sel, tag: string, pts: Pt[], id: string) {
  const marks = g
    .selectAll<SVGElement, Pt>(tag)
    .data(pts, (p) => p.i)
    .join(tag);
  setChanged(marks, 'data-testid', (p) => `${id}-${p.i}`);
  setChanged(marks, 'data-value', (p) => String(p.v));
  return marks;
}

/** Tick label of a power of ten: plain for 0.01 … 100, else "1e−6" (format.ts's minus sign). */
export function tickLabel(v: number): string {
  const e = Math.round(Math.log10(v));
  return e >= -2 && e <= 2 ? significant(v, 6, true) : scientific(v, 0);
}

/** Draws axes and grid, but only when the window or the domain changed (drag frames skip it). */
export function drawAxes(frame: Frame, indices: number[], x: X, y: Y): void {
  const [lo, hi] = y.domain() as [number, number];
  const key = `${indices[0]} ${indices.length} ${indices.at(-1)} ${lo} ${hi}`;
  if (key === frame.key) return;
  frame.key = key;
  const powers: number[] = [];
  for (let e = Math.round(Math.log10(lo)); 10 ** e <= hi; e++) powers.push(10 ** e);
  const stride = Math.ceil(powers.length / 8); // at most 8 labels in 190 units
  const labelled = powers.filter((_, j) => (powers.length - 1 - j) % stride === 0);
  const yAxis = axisLeft(y).tickValues(labelled).tickSizeOuter(0);
  frame.yAxis.call(yAxis.tickFormat((v) => tickLabel(Number(v))));
  const grid = axisLeft(y).tickValues(powers).tickSize(-PLOT.w);
  frame.grid.call(grid.tickFormat(() => ''));
  frame.grid.selectAll('text').remove();
  // Label every step-th index, step from 1-2-5, so labels never collide and stay round numbers.
  const need = String(Math.max(...indices)).length * 7.5 + 8;
  const slotW = PLOT.w / indices.length;
  const step = [1, 2, 5, 10, 20, 50, 100, 200, 500].find((s) => s * slotW >= need) ?? 1000;
  // A wrapped window puts n and 0 side by side: keep labels at least `step` slots apart.
  const slots: number[] = [];
  for (const [s, i] of indices.entries())
    if (i % step === 0 && !(s - slots.at(-1)! < step)) slots.push(s);
  const xAxis = axisBottom(x).tickValues(slots).tickSizeOuter(0);
  frame.xAxis.call(xAxis.tickFormat((s) => String(indices[Number(s)])));
}

/** One legend entry: swatch path (class, which is also its key; path data; fill), label, superscript. */
export type LegendEntry = { cls: string; d: string; label: string; sup?: string; fill?: string };

/** Lays out the legend in two columns, then the caption lines under it, and sizes the viewBox. */
export function drawLegendAndCaption(frame: Frame, entries: LegendEntry[], lines: string[]): void {
  const items = frame.legend
    .selectAll<SVGGElement, LegendEntry>('g')
    .data(entries, (d) => d.cls)
    .join((enter) => {
      const g = enter.append('g');
      g.append('path').attr('transform', 'translate(6,0)');
      g.append('text').attr('x', 17).attr('dy', '0.35em');
      return g;
    })
    .attr('transform', (_, j) => `translate(${(j % 2) * (W / 2)},${Math.floor(j / 2) * ROW})`);
  const swatch = items.select('path').attr('class', (d) => d.cls);
  swatch.attr('d', (d) => d.d).attr('fill', (d) => d.fill ?? null);
  const text = items.select('text').text((d) => d.label);
  const sup = text.filter((d) => d.sup !== undefined).append('tspan');
  sup.attr('class', 'ks-sup').attr('dy', '-0.45em');
  sup.text((d) => d.sup ?? '');
  const top = LEGEND_Y + Math.ceil(entries.length / 2) * ROW + 4;
  const tspans = frame.caption.attr('y', top).selectAll('tspan').data(lines).join('tspan');
  tspans.attr('x', 8 - PLOT.x).attr('dy', (_, j) => (j === 0 ? 0 : LINE));
  tspans.text((d) => d);
  frame.svg.attr('viewBox', `0 0 ${W} ${PLOT.y + top + LINE * (lines.length - 1) + 8}`);
}
