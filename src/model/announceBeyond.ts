import { en, type Messages } from '../i18n/index.ts';
import { joinSentences } from '../i18n/lang.ts';
import { curveDifference, segmentTotal } from '../spline/degreeDifferences.ts';
import { interpolate } from '../spline/degrees.ts';
import { beyondSpec } from './beyond.ts';
import { type AppState, knotsAfter } from './state.ts';

const signed = (v: number) => `${v >= 0 ? '+' : '−'}${Math.abs(v).toFixed(3)}`;
const minus = (v: number) => v.toFixed(3).replace('-', '−');

/**
 * describeMove beyond the paper's uniform cubic (issue 27), for the caption under the figure and
 * the aria-live region: the move of the curve the figure draws, the state's degree and spacing
 * re-solved through the moved knots (the figure's beyond layer), never the cubic's. "About √3"
 * and "each about −0.268" are the cubic's and are not said: the control point's move, its
 * neighbours' step by step, and the third segment away's D, each measured from the two solved
 * curves (O(count): two solves, one segment sampled). Null where the state cannot be solved
 * (the figure says why).
 *
 * Indexing as in BeyondModel: control array index j is Q_{j + firstLabel}; segment array index
 * i runs from knot i to i + 1, the paper's segment i + first (1 open, 0 closed).
 */
export function describeBeyondMove(
  s: AppState,
  strings: Messages['announce'] = en.announce,
): string | null {
  const S = strings;
  const k = s.k;
  if (k === null) return S.none;
  const [dx, dy] = s.d;
  const dist = Math.hypot(dx, dy);
  if (dist === 0) return S.zero(k);
  let before: ReturnType<typeof interpolate>;
  let after: ReturnType<typeof interpolate>;
  try {
    before = interpolate(beyondSpec(s));
    after = interpolate(beyondSpec(s, knotsAfter(s)));
  } catch {
    return null;
  }
  const closed = s.curve === 'closed';
  const count = before.control.length / 2;
  const index = (label: number) => {
    const j = label - before.firstLabel;
    return closed ? ((j % count) + count) % count : j;
  };
  /** ΔQ of control point `label` along the move, in units of |ΔP_k|. */
  const dq = (label: number) => {
    const j = index(label);
    const qx = after.control[2 * j]! - before.control[2 * j]!;
    const qy = after.control[2 * j + 1]! - before.control[2 * j + 1]!;
    return (qx * dx + qy * dy) / (dist * dist);
  };
  const jk = index(k);
  const mk = dq(k);
  const moved = Math.hypot(
    after.control[2 * jk]! - before.control[2 * jk]!,
    after.control[2 * jk + 1]! - before.control[2 * jk + 1]!,
  );
  const parts = [S.moved(k, dist.toFixed(2), moved.toFixed(2), mk.toFixed(3), false)];
  // Walk away from Q_k on the side with more room (a closed loop stops before it meets itself).
  const room = (side: number) =>
    closed ? Math.floor((count - 1) / 2) : side > 0 ? count - 1 - jk : jk;
  const side = room(1) >= room(-1) ? 1 : -1;
  let steps = Math.min(3, room(side));
  for (let t = 1; t < steps; t++)
    if (Math.abs(dq(k + side * t)) <= 1e-12 * Math.abs(mk)) {
      steps = t;
      break;
    }
  if (steps > 0 && mk !== 0) {
    const values = Array.from({ length: steps + 1 }, (_, t) => dq(k + side * t));
    const ratios = values.slice(1).map((v, t) => v / values[t]!);
    // Step by step: the degree's own ratio is the findings' to state, with its tolerance.
    parts.push(
      S.neighbours(values.slice(1).map(signed).join(', '), ratios.map(minus).join(', '), false),
    );
  }
  // The third segment away, counted as the paper does (Sec. 4): k + 2 after the knot, k − 3 before.
  const segs = segmentTotal(before);
  const first = closed ? 0 : 1;
  const far = (side > 0 ? k + 2 : k - 3) - first;
  const i = closed ? ((far % segs) + segs) % segs : far;
  const exists = closed ? segs > 6 : i >= 0 && i < segs;
  if (exists) {
    const D = curveDifference(before, after, dist, i);
    parts.push(S.far(String(i + first), `${(D * 100).toFixed(1)}%`));
  }
  return joinSentences(parts);
}
