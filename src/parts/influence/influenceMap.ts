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
  influenceWindow,
  zeroKind,
} from '../../model/influenceMatrix.ts';
import type { Model } from '../../model/model.ts';
import { knotCount, knotRange } from '../../spline/index.ts';
import { cubicOnlyLine } from '../cubicOnly.ts';
import type { Part, PartHost } from '../part.ts';
import { drawInfluenceLegend } from './influenceLegend.ts';
import { influenceCellColour, scaleTop } from './influenceScale.ts';
import { captionLines, liveLine, num } from './influenceWords.ts';
import { createRowProfile } from './rowProfile.ts';

type Strings = TeachMessages['influence'];

/** Room for the column labels above the cells, and after the last cell. */
const TOP = 30;
const PAD = 8;
/** Room for the row labels: P and the knot index's subscript digits (P₁₂ 28 px, P₁₀₀₀ 40 px). */
const leftFor = (n: number) => 16 + 6 * String(n).length;
/**
 * Cell sides in px: as large as the box allows, within these — at least a finger's 24 px in a box
 * narrower than NARROW (a phone: the map then scrolls in its bordered box), 10 px on a desktop.
 */
const CELL_MIN = 10;
const CELL_TOUCH = 24;
const NARROW = 640;
const CELL_MAX = 36;
/** A window of a long curve moves when the cursor comes this near its edge. */
const MARGIN = 5;
let serial = 0;
const SVG = 'http://www.w3.org/2000/svg';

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
 * ↑/↓, Home/End select that knot through `host.select`; ←/→, a pointer or a tap read one cell in
 * the readout line under it), its colour bar, the selected row's profile on a log axis, a caption
 * computed from the cells and an aria-live line with the selected row's values.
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
  // The value of one cell: the one pointed at, else the keyboard's (← →) on the selected row.
  const readout = doc.createElement('p');
  readout.className = 'ks-cell-readout';
  readout.dataset.testid = 'cell-readout';
  readout.setAttribute('aria-live', 'polite');
  readout.id = `${id}-readout`;
  const profileBox = doc.createElement('div');
  profileBox.className = 'ks-influence-profile-box';
  const profileTitle = doc.createElement('p');
  profileTitle.className = 'ks-influence-bar-title';
  profileBox.append(profileTitle);
  slot.append(h, intro, caption, windowNote, box, readout, legendBox, profileBox, live);
  const profile = createRowProfile(profileBox, S);
  slot.setAttribute('aria-labelledby', h.id);

  const svg = select(box)
    .append('svg')
    .attr('class', 'ks-influence-map')
    .attr('data-testid', 'influence-map')
    .attr('aria-describedby', `${id}-live ${id}-readout`);
  live.id = `${id}-live`;
  const colAxis = svg.append('g').attr('class', 'ks-influence-axis');
  const rowAxis = svg.append('g').attr('class', 'ks-influence-axis');
  const rowsG = svg.append('g').attr('class', 'ks-influence-rows');
  const movedMark = svg.append('rect').attr('class', 'ks-influence-moved');
  const cursorMark = svg.append('rect').attr('class', 'ks-influence-cursor');
  const cellMark = svg.append('rect').attr('class', 'ks-influence-cell-mark');
  const focusRing = svg.append('rect').attr('class', 'ks-influence-focus');

  let matrix: InfluenceMatrix | null = null;
  let key = '';
  let cell = CELL_MAX;
  let cursor: number | null = null;
  /**
   * The readout's cell: column `col` of row `colRow` (set by ← → and a click; on another row the
   * diagonal), or the cell a mouse points at.
   */
  let col: number | null = null;
  let colRow: number | null = null;
  let hover: [number, number] | null = null;
  let rowRoom = 28;
  let x = scaleBand<number>();
  let y = scaleBand<number>();
  /** The rows as drawn (kept: a selectAll would walk their 3,600 cells on every key press). */
  let rowSel = rowsG.selectAll<SVGGElement, number>('g.ks-influence-row');

  /** The cells, coloured up to `top`: redrawn only when the matrix or the cell size changes. */
  function drawCells(m: InfluenceMatrix, top: number): void {
    const rows = range(m.rows[0], m.rows[1]);
    const cols = range(m.cols[0], m.cols[1]);
    x = scaleBand(cols, [rowRoom, rowRoom + cols.length * cell]);
    y = scaleBand(rows, [TOP, TOP + rows.length * cell]);
    svg
      .attr('width', rowRoom + cols.length * cell + PAD)
      .attr('height', TOP + rows.length * cell + PAD)
      // A listbox and a tab stop from its first drawing on, named with it (the part draws in a task after its
      // build: an empty, nameless listbox would be read meanwhile).
      .attr('role', 'listbox')
      .attr('tabindex', 0)
      .attr('aria-label', S.mapLabel(m.curve, knotCount(m.n, m.curve)));
    focusRing
      .attr('x', 1.5)
      .attr('y', 1.5)
      .attr('width', rowRoom + cols.length * cell + PAD - 3)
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
    rowAxis.attr('transform', `translate(${rowRoom},0)`).call(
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
      .attr('data-k', (k) => k)
      .attr('transform', (k) => `translate(0,${y(k)})`);
    rowSel
      .select('rect.ks-influence-hit')
      .attr('x', rowRoom)
      .attr('width', cols.length * cell)
      .attr('height', cell);
    // The cells, 3,600 at a long curve's window: written straight to the DOM, with no y of their
    // own (the row's is its group's transform), since a d3 join of them was a third of the
    // 100-knot opening's longest task (issue 23). Nothing reads their bound data: a pointer reads
    // its cell from the test id, so a new window or cell size replaces them all.
    const xs = cols.map((i) => String(x(i)));
    const side = String(cell);
    rowSel.each(function (k) {
      const cells = doc.createDocumentFragment();
      cols.forEach((i, j) => {
        const v = cellOf(m, k, i);
        const r = doc.createElementNS(SVG, 'rect');
        r.setAttribute('class', 'ks-influence-cell');
        r.setAttribute('data-testid', `influence-${k}-${i}`);
        r.setAttribute('data-value', String(v));
        r.setAttribute('x', xs[j]!);
        r.setAttribute('width', side);
        r.setAttribute('height', side);
        r.setAttribute('fill', influenceCellColour(v, top));
        cells.append(r);
      });
      this.replaceChildren(this.firstChild!, cells);
    });
  }

  /** The marks, the live line and the rows' names: cheap, on every render. */
  function drawMarks(model: Model, m: InfluenceMatrix): void {
    const moved = model.mode === 'knot' ? model.k : null;
    const mark = (r: typeof movedMark, k: number | null) => {
      const shown = k !== null && k >= m.rows[0] && k <= m.rows[1];
      r.attr('display', shown ? null : 'none');
      if (shown)
        r.attr('x', rowRoom - 1)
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
    live.textContent = cursor === null ? S.none : liveLine(m, cursor, S);
  }

  /** The cell the readout reads: the one pointed at, else (cursor, col or the diagonal). */
  function readCell(m: InfluenceMatrix): [number, number] | null {
    if (hover && !Number.isNaN(cellOf(m, hover[0], hover[1]))) return hover;
    if (cursor === null) return null;
    const i = col !== null && colRow === cursor ? col : cursor;
    return [cursor, Math.max(m.cols[0], Math.min(m.cols[1], i))];
  }

  /** The readout line, the cell's mark and the profile's: cheap, on a pointer move or ← →. */
  function drawReadout(m: InfluenceMatrix): void {
    const at = readCell(m);
    cellMark.attr('display', at ? null : 'none');
    if (!at) {
      readout.textContent = S.readoutHint;
      readout.removeAttribute('data-value');
      return;
    }
    const [k, i] = at;
    const v = cellOf(m, k, i);
    readout.textContent = S.readout(k, i, num(v), zeroKind(m, k, i));
    readout.dataset.value = String(v);
    readout.dataset.k = String(k);
    readout.dataset.i = String(i);
    cellMark
      .attr('x', x(i)! - 1)
      .attr('y', y(k)! - 1)
      .attr('width', cell + 2)
      .attr('height', cell + 2);
    if (k === cursor) profile.mark(i);
  }

  /** The profile of the cursor's row (or, with none, the middle knot's). */
  function drawProfile(m: InfluenceMatrix, k: number): void {
    profileTitle.textContent = S.profileTitle(k);
    const at = readCell(m);
    profile.draw(m, k, at && at[0] === k ? at[1] : k, Math.max(240, Math.min(640, room)));
  }

  function drawCaption(m: InfluenceMatrix, row: number): void {
    const lines = captionLines(m, row, S);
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
  let revealFrame = 0;
  const win = doc.defaultView;

  /**
   * Keeps the cursor's row and cell (k, i) inside the box when the map scrolls; `centre` puts
   * them in its middle (the cells were just drawn: a new window has no earlier scroll to keep).
   */
  function reveal(k: number, i: number = k, centre = false): void {
    const top = y(k);
    const at = x(i) ?? rowRoom;
    if (top === undefined || roomH === 0) return;
    if (centre) {
      box.scrollTop = Math.max(0, top + cell / 2 - roomH / 2);
      box.scrollLeft = Math.max(0, at + cell / 2 - room / 2);
      scrollTop = box.scrollTop;
      scrollLeft = box.scrollLeft;
      return;
    }
    if (top < scrollTop + TOP) box.scrollTop = scrollTop = top - TOP;
    else if (top + cell > scrollTop + roomH) box.scrollTop = scrollTop = top + cell - roomH;
    if (at < scrollLeft + rowRoom || at + cell > scrollLeft + room)
      box.scrollLeft = scrollLeft = Math.max(0, at - room / 2);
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
    rowRoom = leftFor(model.n);
    const least = room < NARROW ? CELL_TOUCH : CELL_MIN;
    const size = Math.max(least, Math.min(CELL_MAX, Math.floor((room - rowRoom - PAD) / cols)));
    // The multipliers depend on n, the curve and the end condition only (the knots' positions do
    // not enter A: a uniform spline), and the window on k: so the matrix is recomputed and its
    // cells redrawn only when one of those (or the box's width) changes — never on a drag frame,
    // which moves knots and nothing else (the part has no frame).
    const next = `${model.curve} ${model.n} ${model.end} ${w.rows[0]} ${w.cols[0]} ${Math.round(room)}`;
    const drew = next !== key;
    if (drew) {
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
    drawReadout(matrix);
    drawProfile(matrix, Math.max(matrix.rows[0], Math.min(matrix.rows[1], centre)));
    if (drew) {
      // Fresh cells are not laid out yet: scrolling to them now would lay out their thousands
      // of rects inside this task (38 ms of the 100-knot opening's, issue 23), and the box's
      // height read before them is stale. The frame that lays them out anyway measures the box
      // and scrolls, before it paints.
      win?.cancelAnimationFrame(revealFrame);
      revealFrame =
        win?.requestAnimationFrame(() => {
          revealFrame = 0;
          roomH = box.clientHeight;
          if (cursor !== null) reveal(cursor, cursor, true);
          revealed = cursor;
        }) ?? 0;
      return;
    }
    if (revealFrame) return; // the frame above scrolls to the cursor as it is then
    if (cursor !== null && cursor !== revealed) reveal(cursor);
    revealed = cursor;
  }

  const onKey = (e: KeyboardEvent) => {
    const model = host.controller.model;
    const [lo, hi] = knotRange(model.n, model.curve);
    if ((e.key === 'ArrowLeft' || e.key === 'ArrowRight') && matrix && cursor !== null) {
      // Along the row: the readout's cell, not a selection (the figure keeps its knot).
      e.preventDefault();
      e.stopPropagation();
      hover = null;
      const from = readCell(matrix)![1];
      const step = e.key === 'ArrowLeft' ? -1 : 1;
      col = Math.max(matrix.cols[0], Math.min(matrix.cols[1], from + step));
      colRow = cursor;
      drawReadout(matrix);
      reveal(cursor, col);
      return;
    }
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
  /** The cell (k, i) under a pointer event, from its hook, or null. */
  const cellAt = (e: Event): [number, number] | null => {
    const hit = (e.target as Element).closest?.('rect.ks-influence-cell');
    const m = hit?.getAttribute('data-testid')?.match(/^influence-(\d+)-(\d+)$/);
    return m ? [Number(m[1]), Number(m[2])] : null;
  };
  const onClick = (e: Event) => {
    const row = (e.target as Element).closest?.('g.ks-influence-row');
    const k = row ? Number(row.getAttribute('data-k')) : Number.NaN;
    if (!Number.isInteger(k)) return;
    const at = cellAt(e);
    hover = null;
    if (at) [colRow, col] = at;
    if (k !== cursor) host.select(k);
    else if (matrix) drawReadout(matrix);
  };
  const onPointerMove = (e: PointerEvent) => {
    if (e.pointerType === 'touch') return; // a tap reads its cell by the click
    const at = cellAt(e);
    if (at?.[0] === hover?.[0] && at?.[1] === hover?.[1]) return;
    hover = at;
    if (matrix) drawReadout(matrix);
  };
  const onPointerLeave = () => {
    if (hover === null) return;
    hover = null;
    if (matrix) drawReadout(matrix);
  };
  const el = svg.node()!;
  el.addEventListener('keydown', onKey);
  el.addEventListener('click', onClick);
  el.addEventListener('pointermove', onPointerMove);
  el.addEventListener('pointerleave', onPointerLeave);
  const onScroll = () => {
    scrollTop = box.scrollTop;
    scrollLeft = box.scrollLeft;
  };
  box.addEventListener('scroll', onScroll, { passive: true });
  const Observer = doc.defaultView?.ResizeObserver;
  const resize = Observer
    ? new Observer((entries) => {
        const r = entries[0]?.contentRect;
        // Before the first render (the opening draws each part in a task of its own, issue 23)
        // the box is not drawn yet: its first render measures it, once.
        if (!r || r.width === 0 || room === 0) return;
        roomH = r.height;
        if (Math.abs(r.width - room) > 1) {
          room = r.width;
          render();
        }
      })
    : null;
  resize?.observe(box);

  const line = cubicOnlyLine(host, slot);
  return {
    render: () => {
      line.update();
      render();
    },
    destroy: () => {
      line.remove();
      resize?.disconnect();
      if (revealFrame) win?.cancelAnimationFrame(revealFrame);
      el.removeEventListener('keydown', onKey);
      el.removeEventListener('click', onClick);
      el.removeEventListener('pointermove', onPointerMove);
      el.removeEventListener('pointerleave', onPointerLeave);
      box.removeEventListener('scroll', onScroll);
      slot.replaceChildren();
    },
  };
}

/** lo, lo + 1, …, hi. */
function range(lo: number, hi: number): number[] {
  return Array.from({ length: hi - lo + 1 }, (_, j) => lo + j);
}
