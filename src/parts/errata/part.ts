import type { PartMessages } from '../../i18n/index.ts';
import { createErrataPanel } from '../../view/panels/errataPanel.ts';
import { adoptPartStyles } from '../../view/styles/index.ts';
import css from '../../view/styles/panels.css?inline';
import { cubicOnlyLine } from '../cubicOnly.ts';
import type { PartFactory } from '../part.ts';

/** The errata found in the paper, each with its check against an exact solve (run when seen). */
export const createErrataPart =
  (P: PartMessages): PartFactory =>
  (host, slots) => {
    const box = slots.get('errata');
    if (!box) return { destroy() {} };
    adoptPartStyles(box, css, 0);
    const panel = createErrataPanel(box, P.errataPanel);
    const line = cubicOnlyLine(host, box);
    return {
      render: () => line.update(),
      destroy: () => {
        line.remove();
        panel.destroy();
      },
    };
  };
