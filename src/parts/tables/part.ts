import type { PartMessages } from '../../i18n/index.ts';
import { compareOf } from '../../model/state.ts';
import { whenIdle } from '../../view/idleWrite.ts';
import { EndsView } from '../../view/panels/endsView.ts';
import { Tables } from '../../view/panels/tables.ts';
import { adoptPartStyles } from '../../view/styles/index.ts';
import css from '../../view/styles/tables.css?inline';
import type { PartFactory } from '../part.ts';

/**
 * Tables 1 and 2 (mᵢ and Dᵢ, exact and as printed) and, under Table 1, the three end conditions
 * side by side. A drag frame asks for the measured columns only, refreshed when the page is idle.
 */
export const createTablesPart =
  (P: PartMessages): PartFactory =>
  (host, slots) => {
    const t1 = slots.get('table1') ?? null;
    const t2 = slots.get('table2') ?? null;
    adoptPartStyles((t1 ?? t2)!, css, 0);
    const { controller: c, strings: D } = host;
    // A read-only widget's empty tables say the figure is fixed, not "drag a knot".
    const words = host.readonly ? { ...P.tables, empty: D.readonly.tablesEmpty } : P.tables;
    const tables = new Tables(t1, t2, words, {
      checkPaper: host.checkPaper,
      onCheckPaper: (on) => host.onCheckPaper(on),
    });
    const ends = t1 ? new EndsView(t1.parentElement ?? t1, D.ends) : null;
    // The measured columns change only in their last digits during a drag (Q′ − Q is linear in
    // ΔP): refreshed when the page is idle, never inside a frame (issue 23); a render drops a
    // refresh still waiting.
    let waiting: (() => void) | null = null;
    const drop = () => {
      waiting?.();
      waiting = null;
    };
    return {
      render() {
        drop();
        tables.setCompare(compareOf(c.state));
        tables.render(c.model);
        ends?.render(c.model);
      },
      frame() {
        waiting ??= whenIdle(host.win, () => {
          waiting = null;
          tables.updateMeasured(c.model);
        });
      },
      destroy() {
        drop();
        ends?.destroy();
        tables.destroy();
      },
    };
  };
