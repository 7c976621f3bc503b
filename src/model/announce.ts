import { en, type Messages } from '../i18n/index.ts';
import { joinSentences } from '../i18n/lang.ts';
import { R } from '../spline/constants.ts';
import { describeControlMove } from './announceControl.ts';
import type { Model } from './model.ts';
import { about, aboutSqrt3 } from './rules.ts';

const signed = (v: number) => `${v >= 0 ? '+' : '−'}${Math.abs(v).toFixed(3)}`;

/**
 * The effect of the move in words and numbers, for the aria-live region and the caption under the
 * figure: "Knot 6 moved 14.00 units; its control point moved 24.25 units, about √3 times (1.732)…".
 * Every number is measured from the figure's before and after control points; a claim ("about
 * √3", the ratio, the third segment) is made only where this curve has it.
 */
export function describeMove(model: Model, strings: Messages['announce'] = en.announce): string {
  const S = strings;
  if (model.mode === 'control') return describeControlMove(model, S);
  if (model.k === null || !model.exact) return S.none;
  const [dx, dy] = model.d;
  const dist = Math.hypot(dx, dy);
  if (dist === 0) return S.zero(model.k);
  const k = model.k;
  const count = model.n + 1;
  const dq = (i: number) => {
    const j = ((i % count) + count) % count;
    const qx = model.controlAfter[2 * j]! - model.controlBefore[2 * j]!;
    const qy = model.controlAfter[2 * j + 1]! - model.controlBefore[2 * j + 1]!;
    return (qx * dx + qy * dy) / (dist * dist);
  };
  const mk = dq(k);
  // The findings panel's rule, asked of the exact m_k, so the two never disagree (rules.ts).
  const exact = model.exact.m;
  const near = aboutSqrt3(model.curve, model.n, k, exact[k]!);
  const parts = [
    S.moved(k, dist.toFixed(2), (Math.abs(mk) * dist).toFixed(2), mk.toFixed(3), near),
  ];
  // Walk away from k on the side with more room: an open curve's own control points are Q_1…Q_{n−1}
  // (Q_0 and Q_n follow from the end condition); a closed one stops before the walk meets itself.
  const room = (side: number) =>
    model.curve === 'closed' ? Math.floor((count - 1) / 2) : side > 0 ? model.n - 1 - k : k - 1;
  const side = room(1) >= room(-1) ? 1 : -1;
  let steps = Math.min(3, room(side));
  // A step to a control point that did not move (not-a-knot's Q_2 ignores a far knot) ends the
  // walk: no ratio can be taken past it.
  for (let s = 1; s < steps; s++)
    if (Math.abs(dq(k + side * s)) <= 1e-12 * Math.abs(mk)) {
      steps = s;
      break;
    }
  if (steps > 0) {
    const values = Array.from({ length: steps + 1 }, (_, s) => dq(k + side * s));
    const ratios = values.slice(1).map((v, s) => v / values[s]!);
    const mean = ratios.reduce((a, b) => a + b, 0) / ratios.length;
    // "each about" only where every step is, by the exact ratios (near an open end or across a
    // short loop a step is −1/5 or −2/7: the findings panel says why); else the steps themselves.
    const at = (i: number) => exact[((i % count) + count) % count]!;
    const regular = Array.from({ length: steps }, (_, s) => k + side * (s + 1)).every((i) =>
      about(at(i) / at(i - side), R),
    );
    const minus = (v: number) => v.toFixed(3).replace('-', '−');
    parts.push(
      S.neighbours(
        values.slice(1).map(signed).join(', '),
        regular ? minus(mean) : ratios.map(minus).join(', '),
        regular,
      ),
    );
  }
  // Counting from the moved knot, the third segment after it is k+2 and before it k−3 (Sec. 4);
  // a closed loop needs more than 6 segments for it to be distinct from the others.
  const segs = model.exact.D.length;
  const far = side > 0 ? k + 2 : k - 3;
  const j =
    model.curve === 'closed' ? (((far - model.first) % segs) + segs) % segs : far - model.first;
  const exists = model.curve === 'closed' ? segs > 6 : j >= 0 && j < segs;
  if (exists)
    parts.push(S.far(String(j + model.first), `${(model.exact.D[j]! * 100).toFixed(1)}%`));
  return joinSentences(parts);
}
