import type { Model } from '../../model/model.ts';
import type { WhyNumbers } from '../../model/why.ts';
import { R } from '../../spline/constants.ts';
import { fixed, sci } from '../../view/format.ts';
import type { WhyKit, WhyStep } from './kit.ts';

/** Step 1 live: its numbers, and the move line that follows a drag frame. */
export interface WhyStep1 extends WhyStep {
  /** A drag frame: only the move line changes (m does not depend on ΔP). */
  frame(model: Model, w: WhyNumbers | null): void;
}

/** Step 1, away from the moved knot: the recurrence, its root r = √3 − 2, and m_k = √3. */
export function buildStep1(kit: WhyKit, sec: HTMLElement): WhyStep1 {
  const { M, s } = kit;
  kit.add(sec, 'p', undefined, s.s1Rows);
  const dq = (i: string) => M.sub('ΔQ', i);
  kit.formula(
    sec,
    dq('i−1'),
    '+4',
    dq('i'),
    '+',
    dq('i+1'),
    '=0',
    M.op('\u2003'),
    M.text('(i ≠ k)'),
  );
  kit.add(sec, 'p', undefined, s.s1Try);
  kit.formula(sec, M.sup('r', 2), '+4r+1=0', M.op('⇒'), 'r=−2', M.op('±'), M.sqrt('3'));
  kit.add(sec, 'p', undefined, s.s1Root);
  kit.add(sec, 'p', undefined, s.s1Centre);
  kit.formula(
    sec,
    M.sub('m', 'k'),
    '(4+2r)=6',
    M.op('⇒'),
    M.sub('m', 'k'),
    '=',
    M.frac('6', M.row('2', M.sqrt('3'))),
    '=',
    M.sqrt('3'),
  );
  const box = kit.add(sec, 'div', 'ks-why-live');
  const move = kit.add(sec, 'p', 'ks-why-move');
  move.setAttribute('data-testid', 'why-move');
  return {
    draw(w) {
      box.replaceChildren();
      kit.head(box, w);
      kit.table(
        box,
        s.s1Ratios,
        [s.indexCol, s.ratioCol, s.vsR],
        w.ratios.map((r) => [
          `${r.i} / ${r.from}`,
          [fixed(r.ratio, 6), `why-ratio-${r.i}`, r.ratio],
          sci(r.ratio - R),
        ]),
      );
      const p = kit.add(
        box,
        'p',
        'ks-why-mk',
        s.s1Mk(fixed(w.mk, 6), fixed(w.mkLimit, 6), sci(w.mk - w.mkLimit), w.otherEnds),
      );
      p.setAttribute('data-testid', 'why-mk');
      p.setAttribute('data-value', String(w.mk));
    },
    frame(model, w) {
      const k = model.k;
      const exact = model.exact;
      const show = w !== null && model.mode === 'knot' && k !== null && exact !== null;
      move.hidden = !show;
      if (!show) return;
      // The curve's own m_k (its own ends; m is indexed by the paper's i = 0 … n), not w.mk, which
      // is the paper's ends' for the derivation: under natural ends m_1 = 1, not 1.268 — and then
      // the line says which m_k it used.
      const own = exact.m[k]!;
      const mk = Math.abs(own);
      const dp = Math.hypot(model.d[0], model.d[1]);
      const other = model.end !== 'paper' ? { end: model.end, mk: fixed(own, 6) } : null;
      move.textContent = s.s1Move(fixed(dp, 2), fixed(mk * dp, 2), other);
      move.setAttribute('data-value', String(mk * dp));
    },
  };
}
