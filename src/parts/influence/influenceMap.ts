import { axisLeft, axisTop } from 'd3-axis';
import { scaleBand } from 'd3-scale';
import { select } from 'd3-selection';
import { subscript } from '../../i18n/en.ts';
import type { TeachMessages } from '../../i18n/index.ts';
import {
  cellOf,
  type InfluenceMatrix,
  type InfluenceWindow,
  influenceCells,
  influenceSummary,
  influenceWindow,
} from '../../model/influenceMatrix.ts';
import type { Model } from '../../model/model.ts';
import { R } from '../../spline/constants.ts';
import { knotCount, knotRange } from '../../spline/index.ts';
import { indexRun } from '../../spline/moveKnot.ts';
import { readable } from '../../view/format.ts';
import type { Part, PartHost } from '../part.ts';
import { drawInfluenceLegend } from './influenceLegend.ts';
import { influenceCellColour, scaleTop } from './influenceScale.ts';

type Strings = TeachMessages['influence'];
/** One cell: its row k, its column i and m_i. */
type Cell = [number, number, number];

/** Room for the row labels (P₁₂₃₄₅₆) and the column labels above the cells. */
const LEFT = 58;
const TOP = 30;
const PAD = 18;
/** Cell sides in px: as large as the box allows, within these. */
const CELL_MIN = 10;
const CELL_MAX = 36;
/** Cells either side of the diagonal that the live line reads out. */
const READ = 3;
/** A window of a long curve moves when the cursor comes this near its edge. */
const MARGIN = 5;
let serial = 0;

/** A number shown, to 4 significant figures unless told. */
const num = (v: number, digits = 4) => readable(v, digits);

/**
 * The row the map marks and moves from: the selected knot, else the moved one; null when neither
 * is a knot of the curve (control mode may select Q_0 or Q_n).
 */
function cursorOf(model: Model, selected: number | null): number | null {
  const [lo, hi] = knotRange(model.n, model.curve);
  for (const k of [selected, model.k]) if (k !== null && k >= lo && k <= hi) return k;
  return null;
}

/**
 * Builds the influence matrix into `slot`: a focusable heat-map (a listbox of rows: click, tap,
 * ↑/↓, Home/End select that knot through `host.select`), its colour bar, a caption computed from
 * the cells and an aria-live line with the selected row's values.
 */
export function createInfluencePart(
  host: PartHost,
  slots: ReadonlyMap<string, HTMLElement>,
  S: Strings,
): Part {
  const slot = slots.get('influence')!;
  const doc = slot.ownerDocument;
  const id = `ks-influence-${++serial}`;
  const h = doc.createElement('h2');
  h.id = `${id}-title`;
  h.textContent = S.title;
  const intro = doc.createElement('p');
  intro.className = 'ks-influence-intro';
  intro.textContent = S.intro;
  const caption = doc.createElement('div');
  caption.className = 'ks-influence-caption';
  caption.dataset.testid = 'influence-caption';
  const windowNote = doc.createElement('p');
  windowNote.className = 'ks-influence-window';
  windowNote.dataset.testid = 'influence-window';
  const box = doc.createElement('div');
  box.className = 'ks-influence-box';
  const legendBox = doc.createElement('div');
  legendBox.className = 'ks-influence-legend';
  const live = doc.createElement('p');
  live.className = 'ks-influence-live';
  live.dataset.testid = 'influence-live';
  live.setAttribute('aria-live', 'polite');
  slot.append(h, intro, caption, windowNote, box, legendBox, live);
  slot.setAttribute('aria-labelledby', h.id);

  const svg = select(box)
    .append('svg')
    .attr('class', 'ks-influence-map')
    .attr('data-testid', 'influence-map')
    .attr('tabindex', 0)
    .attr('role', 'listbox')
    .attr('aria-describedby', `${id}-live`);
  live.id = `${id}-live`;
  const colAxis = svg.append('g').attr('class', 'ks-influence-axis');
  const rowAxis = svg.append('g').attr('class', 'ks-influence-axis');
  const rowsG = svg.append('g').attr('class', 'ks-influence-rows');
  const movedMark = svg.append('rect').attr('class', 'ks-influence-moved');
  const cursorMark = svg.append('rect').attr('class', 'ks-influence-cursor');
  const focusRing = svg.append('rect').attr('class', 'ks-influence-focus');

  let matrix: InfluenceMatrix | null = null;
  let key = '';
  let cell = CELL_MAX;
  let cursor: number | null = null;
  let x = scaleBand<number>();
  let y = scaleBand<number>();
  /** The rows as drawn (kept: a selectAll would walk their 3,600 cells on every key press). */
  let rowSel = rowsG.selectAll<SVGGElement, number>('g.ks-influence-row');

  /** The cells, coloured up to `top`: redrawn only when the matrix or the cell size changes. */
  function drawCells(m: InfluenceMatrix, top: number): void {
    const rows = range(m.rows[0], m.rows[1]);
    const cols = range(m.cols[0], m.cols[1]);
    x = scaleBand(cols, [LEFT, LEFT + cols.length * cell]);
    y = scaleBand(rows, [TOP, TOP + rows.length * cell]);
    svg
      .attr('width', LEFT + cols.length * cell + PAD)
      .attr('height', TOP + rows.length * cell + PAD)
      .attr('aria-label', S.mapLabel(m.curve, knotCount(m.n, m.curve)));
    focusRing
      .attr('x', 1.5)
      .attr('y', 1.5)
      .attr('width', LEFT + cols.length * cell + PAD - 3)
      .attr('height', TOP + rows.length * cell + PAD - 3);
    // Labels on every row and column while they fit, else on every 2nd, 5th, 10th, …
    const every = (room: number) => [1, 2, 5, 10, 20, 50].find((s) => s * cell >= room) ?? 100;
    const digits = String(m.n).length;
    const colStep = every(8 * digits + 12);
    const rowStep = every(14);
    colAxis.attr('transform', `translate(0,${TOP})`).call(
      axisTop(x)
        .tickValues(cols.filter((i) => i % colStep === 0))
        .tickFormat((i) => `Q${subscript(i)}`)
        .tickSizeOuter(0),
    );
    rowAxis.attr('transform', `translate(${LEFT},0)`).call(
      axisLeft(y)
        .tickValues(rows.filter((k) => k % rowStep === 0))
        .tickFormat((k) => `P${subscript(k)}`)
        .tickSizeOuter(0),
    );
    rowSel = rowsG
      .selectAll<SVGGElement, number>('g.ks-influence-row')
      .data(rows, (k) => k)
      .join((enter) => {
        const g = enter.append('g').attr('class', 'ks-influence-row').attr('role', 'option');
        g.append('rect').attr('class', 'ks-influence-hit');
        return g;
      })
      .attr('id', (k) => `${id}-row-${k}`)
      .attr('data-k', (k) => k);
    const row = rowSel;
    row
      .select('rect.ks-influence-hit')
      .attr('x', LEFT)
      .attr('y', (k) => y(k)!)
      .attr('width', cols.length * cell)
      .attr('height', cell);
    row
      .selectAll<SVGRectElement, Cell>('rect.ks-influence-cell')
      .data(
        (k): Cell[] => cols.map((i) => [k, i, cellOf(m, k, i)]),
        (d) => d[1],
      )
      .join('rect')
      .attr('class', 'ks-influence-cell')
      .attr('data-testid', ([k, i]) => `influence-${k}-${i}`)
      .attr('data-value', ([, , v]) => String(v))
      .attr('x', ([, i]) => x(i)!)
      .attr('y', ([k]) => y(k)!)
      .attr('width', cell)
      .attr('height', cell)
      .attr('fill', ([, , v]) => influenceCellColour(v, top));
  }

  /** The marks, the live line and the rows' names: cheap, on every render. */
  function drawMarks(model: Model, m: InfluenceMatrix): void {
    const moved = model.mode === 'knot' ? model.k : null;
    const mark = (r: typeof movedMark, k: number | null) => {
      const shown = k !== null && k >= m.rows[0] && k <= m.rows[1];
      r.attr('display', shown ? null : 'none');
      if (shown)
        r.attr('x', LEFT - 1)
          .attr('y', y(k)! - 1)
          .attr('width', (m.cols[1] - m.cols[0] + 1) * cell + 2)
          .attr('height', cell + 2);
    };
    mark(movedMark, moved);
    mark(cursorMark, cursor !== moved ? cursor : null);
    rowSel
      .attr('aria-selected', (k) => String(k === cursor))
      .attr('aria-label', (k) => S.row(k, k === moved, k === cursor))
      .classed('ks-moved', (k) => k === moved)
      .classed('ks-selected', (k) => k === cursor);
    svg.attr('aria-activedescendant', cursor !== null ? `${id}-row-${cursor}` : null);
    live.textContent = cursor === null ? S.none : liveLine(m, cursor);
  }

  function liveLine(m: InfluenceMatrix, k: number): string {
    const shown: string[] = [];
    const run = indexRun(m.cols[0], m.cols[1], k - READ, k + READ, 'clamp');
    for (let i = run.from; i < run.from + run.count; i++)
      shown.push(`m${subscript(i)} = ${num(cellOf(m, k, i))}`);
    return S.live(k, shown.join(S.separator), m.width - shown.length);
  }

  function drawCaption(m: InfluenceMatrix, row: number): void {
    const s = influenceSummary(m, row);
    const lines = [
      s.zeros === 0 ? S.full(s.cells, num(s.smallest, 2)) : S.zeros(s.zeros, s.cells),
      S.band(s.row, num(s.ratio), num(R)),
      s.ends
        ? S.endsOpen(
            s.ends.first && [s.ends.first[0], num(s.ends.first[1])],
            s.ends.last && [s.ends.last[0], num(s.ends.last[1])],
            s.row,
            num(s.diagonal),
          )
        : S.endsClosed(num(s.diagonal)),
    ];
    caption.replaceChildren(
      ...lines.map((line) => {
        const p = doc.createElement('p');
        p.textContent = line;
        return p;
      }),
    );
    windowNote.hidden = m.full;
    windowNote.textContent = m.full
      ? ''
      : S.window(m.rows[0], m.rows[1], m.cols[0], m.cols[1], knotCount(m.n, m.curve));
  }

  // The box's size and scroll, kept from its observers, so a render (a key press) reads no layout:
  // only the first measures the box, once.
  let room = 0;
  let roomH = 0;
  let scrollTop = 0;
  let scrollLeft = 0;
  let revealed: number | null = null;

  /** Keeps the cursor's row (and its diagonal cell) inside the box when the map scrolls. */
  function reveal(k: number): void {
    const top = y(k);
    const left = x(k) ?? LEFT;
    if (top === undefined || roomH === 0) return;
    if (top < scrollTop + TOP) box.scrollTop = scrollTop = top - TOP;
    else if (top + cell > scrollTop + roomH) box.scrollTop = scrollTop = top + cell - roomH;
    if (left < scrollLeft + LEFT || left + cell > scrollLeft + room)
      box.scrollLeft = scrollLeft = Math.max(0, left - room / 2);
  }

  /**
   * The window to show: the one shown while the cursor stays MARGIN rows inside it (or it already
   * reaches that end of the curve), else a new one centred on the cursor — so ↑/↓ redraw the
   * 3,600 cells once in 25 presses, not on each.
   */
  function windowFor(model: Model, centre: number): InfluenceWindow {
    const m = matrix;
    const [lo, hi] = knotRange(model.n, model.curve);
    if (m && !m.full && m.curve === model.curve && m.n === model.n && m.end === model.end) {
      const [r0, r1] = m.rows;
      if (
        centre >= r0 &&
        centre <= r1 &&
        (centre >= r0 + MARGIN || r0 === lo) &&
        (centre <= r1 - MARGIN || r1 === hi)
      )
        return m;
    }
    return influenceWindow(model.n, model.curve, centre);
  }

  function render(): void {
    const model = host.controller.model;
    cursor = cursorOf(model, host.controller.selected);
    const [lo, hi] = knotRange(model.n, model.curve);
    const centre = cursor ?? Math.round((lo + hi) / 2);
    const w = windowFor(model, centre);
    if (room === 0) {
      room = box.clientWidth || 640;
      roomH = box.clientHeight;
    }
    const cols = w.cols[1] - w.cols[0] + 1;
    const size = Math.max(CELL_MIN, Math.min(CELL_MAX, Math.floor((room - LEFT - PAD) / cols)));
    // The multipliers depend on n, the curve and the end condition only (the knots' positions do
    // not enter A: a uniform spline), and the window on k: so the matrix is recomputed and its
    // cells redrawn only when one of those (or the box's width) changes — never on a drag frame,
    // which moves knots and nothing else (the part has no frame).
    const next = `${model.curve} ${model.n} ${model.end} ${w.rows[0]} ${w.cols[0]} ${Math.round(room)}`;
    if (next !== key) {
      key = next;
      cell = size;
      matrix = influenceCells(model.n, model.curve, model.end, w);
      const top = scaleTop(matrix.values);
      drawInfluenceLegend(legendBox, S, Math.max(200, Math.min(380, room - 40)), top);
      drawCells(matrix, top);
      revealed = null;
    }
    if (!matrix) return;
    drawCaption(matrix, centre);
    drawMarks(model, matrix);
    if (cursor !== null && cursor !== revealed) reveal(cursor);
    revealed = cursor;
  }

  const onKey = (e: KeyboardEvent) => {
    const model = host.controller.model;
    const [lo, hi] = knotRange(model.n, model.curve);
    const from = cursor ?? lo - 1;
    const to =
      e.key === 'ArrowUp'
        ? Math.max(lo, from - 1)
        : e.key === 'ArrowDown'
          ? Math.min(hi, Math.max(lo, from + 1))
          : e.key === 'Home'
            ? lo
            : e.key === 'End'
              ? hi
              : null;
    if (to === null) return;
    e.preventDefault();
    e.stopPropagation();
    if (to !== cursor) host.select(to);
  };
  const onClick = (e: Event) => {
    const row = (e.target as Element).closest?.('g.ks-influence-row');
    const k = row ? Number(row.getAttribute('data-k')) : Number.NaN;
    if (Number.isInteger(k)) host.select(k);
  };
  const el = svg.node()!;
  el.addEventListener('keydown', onKey);
  el.addEventListener('click', onClick);
  const onScroll = () => {
    scrollTop = box.scrollTop;
    scrollLeft = box.scrollLeft;
  };
  box.addEventListener('scroll', onScroll, { passive: true });
  const Observer = doc.defaultView?.ResizeObserver;
  const resize = Observer
    ? new Observer((entries) => {
        const r = entries[0]?.contentRect;
        if (!r || r.width === 0) return;
        roomH = r.height;
        if (Math.abs(r.width - room) > 1) {
          room = r.width;
          render();
        }
      })
    : null;
  resize?.observe(box);

  return {
    render,
    destroy: () => {
      resize?.disconnect();
      el.removeEventListener('keydown', onKey);
      el.removeEventListener('click', onClick);
      box.removeEventListener('scroll', onScroll);
      slot.replaceChildren();
    },
  };
}

/** lo, lo + 1, …, hi. */
function range(lo: number, hi: number): number[] {
  return Array.from({ length: hi - lo + 1 }, (_, j) => lo + j);
}
