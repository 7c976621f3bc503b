import type { PartMessages } from '../../i18n/index.ts';
import { measuredMultipliers } from '../../model/measured.ts';
import { createDecayPlot } from '../../view/plots/decayPlot.ts';
import { decayIndices } from '../../view/plots/plotFrame.ts';
import type { PartFactory } from '../part.ts';
import { plotPart } from '../plotPart.ts';

/** The decay plot: |mᵢ| against i on a log scale, exact, printed and measured. */
export const createDecayPart = (P: PartMessages): PartFactory =>
  plotPart(
    'decay',
    (box) => createDecayPlot(box, P.decayPlot),
    (m) => ({
      curve: m.curve,
      n: m.n,
      k: m.k,
      exact: m.exact.m,
      paper: m.paper?.m ?? null,
      // Measured only where the plot shows points, not over the whole curve.
      measured: measuredMultipliers(m, decayIndices(m.curve, m.n, m.k)),
    }),
  );
