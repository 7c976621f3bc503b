import type { Messages } from '../i18n/index.ts';
import { type AppState, COMPARES, fewestKnots, MODES } from '../model/state.ts';

export { fewestKnots } from '../model/state.ts';

import { type Curve, ENDS, type End } from '../spline/index.ts';

/** The sentences the three choices need (every format's strings carry them as `choice`). */
export type ChoiceStrings = Messages['link']['choice'];

/** The keys of the three choices, in the order links write them. */
export const CHOICE_KEYS = ['mode', 'end', 'compare'] as const;

const ALLOWED: Record<(typeof CHOICE_KEYS)[number], readonly string[]> = {
  mode: MODES,
  end: ENDS,
  compare: COMPARES,
};

const show = (v: unknown) => {
  const s = typeof v === 'string' ? v : (JSON.stringify(v) ?? String(v));
  return s.length > 30 ? `${s.slice(0, 30)}…` : s;
};

/**
 * Reads `mode`, `end` and `compare` (absent: the defaults, left out of the state) from any
 * format (`get` returns a key's raw value, undefined when absent), or one sentence on the first
 * bad one.
 */
export function readChoices(
  get: (key: (typeof CHOICE_KEYS)[number]) => unknown,
  S: ChoiceStrings,
): Pick<AppState, 'mode' | 'end' | 'compare'> | string {
  const out: Record<string, string> = {};
  for (const key of CHOICE_KEYS) {
    const v = get(key);
    if (v === undefined) continue;
    if (typeof v !== 'string' || !ALLOWED[key].includes(v))
      return S.bad(key, show(v), ALLOWED[key].join(', '));
    out[key] = v;
  }
  return out as Pick<AppState, 'mode' | 'end' | 'compare'>;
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
