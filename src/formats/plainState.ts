import { en, type Messages } from '../i18n/index.ts';
import { MAX_KNOTS } from '../model/limits.ts';
import {
  type AppState,
  type Compare,
  choices,
  type Degree,
  type Mode,
  type Spacing,
} from '../model/state.ts';
import {
  type Curve,
  type End,
  firstIndex,
  knotRange,
  minKnots,
  nFromKnotCount,
} from '../spline/index.ts';
import { degreeProblem, endTooFew, readChoices } from './choices.ts';

/** The state as plain data for a host page: JSON-friendly, knots as [x, y] pairs in paper order. */
export interface PlainState {
  curve: Curve;
  knots: [number, number][];
  k: number | null;
  d: [number, number];
  /** What a drag moves; absent: 'knot'. */
  mode?: Mode;
  /** The open curve's end condition; absent: 'paper'. */
  end?: End;
  /** The comparison curve; absent: 'none'. */
  compare?: Compare;
  /** The degree; absent: 3. */
  degree?: Degree;
  /** The parameter spacing; absent: 'uniform'. */
  spacing?: Spacing;
}

const KEYS = new Set(['curve', 'knots', 'k', 'd', 'mode', 'end', 'compare', 'degree', 'spacing']);

/** The state as plain data (a copy). */
export function toPlain(s: AppState): PlainState {
  const knots: [number, number][] = [];
  for (let i = 0; i < s.knots.length; i += 2) knots.push([s.knots[i]!, s.knots[i + 1]!]);
  return { curve: s.curve, knots, k: s.k, d: [s.d[0], s.d[1]], ...choices(s) };
}

const finite = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);

/**
 * Validates a state given as data (the element's `state` setter, postMessage, a JSON file):
 * `{curve, knots, k?, d?, mode?, end?, compare?, degree?, spacing?}` with knots as [x, y] pairs or a flat
 * [x0, y0, …] array. Returns the
 * state, or one sentence (in the language of `strings`) saying what is wrong; never throws and
 * never touches the input.
 */
export function fromPlain(
  value: unknown,
  extraKeys: readonly string[] = [],
  strings: Messages['plainState'] = en.plainState,
): AppState | string {
  const S = strings;
  if (typeof value !== 'object' || value === null || Array.isArray(value)) return S.notObject;
  for (const key of Object.keys(value)) {
    if (!KEYS.has(key) && !extraKeys.includes(key))
      return S.unknownKey(key.length > 30 ? `${key.slice(0, 30)}…` : key);
  }
  const v = value as Record<string, unknown>;
  const curve = v.curve;
  if (curve !== 'open' && curve !== 'closed') return S.badCurve;
  const raw = v.knots;
  if (!Array.isArray(raw) && !(raw instanceof Float64Array)) return S.knotsArray;
  const pairs = raw.length > 0 && Array.isArray(raw[0]);
  const count = pairs ? raw.length : raw.length / 2;
  if (!pairs && raw.length % 2 !== 0) return S.odd(raw.length);
  if (count > MAX_KNOTS) return S.tooMany(count, MAX_KNOTS);
  if (count < minKnots(curve)) return S.tooFew(curve, minKnots(curve), count);
  const knots = new Float64Array(2 * count);
  for (let j = 0; j < count; j++) {
    const p = pairs ? (raw as unknown[])[j] : [raw[2 * j], raw[2 * j + 1]];
    if (!Array.isArray(p) || p.length !== 2 || !finite(p[0]) || !finite(p[1])) {
      return S.badKnot(j + firstIndex(curve));
    }
    knots[2 * j] = p[0];
    knots[2 * j + 1] = p[1];
  }
  const chosen = readChoices((key) => v[key], S.choice);
  if (typeof chosen === 'string') return chosen;
  const few = endTooFew(curve, chosen.end, count, S.choice);
  if (few) return few;
  const beyond = degreeProblem({ curve, knots, ...chosen }, S.choice);
  if (beyond) return beyond;
  const n = nFromKnotCount(count, curve);
  const [lo, hi] = knotRange(n, curve);
  const k = v.k ?? null;
  if (k !== null && (!Number.isInteger(k) || (k as number) < lo || (k as number) > hi)) {
    return S.badK(lo, hi);
  }
  let d: [number, number] = [0, 0];
  if (v.d !== undefined) {
    const dv = v.d;
    if (!Array.isArray(dv) || dv.length !== 2 || !finite(dv[0]) || !finite(dv[1])) {
      return S.badD;
    }
    d = [dv[0], dv[1]];
    if (k === null && (d[0] !== 0 || d[1] !== 0)) return S.dNeedsK;
  }
  return {
    curve,
    knots,
    k: k as number | null,
    d,
    ...choices({ curve, knots, k: null, d, ...chosen }),
  };
}
