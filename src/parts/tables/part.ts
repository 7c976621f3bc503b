import type { PartMessages } from '../../i18n/index.ts';
import { compareOf, degreeOf, isPaperCubic, spacingOf } from '../../model/state.ts';
import { fixed } from '../../view/format.ts';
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
    const ends = t1 ? new EndsView(t1.parentElement ?? t1, P.ends) : null;
    // Beyond the uniform cubic (issue 27): one line above Table 1 says its numbers are the
    // cubic's and gives the figure's degree its own limit (mₖ and λ, Euler–Frobenius), from a
    // chunk fetched the first time a state asks for it.
    const note = t1 ? t1.ownerDocument.createElement('p') : null;
    if (note && t1) {
      note.className = 'ks-cubic-only';
      note.dataset.testid = 'table1-degree';
      note.hidden = true;
      t1.before(note);
    }
    let alive = true;
    const degreeNote = () => {
      if (!note) return;
      const s = c.state;
      note.hidden = isPaperCubic(s);
      if (note.hidden) return;
      import('../../spline/eulerFrobenius.ts').then(
        ({ cardinalMultiplier, DECAY_RATIOS }) => {
          if (!alive || isPaperCubic(c.state)) return;
          const d = degreeOf(c.state);
          note.textContent = P.tables.degreeNote(
            d,
            spacingOf(c.state),
            fixed(cardinalMultiplier(d, Number.POSITIVE_INFINITY, 0), 4),
            fixed(DECAY_RATIOS[d][0]!, 4),
          );
        },
        () => {},
      );
    };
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
        degreeNote();
      },
      frame() {
        waiting ??= whenIdle(host.win, () => {
          waiting = null;
          tables.updateMeasured(c.model);
        });
      },
      destroy() {
        alive = false;
        note?.remove();
        drop();
        ends?.destroy();
        tables.destroy();
      },
    };
  };
