import type { PartMessages } from '../../i18n/index.ts';
import { measuredDifferences } from '../../model/measured.ts';
import { createDifferencesPlot } from '../../view/plots/differencesPlot.ts';
import { differencesIndices } from '../../view/plots/plotFrame.ts';
import { adoptPartStyles } from '../../view/styles/index.ts';
import css from '../../view/styles/plots.css?inline';
import type { PartFactory } from '../part.ts';

/**
 * The segment-difference plot: Dᵢ against i, exact and measured on the drawn curve. Drawn when
 * the move settles; a drag frame leaves it.
 */
export const createDifferencesPart =
  (P: PartMessages): PartFactory =>
  (host, slots) => {
    const box = slots.get('differences');
    if (!box) return { destroy() {} };
    adoptPartStyles(box, css, 0);
    const plot = createDifferencesPlot(box, P.differencesPlot);
    return {
      render() {
        const m = host.controller.model;
        if (m.k === null || !m.exact) {
          plot.update(null);
          return;
        }
        plot.update({
          curve: m.curve,
          n: m.n,
          k: m.k,
          first: m.first,
          exact: m.exact.D,
          measured: measuredDifferences(
            m,
            differencesIndices(m.curve, m.first, m.exact.D.length, m.k),
          ),
        });
      },
      destroy: () => plot.destroy(),
    };
  };
