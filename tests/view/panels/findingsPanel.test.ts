// @vitest-environment happy-dom
import { beforeEach, describe, expect, it } from 'vitest';
import { enParts } from '../../../src/i18n/all.ts';
import { FORMULAS } from '../../../src/model/formulas.ts';
import { mathNode } from '../../../src/view/math.ts';
import { createFindingsPanel, formatNumber } from '../../../src/view/panels/findingsPanel.ts';

const MATHML_NS = 'http://www.w3.org/1998/Math/MathML';
let container: HTMLElement;

beforeEach(() => {
  document.body.replaceChildren();
  container = document.createElement('div');
  document.body.append(container);
});

const item = (id: string) => container.querySelector<HTMLElement>(`[data-testid="finding-${id}"]`)!;
const text = (id: string) => item(id).querySelector('.ks-finding-text')!.textContent!;
/** The TeX of each formula shown in an item, read back from the MathML annotation. */
const shownTex = (id: string) =>
  Array.from(item(id).querySelectorAll('annotation'), (a) => a.textContent);

describe('createFindingsPanel', () => {
  it('prompts until a knot is moved', () => {
    const panel = createFindingsPanel(container);
    panel.update('open', 12, null);
    const prompt = container.querySelector<HTMLElement>('.ks-findings-prompt')!;
    expect(prompt.hidden).toBe(false);
    expect(prompt.textContent).toBe(enParts.findingsPanel.prompt);
    expect(container.querySelectorAll('[data-testid^="finding-"]')).toHaveLength(0);
  });

  it('states the four findings for Fig. 2 (open, n = 12, k = 6) with its numbers', () => {
    const panel = createFindingsPanel(container);
    panel.update('open', 12, 6);
    expect(container.querySelector<HTMLElement>('.ks-findings-prompt')!.hidden).toBe(true);
    expect(Number(item('centre').dataset.value)).toBeCloseTo(1.732049, 6);
    expect(text('centre')).toContain('1.732');
    expect(item('centre').querySelector('sub')!.textContent).toBe('6');
    expect(item('symmetry').dataset.value).toBe('0');
    expect(item('symmetry').dataset.exact).toBe('true');
    expect(Number(item('ratio').dataset.value)).toBeCloseTo(-0.2679, 4);
    expect(text('ratio')).toContain('−0.2679');
    expect(Number(item('falloff').dataset.value)).toBeCloseTo(0.03664, 5);
    expect(text('falloff')).toMatch(/D3 = 0\.03664 and D8 = 0\.03664/);
    expect(item('falloff').dataset.below).toBe('true');
  });

  it('shows each finding’s formulas as MathML', () => {
    createFindingsPanel(container).update('open', 12, 6);
    const math = item('centre').querySelector('math')!;
    expect(math.namespaceURI).toBe(MATHML_NS);
    expect(shownTex('centre')).toEqual([FORMULAS.shift, FORMULAS.centre]);
    expect(shownTex('falloff')).toEqual([FORMULAS.difference, FORMULAS.threeAway]);
  });

  it('switches to the end case and its formulas near an open end', () => {
    const panel = createFindingsPanel(container);
    panel.update('open', 200, 1);
    expect(Number(item('centre').dataset.value)).toBeCloseTo(3 - Math.sqrt(3), 12);
    expect(Number(item('centre').dataset.valueLimit)).toBeCloseTo(3 - Math.sqrt(3), 12);
    expect(shownTex('centre')).toEqual([FORMULAS.shift, FORMULAS.end1Printed, FORMULAS.end1Limit]);
    panel.update('open', 200, 2);
    expect(Number(item('centre').dataset.value)).toBeCloseTo(1.69873, 5);
    expect(shownTex('centre')).toContain(FORMULAS.end2Limit);
  });

  it('reports the overshoot of open n = 15, k = 2', () => {
    createFindingsPanel(container).update('open', 15, 2);
    expect(item('falloff').dataset.overshoots).toBe('true');
    expect(text('falloff')).toContain('D1 = 1 + 4.00e−4 exceeds 1');
  });

  it('updates in place and drops numbers that no longer apply', () => {
    const panel = createFindingsPanel(container);
    panel.update('open', 15, 2);
    const li = item('falloff');
    const formulas = li.querySelector('.ks-finding-formulas');
    panel.update('open', 12, 6);
    expect(item('falloff')).toBe(li);
    expect(li.querySelector('.ks-finding-formulas')).toBe(formulas);
    expect(li.dataset.overshoots).toBe('false');
    expect(li.hasAttribute('data-value-overshoot')).toBe(false);
    panel.update('open', 12, null);
    expect(container.querySelector<HTMLElement>('.ks-findings-list')!.hidden).toBe(true);
  });

  it('handles the smallest curves and links the symmetry erratum', () => {
    const panel = createFindingsPanel(container);
    panel.update('open', 3, 1);
    expect(item('falloff').classList.contains('ks-finding--na')).toBe(true);
    expect(item('falloff').hasAttribute('data-value')).toBe(false);
    panel.update('closed', 2, 0);
    expect(container.querySelectorAll('[data-testid^="finding-"]')).toHaveLength(4);
    const link = item('symmetry').querySelector<HTMLAnchorElement>('.ks-erratum-link')!;
    expect(link.getAttribute('href')).toBe('#erratum-abstract-symmetry');
  });

  it('sets no inline style anywhere', () => {
    const panel = createFindingsPanel(container);
    for (const k of [1, 2, 6, 11]) panel.update('open', 12, k);
    expect(container.querySelectorAll('[style]')).toHaveLength(0);
  });
});

describe('formatNumber', () => {
  it('gives 4 significant digits, scientific for tiny numbers', () => {
    expect(formatNumber(Math.sqrt(3))).toBe('1.732');
    expect(formatNumber(-0.26794919)).toBe('−0.2679');
    expect(formatNumber(0.0366398)).toBe('0.03664');
    expect(formatNumber(1.2e-17)).toBe('1.20e−17');
    expect(formatNumber(0)).toBe('0');
  });
});

describe('mathNode', () => {
  it('throws, naming the TeX, for a formula the build did not render', () => {
    expect(() => mathNode('x^{99}', { doc: document })).toThrow(/No MathML for TeX "x\^\{99\}"/);
  });

  it('returns a fresh node each call', () => {
    const a = mathNode(FORMULAS.forward, { doc: document });
    const b = mathNode(FORMULAS.forward, { display: true, doc: document });
    expect(a).not.toBe(b);
    expect(b.getAttribute('display')).toBe('block');
    expect(a.hasAttribute('display')).toBe(false);
  });
});

describe('end cases near an open end', () => {
  it('shows the print, this n and the limit apart (90/71 = 1.267606 against 3 − √3 = 1.267949)', () => {
    const host = document.createElement('div');
    const panel = createFindingsPanel(host);
    panel.update('open', 200, 1);
    const text = host.querySelector('[data-testid="finding-centre"]')!.textContent!;
    expect(text).toContain('1.267606');
    expect(text).toContain('1.267949');
    panel.update('open', 12, 6);
    expect(host.querySelector('[data-testid="finding-centre"]')!.textContent).toContain('1.732049');
  });
});

describe('createFindingsPanel in control mode (issue 11)', () => {
  it('shows the move of Q_k first, above the knot move’s findings, and drops it in knot mode', () => {
    const panel = createFindingsPanel(container);
    panel.update('open', 12, 6, 'Moving Q₆ changed 4 of 10 segments.');
    const list = container.querySelector('.ks-findings-list')!;
    expect(list.firstElementChild).toBe(item('control'));
    expect(item('control').textContent).toBe('Moving Q₆ changed 4 of 10 segments.');
    expect(item('centre')).not.toBeNull();
    panel.update('open', 12, 6);
    expect(container.querySelector('[data-testid="finding-control"]')).toBeNull();
    expect(item('centre')).not.toBeNull();
  });
});
