import type { Model } from '../../../model/model.ts';
import { WHY_R, type WhyNumbers } from '../../../model/why.ts';
import { fx, sci, type WhyKit, type WhyStep } from './kit.ts';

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
          [fx(r.ratio), `why-ratio-${r.i}`, r.ratio],
          sci(r.ratio - WHY_R),
        ]),
      );
      const p = kit.add(
        box,
        'p',
        'ks-why-mk',
        s.s1Mk(fx(w.mk), fx(w.mkLimit), sci(w.mk - w.mkLimit)),
      );
      p.setAttribute('data-testid', 'why-mk');
      p.setAttribute('data-value', String(w.mk));
    },
    frame(model, w) {
      const show = w !== null && model.mode === 'knot' && model.k !== null;
      move.hidden = !show;
      if (!show) return;
      const dp = Math.hypot(model.d[0], model.d[1]);
      move.textContent = s.s1Move(fx(dp, 2), fx(Math.abs(w.mk) * dp, 2));
      move.setAttribute('data-value', String(Math.abs(w.mk) * dp));
    },
  };
}
