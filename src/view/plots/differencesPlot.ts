import { symbol, symbolDiamond } from 'd3-shape';
import { enParts, type PartMessages } from '../../i18n/parts/en.ts';
import { overshoots } from '../../model/rules.ts';
import { CLASSES, classNameOf, classOf } from '../encoding.ts';
import { readable } from '../format.ts';
import {
  createFrame,
  differencesIndices,
  drawAxes,
  drawLegendAndCaption,
  el,
  isClipped,
  joinMarks,
  type LegendEntry,
  logScale,
  PLOT,
  type Plot,
  type Pt,
  plotLifecycle,
  points,
  setChanged,
  slotScale,
  tickLabel,
  type Y,
  yOf,
} from './plotFrame.ts';

/** What the differences plot shows: `D_i` by segment, array slot j holding segment `j + first`. */
export interface DifferencesPlotData {
  curve: 'open' | 'closed';
  n: number;
  k: number;
  first: 0 | 1;
  exact: Float64Array;
  measured: Float64Array | null;
}

/** The differences plot: `update` with the current move, `destroy` to remove it. */
export type DifferencesPlot = Plot<DifferencesPlotData>;

const r2 = (v: number) => Math.round(v * 100) / 100;

/** Creates the bar chart of D_i on a log axis, with the paper's 4% line, in `container`, worded by `strings`. */
export function createDifferencesPlot(
  container: HTMLElement,
  strings: PartMessages['differencesPlot'] = enParts.differencesPlot,
): DifferencesPlot {
  const S = strings;
  const frame = createFrame(container, 'differences-plot', [S.xTitle, S.yTitle]);
  const hatch = `${frame.id}-hatch`;
  const pattern = el(frame.defs, 'pattern', { id: hatch, width: 4, height: 4 });
  pattern.attr('patternUnits', 'userSpaceOnUse').attr('patternTransform', 'rotate(45)');
  el(pattern, 'line', { class: 'ks-hatch', x1: 1, y1: 0, x2: 1, y2: 4 });
  const knotLine = el(frame.clipped, 'line', { class: 'ks-knot-line', y1: 0, y2: PLOT.h });
  const barG = el(frame.marks, 'g');
  const overG = el(frame.marks, 'g');
  const rules = [0.04, 1].map((v) => {
    const g = el(frame.marks, 'g', { class: `ks-rule ${v < 1 ? 'ks-rule-4' : 'ks-rule-1'}` });
    g.attr('data-testid', v < 1 ? 'D-rule-4' : 'D-rule-1').attr('data-value', v);
    el(g, 'line', { x2: PLOT.w });
    el(g, 'text', { x: PLOT.w + 4, dy: '0.35em' }).text(v < 1 ? S.fourPercent : S.one);
    return { v, g };
  });
  const kLabel = el(frame.marks, 'text', { class: 'ks-k-label', y: -8, 'text-anchor': 'middle' });
  const measuredG = el(frame.marks, 'g');
  const legend: LegendEntry[] = [
    // The bars are in their D_i's class of the figure's encoding (its key is the figure's legend).
    { cls: 'ks-bar', d: 'M-5,-5h10v10h-10Z', label: S.exact, fill: CLASSES[2]!.colour },
    { cls: 'ks-bar ks-bar-k', d: 'M-5,-5h10v10h-10Z', label: S.adjacent, fill: CLASSES[4]!.colour },
    { cls: 'ks-bar-hatch', d: 'M-5,-5h10v10h-10Z', label: S.over, fill: `url(#${hatch})` },
    { cls: 'ks-measured', d: symbol(symbolDiamond, 50)()!, label: S.measured },
  ];
  let idx: number[] = [];
  let first = 0;
  let x = slotScale(1);
  let y: Y = logScale([], 1);
  let slotW = 1;
  const left = (p: Pt) => r2(x(p.s) - slotW * 0.39);
  const barCls = (base: string, p: Pt) => (isClipped(y, p.v) ? `${base} ks-clipped` : base);

  function drawStatic(d: DifferencesPlotData): void {
    const count = d.exact.length;
    const lastSeg = d.first + count - 1;
    first = d.first;
    idx = differencesIndices(d.curve, d.first, count, d.k);
    x = slotScale(idx.length);
    slotW = PLOT.w / idx.length;
    // 0.04 joins the domain so the paper's 4% line is always on the axis.
    y = logScale([...points(d.exact, idx, (i) => i - first).map((p) => p.v), 0.04], 2.5);
    drawAxes(frame, idx, x, y);
    const wrap = (i: number) => (d.curve === 'closed' ? (i + count) % count : i);
    const adjacent = new Set([wrap(d.k - 1), d.k]); // segments k−1 and k share knot P_k
    const pts = points(d.exact, idx, (i) => i - first);
    joinMarks(barG, 'rect', pts, 'D-bar')
      .attr('class', (p) => {
        const base = `ks-bar ${classNameOf(classOf(p.v))}`;
        return barCls(adjacent.has(p.i) ? `${base} ks-bar-k` : base, p);
      })
      .attr('fill', (p) => classOf(p.v).colour)
      .attr('x', left)
      .attr('width', r2(slotW * 0.78))
      .attr('y', (p) => r2(Math.min(yOf(y, p.v), PLOT.h - 1.5)))
      .attr('height', (p) => r2(Math.max(PLOT.h - yOf(y, p.v), 1.5)));
    // The findings' one threshold (rules.ts): a D above 1 by less reads 1.000000 everywhere.
    const over = pts.filter((p) => overshoots(p.v));
    joinMarks(overG, 'rect', over, 'D-over')
      .attr('class', 'ks-bar-hatch')
      .attr('fill', `url(#${hatch})`)
      .attr('x', left)
      .attr('width', r2(slotW * 0.78))
      .attr('y', (p) => r2(yOf(y, p.v)))
      .attr('height', (p) => r2(PLOT.h - yOf(y, p.v)));
    for (const { v, g } of rules) g.attr('transform', `translate(0,${r2(y(v))})`);
    const sk = idx.indexOf(d.k);
    const kx = sk >= 0 ? x(sk) - slotW / 2 : x(idx.indexOf(d.k - 1)) + slotW / 2;
    knotLine.attr('x1', r2(kx)).attr('x2', r2(kx));
    kLabel.attr('x', r2(kx)).text(S.knot(d.k));
    const lines = [S.curve(d.curve, d.n, d.k)];
    if (idx.length < count) lines.push(S.window(idx[0]!, idx.at(-1)!, d.first, lastSeg));
    const clipped = pts.filter((p) => isClipped(y, p.v)).length;
    if (clipped > 0) lines.push(S.clipped(clipped, tickLabel(y.domain()[0]!)));
    const overAll = Array.from(d.exact, (v, j) => ({ i: j + first, v })).filter((p) =>
      overshoots(p.v),
    );
    const list = overAll.slice(0, 3).map((p) => S.overItem(p.i, readable(p.v, 6)));
    if (list.length) lines.push(S.overNote(list.join(', ')));
    drawLegendAndCaption(frame, legend, lines);
    const aria = ariaLabel(d, S);
    frame.svg.attr('aria-label', list.length ? S.ariaOver(aria, lines.at(-1)!) : aria);
  }

  function drawMeasured(m: Float64Array | null): void {
    const pts = points(m, idx, (i) => i - first);
    const marks = joinMarks(measuredG, 'path', pts, 'D-measured');
    const diamond = symbol(symbolDiamond, Math.min(50, slotW * slotW * 0.5))()!;
    setChanged(marks, 'class', (p) => barCls('ks-measured', p));
    setChanged(marks, 'd', () => diamond);
    setChanged(marks, 'transform', (p) => `translate(${r2(x(p.s))},${r2(yOf(y, p.v))})`);
  }

  return plotLifecycle(frame, S.empty, [barG, overG, measuredG], drawStatic, drawMeasured);
}

/** The accessible summary: the two segments at k, the next three outward, where D drops below 4%. */
function ariaLabel(d: DifferencesPlotData, S: PartMessages['differencesPlot']): string {
  const count = d.exact.length;
  const closed = d.curve === 'closed';
  const at = (i: number) => d.exact[(closed ? (i + count) % count : i) - d.first];
  // Distance in segments from knot k: segments k−1 and k are 1 away, k−2 and k+1 are 2 away.
  const dist = (j: number) => {
    const i = j + d.first;
    const right = closed ? ((((i - d.k) % count) + count) % count) + 1 : i - d.k + 1;
    const left = closed ? ((((d.k - 1 - i) % count) + count) % count) + 1 : d.k - i;
    return closed ? Math.min(right, left) : i >= d.k ? right : left;
  };
  const far = Math.max(...Array.from(d.exact, (_, j) => dist(j)));
  const above = Math.max(0, ...Array.from(d.exact, (v, j) => (v >= 0.04 ? dist(j) : 0)));
  const away = above < far ? above + 1 : null;
  const adj = [d.k - 1, d.k].flatMap((i) => {
    const v = at(i);
    return v === undefined ? [] : [`D_${closed ? (i + count) % count : i} = ${readable(v, 4)}`];
  });
  const step = closed || d.first + count - 1 - d.k >= d.k - d.first ? 1 : -1; // the longer side
  const from = step > 0 ? d.k + 1 : d.k - 2;
  // Only segments at distance 2, 3, 4: a short loop would bring back ones already listed.
  const then = [0, 1, 2].flatMap((t) => {
    const j = (closed ? (from + step * t + count) % count : from + step * t) - d.first;
    return j >= 0 && j < count && dist(j) === t + 2 ? [readable(d.exact[j]!)] : [];
  });
  return S.aria(S.head(d.curve, d.n, d.k), adj, d.k, then, away);
}
