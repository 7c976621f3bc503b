import { subscript } from '../i18n/en.ts';
import { en, type Messages } from '../i18n/index.ts';
import { joinSentences } from '../i18n/lang.ts';
import type { Model } from './model.ts';
import { fixedText } from './numberText.ts';

const percent = (v: number) => `${fixedText(v * 100, 1)} %`;

/**
 * Control mode's words, for the live region and the caption under the figure:
 * "Moving Q₄ changed 4 of 10 segments; moving knot P₄ as far as it just moved changes all 10, the
 * third one away by 3.9 %." (Fig. 2, Q₄ moved; README quotes it). The segments counted are the
 * exact D_i that are not 0; the knots' amounts are measured from the figure's knots before and
 * after; the knot move's D_i are segmentDifferences of P_k, as a fraction of its own move.
 */
export function describeControlMove(
  model: Model,
  strings: Messages['announce'] = en.announce,
): string {
  const S = strings;
  const c = model.control;
  if (model.k === null || !c) return S.controlNone;
  const [dx, dy] = model.d;
  const dist2 = dx * dx + dy * dy;
  if (dist2 === 0) return S.controlZero(model.k);
  const k = model.k;
  const total = c.D.length;
  const changed = c.D.filter((v) => v !== 0).length;
  const knotChanged = c.knot.D.filter((v) => v !== 0).length;
  // The segment the control move left alone that the knot move changes most, and how far from
  // P_k it is: segment k is the first one after P_k, segment k − 1 the first one before it.
  let best = -1;
  for (let j = 0; j < total; j++)
    if (c.D[j] === 0 && (best < 0 || c.knot.D[j]! > c.knot.D[best]!)) best = j;
  let away = 0;
  if (best >= 0) {
    const i = best + model.first;
    const wrap = (v: number) => (model.curve === 'closed' ? ((v % total) + total) % total : v);
    const after = wrap(i - k) >= 0 ? wrap(i - k) + 1 : Number.POSITIVE_INFINITY;
    const before = wrap(k - i) > 0 ? wrap(k - i) : Number.POSITIVE_INFINITY;
    away = Math.min(after, before);
  }
  const first =
    S.controlMoved(k, changed, total, knotChanged) +
    (best >= 0 ? S.controlAway(away, percent(c.knot.D[best]!)) : S.controlStop);
  // The knots that moved, measured: (P'_j − P_j) · ΔQ / |ΔQ|².
  const slots = c.moved;
  const amount = (j: number) =>
    ((model.knotsAfter[2 * j]! - model.knotsBefore[2 * j]!) * dx +
      (model.knotsAfter[2 * j + 1]! - model.knotsBefore[2 * j + 1]!) * dy) /
    dist2;
  const parts = [
    first,
    S.controlKnots(
      slots.map((j) => `P${subscript(j + model.first)}`).join(', '),
      slots.map((j) => fixedText(amount(j), 3)).join(', '),
    ),
  ];
  // Near an open end the paper's copy Q_0 = Q_1 (or Q_n = Q_{n−1}) moved with Q_k; under
  // another end condition Q_0 (Q_n) follows from its row, by the factor c.m says.
  if (model.curve === 'open' && model.end === 'paper') {
    const copy = c.m[0] !== 0 ? 0 : c.m[model.n] !== 0 ? model.n : -1;
    if (copy >= 0 && (k === 1 || k === model.n - 1))
      parts.push(S.controlEnd(copy, k, fixedText(amount(k - model.first), 3)));
  } else if (model.curve === 'open') {
    // Natural: Q_0 = 2Q_1 − Q_2 moves 2ΔQ (k = 1) or −ΔQ (k = 2); not-a-knot:
    // Q_0 = 4Q_1 − 6Q_2 + 4Q_3 − Q_4 moves 4, −6, 4, −1 × ΔQ (k = 1 … 4); mirrored at Q_n.
    const mine = amount(k - model.first);
    let odd = Math.abs(mine - 4 / 6) > 1e-9 ? fixedText(mine, 3) : null;
    for (const copy of [0, model.n])
      if (c.m[copy] !== 0) {
        parts.push(S.controlEndOther(model.end, copy, fixedText(c.m[copy]!, 3), k, odd));
        odd = null; // said once, when both ends move (a short curve)
      }
  }
  return joinSentences(parts);
}
