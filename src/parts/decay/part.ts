import type { PartMessages } from '../../i18n/index.ts';
import { measuredMultipliers } from '../../model/measured.ts';
import { createDecayPlot } from '../../view/plots/decayPlot.ts';
import { decayIndices } from '../../view/plots/plotFrame.ts';
import { adoptPartStyles } from '../../view/styles/index.ts';
import css from '../../view/styles/plots.css?inline';
import type { PartFactory } from '../part.ts';

/**
 * The decay plot: |mᵢ| against i on a log scale, exact, printed and measured. Drawn when the
 * move settles; a drag frame leaves it (its measured points would cost a pass per frame).
 */
export const createDecayPart =
  (P: PartMessages): PartFactory =>
  (host, slots) => {
    const box = slots.get('decay');
    if (!box) return { destroy() {} };
    adoptPartStyles(box, css, 0);
    const plot = createDecayPlot(box, P.decayPlot);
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
          exact: m.exact.m,
          paper: m.paper?.m ?? null,
          // Measured only where the plot shows points, not over the whole curve.
          measured: measuredMultipliers(m, decayIndices(m.curve, m.n, m.k)),
        });
      },
      destroy: () => plot.destroy(),
    };
  };
