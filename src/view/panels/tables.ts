import { select } from 'd3-selection';
import { enParts, type PartMessages } from '../../i18n/parts/en.ts';
import { catmullRomD, compareFacts } from '../../model/compare.ts';
import {
  MEASURED_DECIMALS,
  measuredDecimals,
  measuredDifference,
  measuredMultiplier,
  measuredNoise,
} from '../../model/measured.ts';
import type { Model } from '../../model/model.ts';
import { SQRT3 } from '../../spline/constants.ts';
import { round4, segmentControlIndices } from '../../spline/index.ts';
import { indexRun, runIndices } from '../../spline/moveKnot.ts';
import type { Compare } from '../figure/compare.ts';
import { fixed, fixedOrNone, NONE, percent, scientific, significant } from '../format.ts';

const f6 = (v: number | null | undefined) => fixedOrNone(v, 6);
const f4 = (v: number | null | undefined) => fixedOrNone(v, 4);
/** A size in a sentence: one decimal, scientific, no "+" in the exponent (1.2e−6). */
const e1 = (v: number) => scientific(v, 1, { plus: false });

/** Rows shown at most; longer tables show a window around k and summarise the rest. */
export const TABLE_WINDOW = 12;

const attr = (v: number | null | undefined) => (v === null || v === undefined ? '' : String(v));
/** The largest |coordinate| of a buffer (the scale of the figure's rounding). */
const maxAbs = (a: Float64Array) => a.reduce((m, v) => Math.max(m, Math.abs(v)), 0);

interface Row {
  /** Paper index (i for m, segment index for D). */
  i: number;
  /** Array index (equal to i for m; i − first for D). */
  j: number;
}

/**
 * The columns shown only when checking the paper (printed, from printed Table 1, paper formula):
 * a class on their cells, and on the notes about them; CSS hides them unless the table box has
 * CHECK_PAPER (tables.css). The cells stay in the DOM, so the rows' hooks and the CSV keep them.
 */
export const PAPER_COLUMN = 'ks-paper';
/** The class on a table box that shows the paper's columns. */
export const CHECK_PAPER = 'ks-check-paper';

/** What a table's header cell is: the paper's (shown on "check the paper") or a student's. */
const isPaperColumn = (kind: 'm' | 'D', column: number) =>
  kind === 'm' ? column === 2 || column === 3 : column >= 2 && column <= 4;

/** The tables' column policy: exact and measured, and the paper's columns on request. */
export interface TablesOptions {
  /** Show the printed values, D from the printed Table 1 and the paper's formula (default false). */
  checkPaper?: boolean;
  /** Called when the person turns "check the paper" on or off (the page remembers it). */
  onCheckPaper?(on: boolean): void;
}

/** Tables 1 and 2, live: exact, printed (the paper's own n and k only), formula, measured. */
export class Tables {
  private model: Model | null = null;
  private rows1: Row[] = [];
  private rows2: Row[] = [];
  /** The drawn rows by kind and paper index, so a drag frame finds them without a query. */
  private readonly rowEls = {
    m: new Map<number, HTMLTableRowElement>(),
    D: new Map<number, HTMLTableRowElement>(),
  };

  private readonly table1: HTMLElement;
  private readonly table2: HTMLElement;
  /** The "check the paper" switch, before the tables in their section (none when detached). */
  private readonly toggle: HTMLLabelElement | null = null;
  private compare: Compare = 'none';

  /**
   * Either table may be left out (null), not both: it is then built into a detached element.
   * When the tables sit in a section (the widget's layout), the "check the paper" switch goes
   * first in it.
   */
  constructor(
    table1: HTMLElement | null,
    table2: HTMLElement | null,
    private readonly strings: PartMessages['tables'] = enParts.tables,
    options: TablesOptions = {},
  ) {
    // The detached one belongs to the given one's document, not to the global document.
    const doc = (table1 ?? table2)?.ownerDocument;
    if (!doc) throw new Error('Tables needs at least one of its two containers.');
    this.table1 = table1 ?? doc.createElement('div');
    this.table2 = table2 ?? doc.createElement('div');
    this.setCheckPaper(options.checkPaper ?? false);
    const section = (table1 ?? table2)!.parentElement;
    if (section) {
      const label = select(section)
        .insert('label', ':first-child')
        .attr('class', 'ks-check ks-check-paper-switch');
      label
        .append('input')
        .attr('type', 'checkbox')
        .attr('data-testid', 'check-paper')
        .property('checked', options.checkPaper ?? false)
        .on('change', (e: Event) => {
          const on = (e.target as HTMLInputElement).checked;
          this.setCheckPaper(on);
          options.onCheckPaper?.(on);
        });
      label.append('span').text(strings.checkPaper);
      this.toggle = label.node();
    }
  }

  /** Shows (true) or hides the paper's columns: printed, from printed Table 1, formula. */
  setCheckPaper(on: boolean): void {
    for (const el of [this.table1, this.table2]) el.classList.toggle(CHECK_PAPER, on);
    const input = this.toggle?.querySelector('input');
    if (input) input.checked = on;
  }

  /**
   * Turns the Catmull–Rom comparison on or off: Table 2's "Catmull–Rom Dᵢ" column beside the
   * exact one (hook `data-catmull-rom` on each D row) and the paragraph under it. Redraws.
   */
  setCompare(compare: Compare): void {
    if (compare === this.compare) return;
    this.compare = compare;
    if (this.model) this.render(this.model);
  }

  /** Removes both tables and the switch. */
  destroy(): void {
    for (const el of [this.table1, this.table2]) el.replaceChildren();
    this.toggle?.remove();
    this.model = null;
  }

  /** Rebuilds both tables from the model. */
  render(model: Model): void {
    this.model = model;
    if (model.k === null || !model.exact) {
      for (const el of [this.table1, this.table2]) {
        el.replaceChildren();
        select(el)
          .append('p')
          .attr('class', 'ks-empty')
          .text(model.mode === 'control' ? this.strings.emptyControl : this.strings.empty);
      }
      this.rows1 = [];
      this.rows2 = [];
      this.rowEls.m.clear();
      this.rowEls.D.clear();
      return;
    }
    const cyclic = model.curve === 'closed';
    this.rows1 = windowRows(model.n + 1, model.k, 0, cyclic);
    const segs = model.exact.D.length;
    this.rows2 = windowRows(segs, model.k - model.first, model.first, cyclic, -0.5);
    const S = this.strings;
    // Control mode: the move of Q_k (its D gets the knot move's beside it, see build).
    const c = model.mode === 'control';
    const [cap1, cap2] = c
      ? [S.caption1Control(model), S.caption2Control(model)]
      : [S.caption1(model), S.caption2(model)];
    const [h1, h2] = [[...S.head1], [...S.head2]];
    if (c) {
      const [dq, dQ] = S.headControl;
      h1[1] = dq!;
      h2[1] = dQ!;
    }
    this.build(this.table1, cap1, h1, this.rows1, 'm', model.n + 1);
    this.build(this.table2, cap2, h2, this.rows2, 'D', segs);
    // The comparison speaks of a knot move: not in control mode.
    if (this.compare === 'catmull-rom' && !c) this.compareNote(model);
    this.updateMeasured(model);
  }

  /** Refreshes only the measured column (cheap: the visible rows), e.g. on each drag frame. */
  updateMeasured(model: Model): void {
    this.model = model;
    // Only the significant decimals of a measured value are shown (Q′ − Q cancels digits).
    const decimals = measuredDecimals(model) ?? MEASURED_DECIMALS;
    for (const r of this.rows1)
      this.setMeasured('m', r.i, measuredMultiplier(model, r.j), decimals);
    for (const r of this.rows2)
      this.setMeasured('D', r.i, measuredDifference(model, r.j), decimals);
    for (const el of [this.table1, this.table2]) this.setPrecisionNote(el, model, decimals);
  }

  /** Says, under a table, why its measured column shows fewer decimals than the exact one. */
  private setPrecisionNote(el: HTMLElement, model: Model, decimals: number): void {
    let note = el.querySelector<HTMLElement>(':scope > .ks-measured-note');
    if (decimals >= MEASURED_DECIMALS) {
      note?.remove();
      return;
    }
    if (!el.querySelector('table')) return;
    if (!note) {
      note = el.ownerDocument.createElement('p');
      note.className = 'ks-table-note ks-measured-note';
      note.dataset.testid = 'measured-precision';
      el.append(note);
    }
    if (note.dataset.decimals === String(decimals)) return;
    note.dataset.decimals = String(decimals);
    const scale = Math.max(...[model.knotsBefore, model.knotsAfter].flatMap((a) => maxAbs(a)));
    note.textContent = this.strings.measuredDigits(
      decimals,
      e1(measuredNoise(model)!),
      e1(scale),
      e1(Math.hypot(model.d[0], model.d[1])),
    );
  }

  /**
   * Writes a measured cell only when its text changes. During a drag the measured values stay
   * what they are to rounding (the change is linear in ΔP), so a drag frame costs no layout;
   * the gesture's end rebuilds the tables with every digit.
   */
  private setMeasured(kind: 'm' | 'D', i: number, v: number | null, decimals: number): void {
    const tr = this.rowEls[kind].get(i);
    if (!tr) return;
    // The last cell: Table 2 has one column more ("from printed Table 1") than Table 1.
    const cell = tr.cells[tr.cells.length - 1]!;
    const text = v === null || decimals < 0 ? NONE : fixed(v, decimals);
    if (cell.textContent === text && tr.hasAttribute('data-measured')) return;
    tr.setAttribute('data-measured', attr(v));
    cell.textContent = text;
  }

  private build(
    el: HTMLElement,
    caption: string,
    head: string[],
    rows: Row[],
    kind: 'm' | 'D',
    total: number,
  ): void {
    const model = this.model!;
    const exact = kind === 'm' ? model.exact!.m : model.exact!.D;
    const paper = model.paper ? (kind === 'm' ? model.paper.m : model.paper.D) : null;
    const printed = model.printed
      ? kind === 'm'
        ? model.printed.multipliers
        : model.printed.segments
      : null;
    // Table 2 only: D from the printed Table 1, where Table 2's printed values come from.
    const fromPrinted = kind === 'D' ? (model.fromPrinted?.D ?? null) : null;
    // Table 2's one column beside the exact D (column 2): in control mode the knot move of P_k
    // (D ÷ |ΔP_k|); with the comparison on, Catmull–Rom's D, which compares knot moves only.
    const knotD = kind === 'D' ? (model.control?.knot.D ?? null) : null;
    const cr = kind === 'D' && !knotD && this.compare === 'catmull-rom' ? catmullRomD(model) : null;
    const extra = knotD
      ? { head: this.strings.headControl[2]!, values: knotD, data: 'data-knot-move' }
      : cr
        ? { head: this.strings.crHead, values: cr, data: 'data-catmull-rom' }
        : null;
    const paperColumn = head.map((_h, c) => isPaperColumn(kind, c));
    if (extra) {
      head = [...head.slice(0, 2), extra.head, ...head.slice(2)];
      paperColumn.splice(2, 0, false);
    }
    const columns = head.length;
    el.replaceChildren();
    const rowEls = this.rowEls[kind];
    rowEls.clear();
    const table = select(el).append('table').attr('class', 'ks-table');
    table.append('caption').text(caption);
    table
      .append('thead')
      .append('tr')
      .selectAll('th')
      .data(head)
      .join('th')
      .attr('scope', 'col')
      .classed(PAPER_COLUMN, (_d, c) => paperColumn[c]!)
      .text((d) => d);
    const tbody = table.append('tbody');
    const movedIndex = kind === 'm' ? model.k : null;
    const nextToK = (i: number) => kind === 'D' && !model.control && isNextToK(model, i);
    for (const r of rows) {
      const e = exact[r.j]!;
      const p = paper ? paper[r.j]! : null;
      const pr = printed ? (printed[r.j] ?? null) : null;
      const tr = tbody
        .append('tr')
        .attr('data-testid', `${kind}-${r.i}`)
        .attr('data-exact', String(e))
        .attr('data-paper', attr(p))
        .attr('data-printed', attr(pr))
        .classed('ks-moved', r.i === movedIndex || nextToK(r.i));
      rowEls.set(r.i, tr.node()!);
      tr.append('th').attr('scope', 'row').text(r.i);
      tr.append('td').text(f6(e));
      if (extra)
        tr.attr(extra.data, String(extra.values[r.j])).append('td').text(f6(extra.values[r.j]));
      if (fromPrinted) tr.attr('data-from-printed', attr(fromPrinted[r.j]));
      const cell = tr.append('td').attr('class', PAPER_COLUMN).text(f4(pr));
      const fp = fromPrinted ? fromPrinted[r.j]! : null;
      if (pr !== null && fp !== null && round4(e) !== pr && round4(fp) === pr) {
        const reason = this.fromTable1(r.i, pr, fp, e);
        cell
          .classed('ks-differs', true)
          .attr('tabindex', 0)
          .attr('title', reason)
          .attr('data-reason', reason);
      } else if (pr !== null && round4(e) !== pr) {
        const slip = p !== null && round4(p) !== pr;
        // Seven decimals: the print, the exact value and the formula differ in the 4th–7th.
        const f7 = (v: number) => fixed(v, 7);
        const reason = this.strings.differs(
          f4(pr),
          f7(e),
          p === null ? null : f7(p),
          slip,
          p === null ? '—' : f4(round4(p)),
          pr === round4(SQRT3),
        );
        cell
          .classed('ks-differs', true)
          .attr('tabindex', 0)
          .attr('title', reason)
          .attr('data-reason', reason);
      }
      if (kind === 'D')
        tr.append('td')
          .attr('class', `ks-from-printed ${PAPER_COLUMN}`)
          .text(f6(fp))
          .attr('title', fp === null ? null : this.strings.fromPrintedHelp);
      tr.append('td')
        .attr('class', PAPER_COLUMN)
        .text(paper ? f6(p) : '—')
        .attr('title', paper ? null : this.strings.noPaper);
      tr.append('td').text('—');
    }
    const hidden = total - rows.length;
    if (hidden > 0) {
      const outside = maxOutside(exact, rows);
      tbody
        .append('tr')
        .attr('class', 'ks-more')
        .append('td')
        .attr('colspan', columns)
        .text(this.strings.more(hidden, scientific(outside, 1)));
    }
    // Table 1's rows run i = 0…n beside a knot count that differs from n: say why, once.
    if (kind === 'm')
      select(el)
        .append('p')
        .attr('class', 'ks-table-note')
        .attr('data-testid', 'n-note')
        .text(this.strings.nNote(model.curve, model.n, model.end));
    const fromP = model.fromPrinted;
    if (kind === 'D' && fromP) {
      const count = (p: typeof fromP.here) => ({
        from: p.fromPrinted.matches,
        exact: p.exact.matches,
        total: p.fromPrinted.total,
      });
      const both = count(fromP.both);
      select(el)
        .append('p')
        .attr('class', `ks-table-note ${PAPER_COLUMN}`)
        .attr('data-testid', 'table2-provenance')
        .attr('data-reproduced', `${both.from}/${both.total}`)
        .attr('data-exact-reproduced', `${both.exact}/${both.total}`)
        .text(this.strings.provenance(count(fromP.here), both, both.from === both.total));
    }
  }

  /** The comparison's paragraph under Table 2, every number computed for this curve and move. */
  private compareNote(model: Model): void {
    const f = compareFacts(model);
    if (!f) return;
    const pct = (d: number) => (d === 1 ? '1' : percent(d, d < 1e-3 ? 3 : 1));
    select(this.table2)
      .append('p')
      .attr('class', 'ks-table-note')
      .attr('data-testid', 'compare-note')
      .attr('data-cr-jump', String(f.crJump.jump))
      .attr('data-b-jump', String(f.bJump))
      .text(
        this.strings.compareNote(
          f.crChanged.map(pct),
          f.segments,
          f.bChanged,
          f.third ? pct(f.third.d) : null,
          significant(f.crJump.jump, 3),
          f.crJump.k,
          e1(f.bJump),
        ) + (model.curve === 'open' ? ` ${this.strings.crOpenEnds}` : ''),
      );
  }

  /**
   * Why printed D_i differs from the exact one: it follows from the printed Table 1, and where
   * that Table prints an m_j of this segment unlike the exact value rounded, say which.
   */
  private fromTable1(i: number, printed: number, fromPrinted: number, exact: number): string {
    const model = this.model!;
    const S = this.strings;
    const table1 = model.fromPrinted!.m;
    const slips = segmentControlIndices(model.n + 1, model.curve, i)
      // The open curve's Q_0 and Q_n are Q_1 and Q_{n−1} again (end conditions): name each once.
      .map((c) => (model.curve === 'open' ? Math.min(Math.max(c, 1), model.n - 1) : c))
      .filter((c, at, all) => all.indexOf(c) === at)
      .filter((c) => round4(model.exact!.m[c]!) !== table1[c])
      .map((c) => S.slip(c, f4(table1[c]!), f4(round4(model.exact!.m[c]!))));
    return S.fromTable1(f4(printed), f6(fromPrinted), f6(exact), slips);
  }
}

/** The segments that end at knot k have D = 1 (open: k−1 and k; closed: k−1 and k, cyclic). */
function isNextToK(model: Model, i: number): boolean {
  if (model.k === null) return false;
  const segs = model.exact!.D.length;
  if (model.curve === 'open') return i === model.k - 1 || i === model.k;
  return i === model.k || i === (model.k - 1 + segs) % segs;
}

/** All rows for short tables; for long ones a window of TABLE_WINDOW each side of the centre (cyclic for closed). */
function windowRows(
  total: number,
  centre: number,
  first: number,
  cyclic: boolean,
  shift = 0,
): Row[] {
  const c = Math.round(centre + shift);
  const run = indexRun(0, total - 1, c - TABLE_WINDOW, c + TABLE_WINDOW, cyclic ? 'wrap' : 'slide');
  return runIndices(0, total - 1, run).map((j) => ({ i: j + first, j }));
}

/** The largest |value| outside the shown rows (what the summary row promises). */
function maxOutside(values: ArrayLike<number>, rows: Row[]): number {
  const shown = new Set(rows.map((r) => r.j));
  let m = 0;
  for (let j = 0; j < values.length; j++) if (!shown.has(j)) m = Math.max(m, Math.abs(values[j]!));
  return m;
}
