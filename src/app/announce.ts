import { joinSentences } from './i18n.ts';
import type { Model } from './model.ts';

/** Visible strings of the announcements (English; `announce.ja.ts` holds the Japanese twin). */
export const STRINGS = {
  none: 'No move yet: drag a knot, or Tab to one and press an arrow key.',
  zero: (k: number) => `Knot ${k} is selected and has not moved.`,
  moved: (k: number, dist: string, qdist: string, ratio: string) =>
    `Knot ${k} moved ${dist} units; its control point moved ${qdist} units, about √3 times (${ratio}).`,
  neighbours: (list: string) => `Neighbours: ${list} — each about −0.27 times the last.`,
  far: (seg: string, d: string) =>
    `In the third segment away (segment ${seg}) the curve moved at most ${d} of that.`,
};

const signed = (v: number) => `${v >= 0 ? '+' : '−'}${Math.abs(v).toFixed(3)}`;

/**
 * The effect of the move in words and numbers, for the aria-live region and the caption under the
 * figure: "Knot 6 moved 14.00 units; its control point moved 24.25 units, about √3 times (1.732)…".
 * Numbers come from the figure's before and after control points (the measured values).
 */
export function describeMove(model: Model, strings: typeof STRINGS = STRINGS): string {
  const S = strings;
  if (model.k === null || !model.exact) return S.none;
  const [dx, dy] = model.d;
  const dist = Math.hypot(dx, dy);
  if (dist === 0) return S.zero(model.k);
  const k = model.k;
  const count = model.n + 1;
  const dq = (i: number) => {
    const qx = model.controlAfter[2 * i]! - model.controlBefore[2 * i]!;
    const qy = model.controlAfter[2 * i + 1]! - model.controlBefore[2 * i + 1]!;
    return (qx * dx + qy * dy) / (dist * dist);
  };
  const mk = dq(k);
  const parts = [S.moved(k, dist.toFixed(2), (Math.abs(mk) * dist).toFixed(2), mk.toFixed(3))];
  const side = model.curve === 'closed' || k + 3 <= model.n - 1 ? 1 : -1;
  const list: string[] = [];
  for (let step = 1; step <= 3; step++) {
    const i = k + side * step;
    const wrapped = model.curve === 'closed' ? (i + count) % count : i;
    if (wrapped < 0 || wrapped > model.n) break;
    list.push(signed(dq(wrapped)));
  }
  if (list.length > 0) parts.push(S.neighbours(list.join(', ')));
  const segs = model.exact.D.length;
  // Counting from the moved knot, the third segment after it is k+2 and before it k−3 (Sec. 4).
  const far = side > 0 ? k + 2 : k - 3;
  const j =
    model.curve === 'closed' ? (((far - model.first) % segs) + segs) % segs : far - model.first;
  if (j >= 0 && j < segs)
    parts.push(S.far(String(j + model.first), `${(model.exact.D[j]! * 100).toFixed(1)}%`));
  return joinSentences(parts);
}
