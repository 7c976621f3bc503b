import type { Messages } from '../i18n/index.ts';
import {
  type AppState,
  type Choices,
  COMPARES,
  DEGREES,
  degreeOf,
  equalNeighbours,
  fewestKnots,
  fewestKnotsAt,
  MODES,
  modeOf,
  SPACINGS,
  spacingOf,
} from '../model/state.ts';

export { fewestKnots } from '../model/state.ts';

import { type Curve, ENDS, type End } from '../spline/index.ts';

/** The sentences the choices need (every format's strings carry them as `choice`). */
export type ChoiceStrings = Messages['link']['choice'];

/** The keys of the choices, in the order links write them. */
export const CHOICE_KEYS = ['mode', 'end', 'compare', 'degree', 'spacing'] as const;

/** The choices that came with issue 27 (a state file of version 2 or older has neither). */
export const DEGREE_KEYS = ['degree', 'spacing'] as const;

const ALLOWED: Record<(typeof CHOICE_KEYS)[number], readonly string[]> = {
  mode: MODES,
  end: ENDS,
  compare: COMPARES,
  degree: DEGREES.map(String),
  spacing: SPACINGS,
};

const show = (v: unknown) => {
  const s = typeof v === 'string' ? v : (JSON.stringify(v) ?? String(v));
  return s.length > 30 ? `${s.slice(0, 30)}…` : s;
};

/**
 * Reads `mode`, `end`, `compare`, `degree` and `spacing` (absent: the defaults) from any format
 * (`get` returns a key's raw value, undefined when absent), or one sentence on the first bad
 * one. A degree is the number 2…5 (JSON) or its digit (a link, an attribute: "5", not "5.0").
 */
export function readChoices(
  get: (key: (typeof CHOICE_KEYS)[number]) => unknown,
  S: ChoiceStrings,
): Choices | string {
  const out: Record<string, string | number> = {};
  for (const key of CHOICE_KEYS) {
    let v = get(key);
    if (v === undefined) continue;
    if (key === 'degree' && typeof v === 'number' && Number.isInteger(v)) v = String(v);
    if (typeof v !== 'string' || !ALLOWED[key].includes(v))
      return S.bad(key, show(v), ALLOWED[key].join(', '));
    out[key] = key === 'degree' ? Number(v) : v;
  }
  return out as Choices;
}

/**
 * A sentence when the knots cannot carry the degree and spacing: too few for the degree (an open
 * curve of degree d has not-a-knot ends, d + 1 knots at least), two equal neighbours that chord
 * or centripetal spacing cannot measure, or control mode (whose move is the uniform cubic's);
 * else null. Degree 3 uniform asks nothing more.
 */
export function degreeProblem(
  s: Pick<AppState, 'curve' | 'knots'> & Choices,
  S: ChoiceStrings,
): string | null {
  const degree = degreeOf(s);
  const spacing = spacingOf(s);
  if (degree === 3 && spacing === 'uniform') return null;
  if (modeOf(s) === 'control') return S.controlCubicOnly;
  const count = s.knots.length / 2;
  const min = fewestKnotsAt(s.curve, s.end, degree, spacing);
  if (count < min) return S.tooFewForDegree(degree, min, count);
  if (spacing === 'uniform') return null;
  const same = equalNeighbours(s.knots, s.curve);
  if (!same) return null;
  const first = s.curve === 'open' ? 1 : 0;
  return S.equalNeighbours(spacing, same[0] + first, same[1] + first);
}

/**
 * A sentence when an open curve of `count` knots has too few for its end condition (not-a-knot
 * needs more than the paper's), else null. The knot count itself was checked before.
 */
export function endTooFew(
  curve: Curve,
  end: End | undefined,
  count: number,
  S: ChoiceStrings,
): string | null {
  const min = fewestKnots(curve, end);
  return count < min ? S.tooFewForEnd(end ?? 'paper', min, count) : null;
}
