import { select } from 'd3-selection';
import { en, type Messages } from '../../i18n/index.ts';
import { measuredDifference, measuredMultiplier } from '../../model/measured.ts';
import type { Model } from '../../model/model.ts';

/** Rows shown at most; longer tables show a window around k and summarise the rest. */
export const TABLE_WINDOW = 12;

const f6 = (v: number | null | undefined) => (v === null || v === undefined ? '—' : v.toFixed(6));
const f4 = (v: number | null | undefined) => (v === null || v === undefined ? '—' : v.toFixed(4));
const attr = (v: number | null | undefined) => (v === null || v === undefined ? '' : String(v));
const round4 = (v: number) => Math.round(v * 1e4) / 1e4;

interface Row {
  /** Paper index (i for m, segment index for D). */
  i: number;
  /** Array index (equal to i for m; i − first for D). */
  j: number;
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

  /** Either table may be left out (null), not both: it is then built into a detached element. */
  constructor(
    table1: HTMLElement | null,
    table2: HTMLElement | null,
    private readonly strings: Messages['tables'] = en.tables,
  ) {
    // The detached one belongs to the given one's document, not to the global document.
    const doc = (table1 ?? table2)?.ownerDocument;
    if (!doc) throw new Error('Tables needs at least one of its two containers.');
    this.table1 = table1 ?? doc.createElement('div');
    this.table2 = table2 ?? doc.createElement('div');
  }

  /** Removes both tables. */
  destroy(): void {
    for (const el of [this.table1, this.table2]) el.replaceChildren();
    this.model = null;
  }

  /** Rebuilds both tables from the model. */
  render(model: Model): void {
    this.model = model;
    if (model.k === null || !model.exact) {
      for (const el of [this.table1, this.table2]) {
        el.replaceChildren();
        select(el).append('p').attr('class', 'ks-empty').text(this.strings.empty);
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
    this.build(this.table1, S.caption1(model), S.head1, this.rows1, 'm', model.n + 1);
    this.build(this.table2, S.caption2(model), S.head2, this.rows2, 'D', segs);
    this.updateMeasured(model);
  }

  /** Refreshes only the measured column (cheap: the visible rows), e.g. on each drag frame. */
  updateMeasured(model: Model): void {
    this.model = model;
    for (const r of this.rows1) this.setMeasured('m', r.i, measuredMultiplier(model, r.j));
    for (const r of this.rows2) this.setMeasured('D', r.i, measuredDifference(model, r.j));
  }

  /**
   * Writes a measured cell only when its text changes. During a drag the measured values stay
   * what they are to rounding (the change is linear in ΔP), so a drag frame costs no layout;
   * the gesture's end rebuilds the tables with every digit.
   */
  private setMeasured(kind: 'm' | 'D', i: number, v: number | null): void {
    const tr = this.rowEls[kind].get(i);
    if (!tr) return;
    const cell = tr.cells[4]!;
    const text = f6(v);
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
      .text((d) => d);
    const tbody = table.append('tbody');
    const movedIndex = kind === 'm' ? model.k : null;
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
        .classed('ks-moved', r.i === movedIndex || (kind === 'D' && isNextToK(model, r.i)));
      rowEls.set(r.i, tr.node()!);
      tr.append('th').attr('scope', 'row').text(r.i);
      tr.append('td').text(f6(e));
      const cell = tr.append('td').text(f4(pr));
      if (pr !== null && round4(e) !== pr) {
        const slip = p !== null && round4(p) !== pr;
        // Seven decimals: the print, the exact value and the formula differ in the 4th–7th.
        const f7 = (v: number) => v.toFixed(7);
        const reason = this.strings.differs(
          f4(pr),
          f7(e),
          p === null ? null : f7(p),
          slip,
          p === null ? '—' : f4(round4(p)),
          Math.abs(pr - 1.7321) < 1e-9,
        );
        cell
          .classed('ks-differs', true)
          .attr('tabindex', 0)
          .attr('title', reason)
          .attr('data-reason', reason);
      }
      tr.append('td')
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
        .attr('colspan', 5)
        .text(this.strings.more(hidden, outside.toExponential(1)));
    }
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
  const all = total <= 2 * TABLE_WINDOW + 1;
  const rows: Row[] = [];
  if (all) {
    for (let j = 0; j < total; j++) rows.push({ i: j + first, j });
    return rows;
  }
  const c = Math.round(centre + shift);
  if (cyclic) {
    for (let o = -TABLE_WINDOW; o <= TABLE_WINDOW; o++) {
      const j = (((c + o) % total) + total) % total;
      rows.push({ i: j + first, j });
    }
    return rows;
  }
  const lo = Math.max(0, Math.min(total - 2 * TABLE_WINDOW - 1, c - TABLE_WINDOW));
  for (let j = lo; j <= lo + 2 * TABLE_WINDOW; j++) rows.push({ i: j + first, j });
  return rows;
}

/** The largest |value| outside the shown rows (what the summary row promises). */
function maxOutside(values: ArrayLike<number>, rows: Row[]): number {
  const shown = new Set(rows.map((r) => r.j));
  let m = 0;
  for (let j = 0; j < values.length; j++) if (!shown.has(j)) m = Math.max(m, Math.abs(values[j]!));
  return m;
}
