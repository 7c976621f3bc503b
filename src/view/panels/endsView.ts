import { select } from 'd3-selection';
import { enParts, type PartMessages } from '../../i18n/parts/en.ts';
import { type EndsRow, endsCompared } from '../../model/ends.ts';
import type { Model } from '../../model/model.ts';
import { ENDS, openCentreLimit } from '../../spline/index.ts';
import { fixedOrNone } from '../format.ts';

const f4 = (v: number | null) => fixedOrNone(v, 4);

/**
 * "Ends compared": a disclosure under Table 1 that lays the three end conditions' m_i
 * and D_i side by side for the current open curve and move, near the moved knot. Computed only
 * while open (three O(n) solves); hidden for a closed curve or with no move.
 */
export class EndsView {
  private readonly details: HTMLDetailsElement;
  private model: Model | null = null;

  constructor(
    container: HTMLElement,
    private readonly strings: PartMessages['ends'] = enParts.ends,
  ) {
    const d = select(container)
      .append('details')
      .attr('class', 'ks-ends')
      .attr('data-testid', 'ends');
    d.append('summary').text(strings.summary);
    this.details = d.node()!;
    this.details.addEventListener('toggle', () => this.draw());
  }

  render(model: Model): void {
    this.model = model;
    this.details.hidden = model.curve !== 'open' || model.k === null || model.mode === 'control';
    this.draw();
  }

  destroy(): void {
    this.details.remove();
  }

  private draw(): void {
    const model = this.model;
    const body = select(this.details);
    body.selectAll(':scope > :not(summary)').remove();
    if (!model || this.details.hidden || !this.details.open || model.k === null) return;
    const S = this.strings;
    const c = endsCompared(model.n, model.k);
    const atK = c.m.find((r) => r.i === model.k)!;
    body
      .append('p')
      .attr('data-testid', 'ends-note')
      .text(
        S.note(
          model.k,
          f4(atK.values.paper),
          f4(atK.values.natural),
          f4(atK.values['not-a-knot']),
          f4(openCentreLimit(1)),
        ),
      );
    const table = (rows: EndsRow[], kind: 'm' | 'D', caption: string) => {
      const t = body.append('table').attr('class', 'ks-table ks-ends-table');
      t.append('caption').text(caption);
      const head = t.append('thead').append('tr');
      head.append('th').attr('scope', 'col').text('i');
      for (const e of ENDS) head.append('th').attr('scope', 'col').text(S.names[e]);
      const tbody = t.append('tbody');
      for (const r of rows) {
        const tr = tbody.append('tr').attr('data-testid', `ends-${kind}-${r.i}`);
        tr.classed('ks-moved', kind === 'm' && r.i === model.k);
        tr.append('th').attr('scope', 'row').text(r.i);
        for (const e of ENDS)
          tr.append('td')
            .attr(`data-${e}`, r.values[e] === null ? '' : String(r.values[e]))
            .text(f4(r.values[e]));
      }
    };
    table(c.m, 'm', S.mCaption(model.k));
    table(c.D, 'D', S.dCaption(model.k));
  }
}
