import { type DegreeFindingMessages, enDegreeFindings } from '../../i18n/degrees/en.ts';
import { jaDegreeFindings } from '../../i18n/degrees/ja.ts';
import type { Lang } from '../../i18n/lang.ts';
import { beyondSpec } from '../../model/beyond.ts';
import { degreeFindings } from '../../model/degreeFindings.ts';
import type { Finding } from '../../model/findings.ts';
import { type AppState, degreeOf, knotsAfter, spacingOf } from '../../model/state.ts';
import { type DegreeSpline, interpolate, splineMultipliers } from '../../spline/degrees.ts';

/** The restated findings' words in each language: both in this chunk, which only a state beyond
 * the paper's cubic fetches. */
export const DEGREE_FINDINGS: Readonly<Record<Lang, DegreeFindingMessages>> = {
  en: enDegreeFindings,
  ja: jaDegreeFindings,
};

/**
 * The findings restated for a state beyond the paper's uniform cubic (issue 27), in a chunk of
 * its own with the degrees' solver: the curve's own multipliers for knot k (one solve and one
 * column, O(count)), stated by degreeFindings. Null where the state cannot be solved (too few
 * knots for the degree, equal neighbours under chord spacing): the panel keeps the paper's.
 */
export function restate(s: AppState, k: number, S: DegreeFindingMessages): Finding[] | null {
  try {
    const spline = interpolate(beyondSpec(s));
    const moved = resolvedMultiplier(s, k, spline);
    return degreeFindings(
      {
        degree: degreeOf(s),
        spacing: spacingOf(s),
        curve: s.curve,
        k,
        multipliers: splineMultipliers(spline, k),
        firstLabel: spline.firstLabel,
        ...(moved === null ? {} : { resolved: moved }),
      },
      S,
    );
  } catch {
    return null;
  }
}

/**
 * With chord or centripetal spacing, the re-solved move's m_k: ΔQ_k·ΔP_k / |ΔP_k|² of the curve
 * through the moved knots, their parameters recomputed (what the figure draws). Null with uniform
 * spacing (the move is linear), no move of knot k, or moved knots the spacing cannot measure.
 */
function resolvedMultiplier(s: AppState, k: number, before: DegreeSpline): number | null {
  const [dx, dy] = s.d;
  const d2 = dx * dx + dy * dy;
  if (spacingOf(s) === 'uniform' || s.k !== k || d2 === 0) return null;
  let after: DegreeSpline;
  try {
    after = interpolate(beyondSpec(s, knotsAfter(s)));
  } catch {
    return null;
  }
  const count = before.control.length / 2;
  const j = (((k - before.firstLabel) % count) + count) % count;
  const qx = after.control[2 * j]! - before.control[2 * j]!;
  const qy = after.control[2 * j + 1]! - before.control[2 * j + 1]!;
  return (qx * dx + qy * dy) / d2;
}
