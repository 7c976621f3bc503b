import type { PartMessages } from '../../i18n/index.ts';
import { describeMove } from '../../model/announce.ts';
import { createFindingsPanel } from '../../view/panels/findingsPanel.ts';
import { adoptPartStyles } from '../../view/styles/index.ts';
import css from '../../view/styles/panels.css?inline';
import { cubicOnlyLine } from '../cubicOnly.ts';
import type { PartFactory } from '../part.ts';

/** The paper's four findings, each checked against this curve's numbers. */
export const createFindingsPart =
  (P: PartMessages): PartFactory =>
  (host, slots) => {
    const box = slots.get('findings');
    if (!box) return { destroy() {} };
    adoptPartStyles(box, css, 0);
    const { strings: D } = host;
    // A read-only widget's empty panel says the figure is fixed, not "drag a knot".
    const words = host.readonly
      ? { ...P.findingsPanel, prompt: D.readonly.findingsPrompt }
      : P.findingsPanel;
    const panel = createFindingsPanel(box, words, P.findings);
    const line = cubicOnlyLine(host, box);
    return {
      render() {
        line.update();
        const m = host.controller.model;
        panel.update(
          m.curve,
          m.n,
          m.k,
          m.mode === 'control' ? describeMove(m, D.announce) : null,
          m.end,
        );
      },
      destroy: () => {
        line.remove();
        panel.destroy();
      },
    };
  };
