// @vitest-environment happy-dom
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { enParts } from '../../../src/i18n/all.ts';
import { errata } from '../../../src/spline/index.ts';
import {
  createErrataPanel,
  describeCheck,
  formatError,
} from '../../../src/view/panels/errataPanel.ts';

const MATHML_NS = 'http://www.w3.org/1998/Math/MathML';
let container: HTMLElement;

beforeEach(() => {
  document.body.replaceChildren();
  container = document.createElement('div');
  document.body.append(container);
});
afterEach(() => vi.unstubAllGlobals());

const item = (id: string) => container.querySelector<HTMLElement>(`[data-testid="erratum-${id}"]`)!;
const check = (id: string) => item(id).querySelector('.ks-erratum-check')!.textContent!;

describe('createErrataPanel', () => {
  it('shows every erratum with where, printed and corrected as MathML, and the note', () => {
    createErrataPanel(container);
    expect(container.querySelectorAll('[data-testid^="erratum-"]')).toHaveLength(errata.length);
    for (const e of errata) {
      const li = item(e.id);
      expect(li.id).toBe(`erratum-${e.id}`);
      expect(li.querySelector('.ks-erratum-where')!.textContent).toBe(e.where);
      expect(li.querySelector('.ks-erratum-note')!.textContent).toBe(e.note);
      const maths = li.querySelectorAll('math');
      expect(maths).toHaveLength(2);
      expect(maths[0]!.namespaceURI).toBe(MATHML_NS);
      const tex = Array.from(li.querySelectorAll('annotation'), (a) => a.textContent);
      expect(tex).toEqual([e.printed, e.corrected]);
      expect(li.querySelector('dd.ks-erratum-printed math')).not.toBeNull();
      const minor = li.querySelector('.ks-erratum-kind--minor')?.textContent ?? null;
      expect(minor).toBe(e.severity === 'minor' ? enParts.errataPanel.minor : null);
    }
    // The paper's five slips in intermediate steps (issue 13) are marked as such.
    expect(errata.filter((e) => e.severity === 'minor')).toHaveLength(5);
    expect(container.querySelectorAll('[style]')).toHaveLength(0);
  });

  it('waits to be shown, then checks each erratum against the exact solve', () => {
    const panel = createErrataPanel(container);
    // happy-dom's IntersectionObserver never reports, so the checks are still pending.
    expect(check('eq7-exponent')).toBe(enParts.errataPanel.pending);
    panel.runChecks();
    expect(check('eq7-exponent')).toMatch(
      /printed off by 4\.3e−1, corrected off by 1\.7e−4 \(the paper’s own approximation\)$/,
    );
    expect(check('eq37-38-factor')).toMatch(
      /corrected off by \d\.\de−1\d \(exact up to rounding\)$/,
    );
    for (const e of errata) {
      // The oracle: every correction is closer to the exact solve than the print.
      const li = item(e.id);
      expect(Number(li.dataset.correctedError), e.id).toBeLessThan(Number(li.dataset.printedError));
      expect(li.querySelector('.ks-erratum-check--pending')).toBeNull();
    }
  });

  it('runs the checks at once without IntersectionObserver', () => {
    vi.stubGlobal('IntersectionObserver', undefined);
    createErrataPanel(container);
    expect(check('k1-limit')).toMatch(/^m₁ of an open curve .*: printed off by 3\.4e−4/);
  });
});

describe('describeCheck', () => {
  it('formats like “printed off by 4.3e−1, corrected off by 1.7e−4 (…)”', () => {
    const text = describeCheck({ measure: 'm', printedError: 0.431, correctedError: 1.72e-4 });
    expect(text).toBe(
      'printed off by 4.3e−1, corrected off by 1.7e−4 (the paper’s own approximation)',
    );
    expect(describeCheck({ measure: 'm', printedError: 1, correctedError: 0 })).toBe(
      'printed off by 1.0e+0, corrected off by 0 (exact up to rounding)',
    );
    expect(formatError(1.19e9)).toBe('1.2e+9');
  });
});
