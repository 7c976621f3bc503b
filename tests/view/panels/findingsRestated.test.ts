// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { enDegreeFindings } from '../../../src/i18n/degrees/en.ts';
import { enParts } from '../../../src/i18n/parts/en.ts';
import type { AppState } from '../../../src/model/state.ts';
import { restate } from '../../../src/parts/findings/restate.ts';
import { createFindingsPanel, valueText } from '../../../src/view/panels/findingsPanel.ts';

// Issue 27: beyond the paper's cubic the panel shows the findings restated at the curve's degree
// (tests/model/degreeFindings.test.ts checks their numbers against scipy), under their own heading.

/** A uniform loop of 40 knots on the unit circle, knot 3 moved: degree 5. */
const loop: AppState = {
  curve: 'closed',
  knots: Float64Array.from({ length: 80 }, (_, i) =>
    (i % 2 ? Math.sin : Math.cos)((2 * Math.PI * Math.floor(i / 2)) / 40),
  ),
  k: 3,
  d: [0.1, 0],
  degree: 5,
};

describe('the findings panel with restated findings', () => {
  it('shows the restated three under their heading, and the paper’s four again after', () => {
    const box = document.createElement('div');
    const panel = createFindingsPanel(box);
    const found = restate(loop, 3, enDegreeFindings)!;
    const heading = enParts.findingsPanel.headingDegree(5, 'uniform');
    panel.update('closed', 39, 3, null, 'paper', { heading, findings: found });
    const ids = () => [...box.querySelectorAll('li')].map((li) => li.getAttribute('data-testid'));
    expect(box.querySelector('h2')!.textContent).toBe(heading);
    expect(ids()).toEqual([
      'finding-degree-centre',
      'finding-degree-ratio',
      'finding-degree-reach',
    ]);
    expect(box.textContent).toContain(valueText(found[0]!, 'limit'));
    expect(box.textContent).not.toContain('{');
    panel.update('closed', 39, 3);
    expect(box.querySelector('h2')!.textContent).toBe(enParts.findingsPanel.heading);
    expect(ids()).toEqual([
      'finding-centre',
      'finding-symmetry',
      'finding-ratio',
      'finding-falloff',
    ]);
  });
});
