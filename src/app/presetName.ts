import { presets } from '../model/presets.ts';
import type { AppState } from '../model/state.ts';

/**
 * The preset the Example menu names for `state`: the one whose curve and knots "before" it has,
 * whatever the move (k, ΔP) — a move or a Reset is not an edit, a commit or an edit of the knots
 * is. `hint` (the preset last loaded) wins when two match. O(knots) only for a preset of the same
 * curve and count.
 */
export function presetOfCurve(state: AppState, hint: string | null = null): string | null {
  const same = (id: string) => {
    const p = presets.find((x) => x.id === id);
    if (!p || p.curve !== state.curve || p.knots.length !== state.knots.length) return false;
    for (let i = 0; i < p.knots.length; i++) if (p.knots[i] !== state.knots[i]) return false;
    return true;
  };
  if (hint !== null && same(hint)) return hint;
  return presets.find((p) => same(p.id))?.id ?? null;
}
