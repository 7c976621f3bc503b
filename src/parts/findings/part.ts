import type { PartMessages } from '../../i18n/index.ts';
import { describeMove } from '../../model/announce.ts';
import type { Finding } from '../../model/findings.ts';
import { type AppState, isPaperCubic, spacingOf } from '../../model/state.ts';
import { createFindingsPanel } from '../../view/panels/findingsPanel.ts';
import { adoptPartStyles } from '../../view/styles/index.ts';
import css from '../../view/styles/panels.css?inline';
import { cubicOnlyLine } from '../cubicOnly.ts';
import type { PartFactory } from '../part.ts';

/**
 * The paper's four findings, each checked against this curve's numbers; beyond the paper's
 * uniform cubic (issue 27) the findings restated at the curve's degree and spacing, from a chunk
 * fetched the first time a state asks (restate.ts), while the paper's stand with the line that
 * says they are the cubic's.
 */
export const createFindingsPart =
  (P: PartMessages): PartFactory =>
  (host, slots) => {
    const box = slots.get('findings');
    if (!box) return { destroy() {} };
    adoptPartStyles(box, css, 0);
    const { strings: D } = host;
    const c = host.controller;
    // A read-only widget's empty panel says the figure is fixed, not "drag a knot".
    const words = host.readonly
      ? { ...P.findingsPanel, prompt: D.readonly.findingsPrompt }
      : P.findingsPanel;
    const panel = createFindingsPanel(box, words, P.findings);
    const line = cubicOnlyLine(host, box);
    let alive = true;
    /** Counts renders: a restatement that resolves after a newer render is dropped. */
    let asked = 0;
    const paper = () => {
      const m = c.model;
      panel.update(
        m.curve,
        m.n,
        m.k,
        m.mode === 'control' ? describeMove(m, D.announce) : null,
        m.end,
      );
    };
    const restated = (s: AppState, found: readonly Finding[]) => {
      line.hide();
      const m = c.model;
      panel.update(m.curve, m.n, s.k, null, m.end, {
        heading: P.findingsPanel.headingDegree(s.degree ?? 3, spacingOf(s)),
        findings: found,
      });
    };
    return {
      render() {
        line.update();
        const s = c.state;
        const ask = ++asked;
        if (isPaperCubic(s) || s.k === null) {
          paper();
          return;
        }
        // The restated findings come with their chunk; until then (or where the state cannot be
        // solved) the paper's stand, under the line that says so.
        import('./restate.ts').then(
          ({ restate, DEGREE_FINDINGS }) => {
            if (!alive || ask !== asked) return;
            const found = s.k === null ? null : restate(s, s.k, DEGREE_FINDINGS[host.lang]);
            if (found) restated(s, found);
            else paper();
          },
          () => alive && host.alert(D.app.partFailed('findings')),
        );
      },
      destroy: () => {
        alive = false;
        line.remove();
        panel.destroy();
      },
    };
  };
