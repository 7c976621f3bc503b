import { select } from 'd3-selection';
import {
  line,
  type SymbolType,
  symbol,
  symbolCircle,
  symbolDiamond,
  symbolTriangle,
} from 'd3-shape';
import { enParts, type PartMessages } from '../../i18n/parts/en.ts';
import { R, SQRT3 } from '../../spline/constants.ts';
import { CLASSES, classNameOf, classOf } from '../encoding.ts';
import { readable } from '../format.ts';
import {
  createFrame,
  decayIndices,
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

/** What the decay plot shows: multipliers `m_i`, `i = 0 … n` (paper indexing), for one moved knot. */
export interface DecayPlotData {
  curve: 'open' | 'closed';
  n: number;
  k: number;
  exact: Float64Array;
  paper: Float64Array | null;
  measured: Float64Array | null;
}

/** The decay plot: `update` with the current move, `destroy` to remove it. */
export type DecayPlot = Plot<DecayPlotData>;

const r2 = (v: number) => Math.round(v * 100) / 100;

/** d3's triangle mirrored in y: the drawing sink flips, so ▼ is exactly ▲ upside down. */
const triangleDown: SymbolType = {
  draw(ctx, size) {
    const flip = {
      moveTo: (x: number, y: number) => ctx.moveTo(x, -y),
      lineTo: (x: number, y: number) => ctx.lineTo(x, -y),
      closePath: () => ctx.closePath(),
    };
    symbolTriangle.draw(flip as unknown as typeof ctx, size);
  },
};

/** Creates the plot of |m_i| on a log axis, marker shape for the sign, in `container`, worded by `strings`. */
export function createDecayPlot(
  container: HTMLElement,
  strings: PartMessages['decayPlot'] = enParts.decayPlot,
): DecayPlot {
  const S = strings;
  const legend: LegendEntry[] = [
    // Filled in their |m_i|'s class of the figure's encoding (its key is the figure's legend).
    { cls: 'ks-exact', d: symbol(symbolTriangle, 48)()!, label: S.exact, fill: CLASSES[3]!.colour },
    { cls: 'ks-measured', d: symbol(symbolCircle, 60)()!, label: S.measured },
    { cls: 'ks-ref', d: 'M-6,0H6', label: S.reference, sup: S.referenceExp },
  ];
  const paperEntry: LegendEntry = { cls: 'ks-paper', d: 'M-5,0H5', label: S.paper };
  const frame = createFrame(container, 'decay-plot', [S.xTitle, S.yTitle]);
  const band = el(frame.clipped, 'rect', { class: 'ks-k-band', height: PLOT.h });
  const degreeG = el(frame.clipped, 'g', { class: 'ks-degree-lines' });
  const ref = el(frame.clipped, 'path', { class: 'ks-ref' });
  // Beyond the paper (issue 27): each degree's line, on a switch under the plot; its numbers come
  // from knotshift/spline/degrees in a chunk of their own, fetched the first time it is turned on.
  let degreeModule: typeof import('./degreeLines.ts') | null = null;
  let last: DecayPlotData | null = null;
  const toggle = el<HTMLLabelElement>(select(container), 'label', { class: 'ks-degree-toggle' });
  const box = el<HTMLInputElement>(toggle, 'input', { type: 'checkbox' });
  box.attr('data-testid', 'decay-degrees');
  toggle.append('span').text(S.degreeToggle);
  box.on('change', async () => {
    degreeModule ??= await import('./degreeLines.ts');
    // The lines, and so perhaps the axis, changed: every mark again, the measured ones too.
    if (last) {
      drawStatic(last);
      drawMeasured(last.measured);
    }
  });
  const kLabel = el(frame.marks, 'text', { class: 'ks-k-label', y: -8, 'text-anchor': 'middle' });
  const paperG = el(frame.marks, 'g');
  const exactG = el(frame.marks, 'g');
  const measuredG = el(frame.marks, 'g');
  let idx: number[] = [];
  let x = slotScale(1);
  let y: Y = logScale([], 1);
  let side = 12; // marker size: shrinks with the slot so neighbours never overlap
  const at = (p: Pt) => `translate(${r2(x(p.s))},${r2(yOf(y, p.v))})`;
  const cls = (base: string, p: Pt) => (isClipped(y, p.v) ? `${base} ks-clipped` : base);

  function drawStatic(d: DecayPlotData): void {
    last = d;
    const count = d.n + 1;
    idx = decayIndices(d.curve, d.n, d.k);
    x = slotScale(idx.length);
    const values = idx.flatMap((i) => [Math.abs(d.exact[i]!), Math.abs(d.paper?.[i] ?? 0)]);
    // The other degrees' lines, when on: their peak (quintic 2.84 at k) stays inside the axis.
    const others =
      box.property('checked') && degreeModule
        ? degreeModule.degreeLines(d.curve, count, d.k, idx)
        : null;
    if (others) values.push(...others.map((l) => Math.max(...l.values)));
    y = logScale(values, 1.6);
    const lo = y.domain()[0]!;
    drawAxes(frame, idx, x, y);
    const slotW = PLOT.w / idx.length;
    side = Math.min(12, slotW * 0.95);
    const area = (side * side * SQRT3) / 4;
    const shapes = [triangleDown, symbolDiamond, symbolTriangle].map((t) => symbol(t, area)()!);
    const sk = idx.indexOf(d.k);
    band.attr('x', r2(x(sk) - slotW / 2)).attr('width', r2(slotW));
    kLabel.attr('x', r2(x(sk))).text(S.k(d.k));
    // dist(i, k) is cyclic on a closed curve: the loop has no ends (eq. (41)).
    const dist = (i: number) => {
      const a = Math.abs(i - d.k);
      return d.curve === 'closed' ? Math.min(a, count - a) : a;
    };
    const free = y.copy().clamp(false); // the clip path, not the clamp, cuts the line at the edge
    const refY = (i: number) => free(Math.max(SQRT3 * (-R) ** dist(i), lo * 1e-3));
    ref.attr('d', line<number>((_, s) => x(s), refY).digits(2)(idx));
    const degrees =
      others && degreeModule
        ? degreeModule.drawDegreeLines(degreeG, d, others, idx, x, (v) =>
            free(Math.max(v, lo * 1e-3)),
          )
        : null;
    if (!degrees) degreeG.selectAll('*').remove();
    const pts = points(d.exact, idx);
    joinMarks(exactG, 'path', pts, 'decay-point')
      .attr('transform', at)
      .attr('class', (p) => {
        const base = `ks-exact ${classNameOf(classOf(p.v))}`;
        return cls(p.i === d.k ? `${base} ks-at-k` : base, p);
      })
      .attr('fill', (p) => classOf(p.v).colour)
      .attr('d', (p) => shapes[Math.sign(p.v) + 1]!);
    joinMarks(paperG, 'line', points(d.paper, idx), 'decay-paper')
      .attr('transform', at)
      .attr('class', (p) => cls('ks-paper', p))
      .attr('x1', r2(-side * 0.75))
      .attr('x2', r2(side * 0.75));
    const lines = [S.curve(d.curve, d.n, d.k)];
    if (degrees?.caption) lines.push(degrees.caption);
    if (d.curve === 'closed') lines.push(S.cyclic);
    if (idx.length < count) lines.push(S.window(idx[0]!, idx.at(-1)!, d.n));
    const clipped = pts.filter((p) => isClipped(y, p.v)).length;
    if (clipped > 0) lines.push(S.clipped(clipped, tickLabel(lo)));
    const entries = d.paper ? [...legend, paperEntry] : legend;
    drawLegendAndCaption(frame, degrees ? [...entries, ...degrees.entries] : entries, lines);
    frame.svg.attr('aria-label', ariaLabel(d, S));
  }

  function drawMeasured(m: Float64Array | null): void {
    const ring = symbol(symbolCircle, side * side * 0.9)()!;
    const marks = joinMarks(measuredG, 'path', points(m, idx), 'decay-measured');
    setChanged(marks, 'transform', at);
    setChanged(marks, 'class', (p) => cls('ks-measured', p));
    setChanged(marks, 'd', () => ring);
  }

  return plotLifecycle(frame, S.empty, [paperG, exactG, measuredG], drawStatic, drawMeasured);
}

/** The accessible summary: the peak, its next two neighbours and their ratio, from exact values. */
function ariaLabel(d: DecayPlotData, S: PartMessages['decayPlot']): string {
  const count = d.n + 1;
  const step = d.curve === 'closed' || d.n - d.k >= d.k ? 1 : -1; // the longer side
  const wrap = (i: number) => (d.curve === 'closed' ? (i + count) % count : i);
  // On a closed curve distance 2 exists only with 5 or more control points.
  const near = [wrap(d.k + step), wrap(d.k + 2 * step)].filter(
    (i, j) => i >= 0 && i <= d.n && (d.curve === 'open' || count > 2 * (j + 1)),
  );
  const values = near.map((i) => d.exact[i]!);
  const ratio = values.length === 2 ? readable(Math.abs(values[1]! / values[0]!)) : null;
  const signs = [d.exact[d.k]!, ...values].map(Math.sign);
  const flips = signs.length > 1 && signs.every((s, j) => j === 0 || s === -signs[j - 1]!);
  const [head, peak] = [S.head(d.curve, d.n, d.k), readable(d.exact[d.k]!, 4)];
  const near2 = values.map((v) => readable(v));
  return S.aria(head, d.k, peak, near2, ratio, flips);
}
