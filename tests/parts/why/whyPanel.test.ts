// @vitest-environment happy-dom
import { describe, expect, it, vi } from 'vitest';
import { jaTeach } from '../../../src/i18n/all.ts';
import { buildModel } from '../../../src/model/model.ts';
import { presetState } from '../../../src/model/presets.ts';
import { WHY_STEPS } from '../../../src/model/why.ts';
import { WhyPanel } from '../../../src/parts/why/whyPanel.ts';
import { denseMultipliers } from '../../spline/dense.ts';

const S3 = Math.sqrt(3);

/** A panel in a fresh document; `live`: in the window's own (one with timers, for Play). */
function mount(step = 1, reduced = false, live = false) {
  const doc = live ? document : document.implementation.createHTMLDocument('');
  const box = doc.createElement('section');
  doc.body.append(box);
  const onStep = vi.fn();
  const onFig3 = vi.fn();
  const panel = new WhyPanel(box, { step, onStep, onFig3, reducedMotion: () => reduced });
  const hook = (id: string) => box.querySelector<HTMLElement>(`[data-testid="${id}"]`);
  const value = (id: string) => Number(hook(id)!.getAttribute('data-value'));
  return { doc, box, panel, onStep, onFig3, hook, value };
}

describe('the why panel', () => {
  it('carries the computed b_i, the footnote errors and the current curve’s m_k in its hooks', () => {
    const { panel, hook, value } = mount();
    panel.render(buildModel(presetState('fig2')!));
    [1, 5, 19, 71, 265, 989, 3691, 13775, 51409, 191861].forEach((b, j) => {
      expect(value(`b-${j + 1}`)).toBe(b);
    });
    const printed = [2.54e-1, 1.79e-2, 1.28e-3, 9.2e-5, 6.61e-6];
    printed.forEach((e, j) => {
      expect(Number(value(`footnote-${j + 2}`).toPrecision(3))).toBe(e);
    });
    // Full precision, String(v): the relative error of 1/5 against 2 − √3.
    expect(hook('footnote-2')!.getAttribute('data-value')).toBe(String((2 - S3 - 0.2) / (2 - S3)));
    const dense = denseMultipliers(12, 6, 'paper')!;
    expect(value('why-mk')).toBeCloseTo(dense[6]!, 12);
    expect(value('why-ratio-7')).toBeCloseTo(dense[7]! / dense[6]!, 12);
    for (let i = 0; i <= 12; i++)
      if (hook(`why-back-${i}`)) expect(value(`why-back-${i}`)).toBeCloseTo(dense[i]!, 12);
    expect(value('why-end-1')).toBeCloseTo(denseMultipliers(12, 1, 'paper')![1]!, 12);
    // Why row 4 on: the footnote's error falls by (2 + √3)² per row.
    expect(value('why-fold')).toBeCloseTo((2 + S3) ** 2, 1);
    expect(hook('why-fold')!.textContent).toContain('1.28 × 10⁻³');
    for (let s = 1; s <= WHY_STEPS; s++) expect(hook(`why-step-${s}`)).not.toBeNull();
  });

  it('numbers follow the curve: another knot, another m_k; a closed curve, exact symmetry', () => {
    const { panel, value } = mount();
    panel.render(buildModel({ ...presetState('fig2')!, k: 2 }));
    expect(value('why-mk')).toBeCloseTo(denseMultipliers(12, 2, 'paper')![2]!, 12);
    panel.render(buildModel(presetState('fig3')!));
    expect(value('why-closed-mk')).toBeCloseTo(1.732051, 6);
    for (let j = 1; j <= 5; j++) expect(value(`why-plus-${j}`)).toBe(value(`why-minus-${j}`));
  });

  it('steps by buttons, tabs and ← →, with aria-current, and reports each change', () => {
    const { panel, hook, onStep, box } = mount(3);
    panel.render(buildModel(presetState('fig2')!));
    const visible = () => [1, 2, 3, 4].filter((s) => !hook(`why-step-${s}`)!.hidden);
    expect(visible()).toEqual([3]);
    expect(hook('why-tab-3')!.getAttribute('aria-current')).toBe('step');
    hook('why-next')!.click();
    expect(visible()).toEqual([4]);
    expect(onStep).toHaveBeenLastCalledWith(4);
    expect((hook('why-next') as HTMLButtonElement).disabled).toBe(true);
    const root = hook('why')!;
    const key = (k: string) =>
      root.dispatchEvent(new KeyboardEvent('keydown', { key: k, bubbles: true }));
    key('ArrowLeft');
    key('ArrowLeft');
    expect(visible()).toEqual([2]);
    expect(onStep).toHaveBeenLastCalledWith(2);
    hook('why-tab-1')!.click();
    expect(visible()).toEqual([1]);
    expect(hook('why-tab-1')!.getAttribute('aria-current')).toBe('step');
    expect(hook('why-tab-3')!.hasAttribute('aria-current')).toBe(false);
    const calls = onStep.mock.calls.length;
    panel.setStep(4); // from the link: shown, not reported back
    expect(visible()).toEqual([4]);
    expect(onStep.mock.calls.length).toBe(calls);
    expect(box.querySelector('[data-testid="why-position"]')!.textContent).toContain('4');
  });

  it('steps the elimination: the diagonal after each stage is the next pivot; no Play with reduced motion', () => {
    const { panel, hook, value, box } = mount(2, true);
    panel.render(buildModel(presetState('fig2')!));
    expect(hook('why-play')).toBeNull();
    const diag = (r: number) =>
      Number(
        box
          .querySelector(`[data-testid="why-row-${r}"]`)!
          .querySelectorAll('td')
          [r - 1]!.getAttribute('data-value'),
      );
    expect(diag(2)).toBe(4);
    hook('why-stage-on')!.click();
    expect(value('why-stage')).toBe(1);
    expect(diag(2)).toBeCloseTo(19 / 5, 12);
    for (let j = 0; j < 20; j++) hook('why-stage-on')!.click();
    expect(value('why-stage')).toBe(10);
    expect(diag(4)).toBeCloseTo(4 - 19 / 71, 12);
    expect(diag(11)).toBeCloseTo(value('why-pivot-11'), 12);
    // A drag frame's render keeps the stage.
    panel.render(buildModel(presetState('fig2')!));
    expect(value('why-stage')).toBe(10);
  });

  it('step 4 calls k the middle knot only when 2k = n (not at k = 1 or n − 1, with no pairs)', () => {
    const { panel, box } = mount(4);
    const middle = 'k is its middle knot';
    for (const [k, said] of [
      [1, false],
      [11, false],
      [3, false],
      [6, true],
    ] as const) {
      panel.render(buildModel({ ...presetState('fig2')!, k }));
      expect(box.textContent!.includes(middle), `k = ${k}`).toBe(said);
    }
  });

  it('the move line uses the curve’s own m_k: natural ends at k = 1 give m₁ = 1 (dense), not 1.268', () => {
    const { panel, value } = mount();
    const model = buildModel({ ...presetState('fig2')!, end: 'natural', k: 1, d: [3, 4] });
    panel.render(model);
    const m1 = denseMultipliers(12, 1, 'natural')![1]!;
    expect(m1).toBeCloseTo(1, 12);
    expect(value('why-move')).toBeCloseTo(Math.abs(m1) * 5, 12);
    // The derivation's own m_k stays the paper's ends'.
    expect(value('why-mk')).toBeCloseTo(denseMultipliers(12, 1, 'paper')![1]!, 12);
  });

  it('says which m_k is which under other ends: the paper ends’ above, the curve’s own in the move line', () => {
    const { panel, hook } = mount();
    panel.render(buildModel({ ...presetState('fig2')!, end: 'natural', k: 1, d: [3, 4] }));
    expect(hook('why-mk')!.textContent).toMatch(
      /^With the paper’s ends \(Q₀ = Q₁\), this n and k: mₖ = 1\.26/,
    );
    expect(hook('why-move')!.textContent).toBe(
      'Your move: |ΔPₖ| = 5.00, so Qₖ moved |ΔQₖ| = mₖ |ΔPₖ| = 5.00, with this curve’s own natural ends, whose mₖ is 1.000000.',
    );
    // With the paper's own ends neither says so.
    panel.render(buildModel({ ...presetState('fig2')!, k: 1, d: [3, 4] }));
    expect(hook('why-mk')!.textContent).toMatch(/^This curve: mₖ = 1\.26/);
    expect(hook('why-move')!.textContent).not.toContain('own');
  });

  it('step 1 says 0.268 times; step 2 the distance from 2 − √3 (3.44 × 10⁻⁴) and the relative error (1.28 × 10⁻³) apart', () => {
    const { panel, box, hook } = mount();
    panel.render(buildModel(presetState('fig2')!));
    expect(box.textContent).toContain('to about 0.268 times what it was');
    const b3b4 = 19 / 71;
    const dist = Math.abs(b3b4 - (2 - S3));
    expect(dist.toPrecision(3)).toBe('0.000344');
    expect((dist / (2 - S3)).toPrecision(3)).toBe('0.00128');
    expect(hook('why-fold')!.textContent).toContain(
      'within 3.44 × 10⁻⁴ of 2 − √3 (a relative error of 1.28 × 10⁻³)',
    );
  });

  it('step 4 says how far an open curve’s pairs differ, by the findings’ rule, and that k = 1 has none', () => {
    const { panel, hook } = mount(4);
    const said = (k: number) => {
      panel.render(buildModel({ ...presetState('fig2')!, k }));
      return hook('why-open-symmetry')!;
    };
    // k = 2: 6.8 % of m₂, which the findings panel calls "not nearly symmetric".
    expect(said(2).getAttribute('data-kind')).toBe('lopsided');
    expect(said(2).textContent).toContain('differ by up to 6.8 % of mₖ, not nearly symmetric');
    expect(said(2).textContent).not.toContain('a little');
    expect(said(1).getAttribute('data-kind')).toBe('none');
    expect(said(1).textContent).toContain('there is no pair to compare');
    expect(said(11).getAttribute('data-kind')).toBe('none');
    expect(said(6).getAttribute('data-kind')).toBe('middle');
    expect(said(5).getAttribute('data-kind')).toBe('nearly');
    expect(said(5).textContent).toMatch(
      /differ by at most [\d.]+(?: × 10[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)? % of mₖ, nearly symmetric/,
    );
  });

  it('step 3 shows the end multipliers of this n and their limits, 3 − √3 and √3 − (2√3 − 3)(2 − √3)²', () => {
    const { panel, value } = mount(3);
    panel.render(buildModel(presetState('fig2')!));
    expect(value('why-end-2')).toBeCloseTo(denseMultipliers(12, 2, 'paper')![2]!, 12);
    expect(value('why-limit-1')).toBeCloseTo(3 - S3, 14);
    expect(value('why-limit-2')).toBeCloseTo(S3 - (2 * S3 - 3) * (2 - S3) ** 2, 14);
    // A closed curve: the exact column is the open system's dense solve.
    panel.render(buildModel(presetState('fig3')!));
    const dense = denseMultipliers(11, 6, 'paper')!;
    for (let i = 1; i <= 11; i++) expect(value(`why-exact-${i}`)).toBeCloseTo(dense[i]!, 12);
  });

  it('the stage label names the pivot a′₃₃, and a′₁₀,₁₀ with a comma at two digits', () => {
    const { panel, hook } = mount(2, true);
    panel.render(buildModel(presetState('fig2')!));
    for (let j = 0; j < 3; j++) hook('why-stage-on')!.click();
    expect(hook('why-stage')!.textContent).toContain('(1/a′₃₃)');
    for (let j = 0; j < 7; j++) hook('why-stage-on')!.click();
    expect(hook('why-stage')!.textContent).toContain('(1/a′₁₀,₁₀)');
  });

  it('playing goes on after a render: the timer steps the table now on the page', () => {
    vi.useFakeTimers();
    try {
      const { panel, hook, value, box } = mount(2, false, true);
      const model = buildModel(presetState('fig2')!);
      panel.render(model);
      hook('why-play')!.click();
      vi.advanceTimersByTime(900);
      expect(value('why-stage')).toBe(1);
      panel.render(model); // a new table, same n and k: the stage and the play go on
      expect(value('why-stage')).toBe(1);
      expect(hook('why-play')!.getAttribute('aria-pressed')).toBe('true');
      vi.advanceTimersByTime(1800);
      expect(value('why-stage')).toBe(3);
      const diag = Number(
        box
          .querySelector('[data-testid="why-row-4"]')!
          .querySelectorAll('td')[3]!
          .getAttribute('data-value'),
      );
      expect(diag).toBeCloseTo(4 - 19 / 71, 12);
      vi.advanceTimersByTime(900 * 20);
      expect(value('why-stage')).toBe(10);
      expect(hook('why-play')!.getAttribute('aria-pressed')).toBe('false');
      panel.destroy();
      box.remove();
    } finally {
      vi.useRealTimers();
    }
  });

  it('speaks Japanese when given its strings', () => {
    const doc = document.implementation.createHTMLDocument('');
    const box = doc.createElement('div');
    new WhyPanel(box, {
      strings: jaTeach.why,
      step: 1,
      onStep() {},
      onFig3() {},
      reducedMotion: () => false,
    }).render(buildModel(presetState('fig2')!));
    expect(box.textContent).toContain('なぜ √3');
    expect(box.textContent).not.toContain('Away from');
  });

  it('Japanese step 4 on an open curve does not fix k and then say “for every k”', () => {
    const doc = document.implementation.createHTMLDocument('');
    const box = doc.createElement('div');
    new WhyPanel(box, {
      strings: jaTeach.why,
      step: 4,
      onStep() {},
      onFig3() {},
      reducedMotion: () => false,
    }).render(buildModel({ ...presetState('fig2')!, k: 3 }));
    expect(box.textContent).not.toContain('どの k でも');
    expect(box.textContent).toContain('閉曲線は k がどこにあっても対称です');
  });
});
