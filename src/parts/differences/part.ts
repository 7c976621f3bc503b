import type { PartMessages } from '../../i18n/index.ts';
import { measuredDifferences } from '../../model/measured.ts';
import { createDifferencesPlot } from '../../view/plots/differencesPlot.ts';
import { differencesIndices } from '../../view/plots/plotFrame.ts';
import type { PartFactory } from '../part.ts';
import { plotPart } from '../plotPart.ts';

/** The segment-difference plot: Dᵢ against i, exact and measured on the drawn curve. */
export const createDifferencesPart = (P: PartMessages): PartFactory =>
  plotPart(
    'differences',
    (box) => createDifferencesPlot(box, P.differencesPlot),
    (m) => ({
      curve: m.curve,
      n: m.n,
      k: m.k,
      first: m.first,
      exact: m.exact.D,
      measured: measuredDifferences(m, differencesIndices(m.curve, m.first, m.exact.D.length, m.k)),
    }),
  );
