import { type DegreeFindingMessages, enDegreeFindings } from '../i18n/degrees/en.ts';
import type { Degree } from '../spline/degree.ts';
import { cardinalMultiplier, DECAY_RATIOS } from '../spline/eulerFrobenius.ts';
import type { Curve } from '../spline/index.ts';
import type { Spacing } from '../spline/spacing.ts';
import type { Finding } from './findings.ts';

/** The sentence templates of one language: `enDegreeFindings` or its twin. */
export type DegreeFindingStrings = DegreeFindingMessages;

/** "About" in these findings, as in the paper's: within 2 %. */
const WITHIN = 0.02;
/** How many steps each side the ratio finding shows (as the paper's). */
const STEPS = 3;
/** A control point "moves" while it moves at least this fraction of ΔP_k (1 %, as the compare view's segments). */
export const REACH = 0.01;
/** Below this a multiplier is rounding, not a ratio's denominator. */
const TINY = 1e-12;

/** What the findings are stated from: the curve's linear response to a move of knot k. */
export interface DegreeFindingInput {
  degree: Degree;
  spacing: Spacing;
  curve: Curve;
  /** The moved knot (paper index: open P_1 …, closed P_0 …). */
  k: number;
  /** ΔQ = m ΔP_k, array index j being Q_{j + firstLabel} (splineMultipliers). */
  multipliers: Float64Array;
  /** The paper label of the multipliers' index 0 (DegreeSpline.firstLabel). */
  firstLabel: number;
  /**
   * With chord or centripetal spacing and a move: the re-solved move's m_k, ΔQ_k·ΔP_k / |ΔP_k|²
   * of the curve through the moved knots (their parameters recomputed), which the linear
   * response `multipliers` only approximates. Absent otherwise.
   */
  resolved?: number;
}

/** The long uniform curve's decay ratio of a degree (the Euler–Frobenius root of largest modulus < 1). */
export const degreeRatio = (d: Degree): number => DECAY_RATIOS[d][0]!;

/** The long uniform curve's m_k of a degree: cardinalMultiplier at the centre (√3 for the cubic). */
export const degreeLimit = (d: Degree): number =>
  cardinalMultiplier(d, Number.POSITIVE_INFINITY, 0);

/** On a long uniform curve of degree d, the farthest step j with |m_{k±j}| ≥ REACH. */
export function longReach(d: Degree): number {
  let last = 0;
  for (let j = 0; j < 200; j++)
    if (Math.abs(cardinalMultiplier(d, Number.POSITIVE_INFINITY, j)) >= REACH) last = j;
  return last;
}

/**
 * A long uniform curve's ratios m_{j+1} / m_j for steps j = 0 … steps − 1: λ itself at degree 2
 * and 3; at degree 4 and 5 the second root still adds near k (−0.3732 before −0.3613 at degree
 * 4), so a curve's ratios are compared with these, step by step, not with λ alone.
 */
export function longRatios(d: Degree, steps = STEPS): number[] {
  return Array.from(
    { length: steps },
    (_, j) =>
      cardinalMultiplier(d, Number.POSITIVE_INFINITY, j + 1) /
      cardinalMultiplier(d, Number.POSITIVE_INFINITY, j),
  );
}

/** Steps from index c to j along the curve (a closed curve's the shorter way round). */
function distance(curve: Curve, count: number, c: number, j: number): number {
  const d = Math.abs(j - c);
  return curve === 'closed' ? Math.min(d, count - d) : d;
}

/**
 * The ratios m_{c+s(i+1)} / m_{c+si} going one way (s = ±1), at most STEPS of them, stopping at
 * an open end, before a closed curve's two ways meet, or where the multiplier is rounding.
 */
function ratios(m: Float64Array, curve: Curve, c: number, s: 1 | -1): number[] {
  const count = m.length;
  const most = curve === 'closed' ? Math.min(STEPS, Math.floor((count - 1) / 2)) : STEPS;
  const out: number[] = [];
  for (let i = 0; i < most; i++) {
    const a = c + s * i;
    const b = a + s;
    if (curve === 'open' && (b < 0 || b >= count)) break;
    const ma = m[(a + count) % count]!;
    if (Math.abs(ma) < TINY) break;
    out.push(m[(b + count) % count]! / ma);
  }
  return out;
}

/**
 * The paper's findings restated at the curve's own degree and spacing (issue 27): the moved
 * knot's control point against the degree's long-curve value, the ratios per step against the
 * degree's own ratio (not −(2 − √3)), and how far the change reaches against the paper's cubic.
 * Pure: computed from the multipliers, O(count).
 */
export function degreeFindings(
  input: DegreeFindingInput,
  S: DegreeFindingStrings = enDegreeFindings,
): Finding[] {
  const { degree, spacing, curve, k, multipliers: m, firstLabel } = input;
  const count = m.length;
  const c = k - firstLabel;
  if (!Number.isInteger(c) || c < 0 || c >= count)
    throw new RangeError(`knot ${k} has no control point among ${count} from Q${firstLabel}`);
  const base = { indices: { k, degree }, decimals: {}, erratum: null, formulas: [] } as const;
  const uniform = spacing === 'uniform';

  const mk = m[c]!;
  const limit = degreeLimit(degree);
  const off = Math.abs(mk / limit - 1);
  const { resolved } = input;
  const centre: Finding = {
    ...base,
    id: 'degree-centre',
    applies: true,
    sentences: [
      off <= WITHIN ? S.centre.about : S.centre.off,
      ...(resolved === undefined ? [] : [S.centre.resolved]),
    ],
    values: {
      mk,
      limit,
      off: off * 100,
      ...(resolved === undefined ? {} : { resolved, departs: Math.abs(resolved / mk - 1) * 100 }),
    },
    flags: { sameWay: mk > 0, about: off <= WITHIN },
    main: ['mk'],
  };

  const right = ratios(m, curve, c, 1);
  const left = ratios(m, curve, c, -1);
  const expected = degreeRatio(degree);
  const long = longRatios(degree);
  const shown = [...right, ...left];
  const near = (r: number, i: number) => Math.abs(r / long[i]! - 1) <= WITHIN;
  const about = shown.length > 0 && right.every(near) && left.every(near);
  const two = DECAY_RATIOS[degree].length > 1;
  const lo = Math.min(...shown);
  const hi = Math.max(...shown);
  const steps =
    right.length && left.length ? S.ratio.both : right.length ? S.ratio.right : S.ratio.left;
  const ratio: Finding = {
    ...base,
    id: 'degree-ratio',
    applies: shown.length > 0,
    sentences: !shown.length
      ? [S.ratio.none]
      : [
          steps,
          about
            ? two
              ? S.ratio.aboutTwo
              : S.ratio.about
            : uniform
              ? S.ratio.notAbout
              : S.ratio.spacing(spacing),
        ],
    values: shown.length
      ? { right, left, expected, long, second: DECAY_RATIOS[degree][1] ?? 0, lo, hi }
      : { expected },
    flags: { about, flips: shown.every((r) => r < 0) },
    main: ['right', 'left'],
  };

  // The farthest control point that still moves at least REACH as far as P_k.
  let reach = 0;
  for (let j = 0; j < count; j++)
    if (Math.abs(m[j]!) >= REACH) reach = Math.max(reach, distance(curve, count, c, j));
  const all = m.every((v) => Math.abs(v) >= REACH);
  const longest = longReach(degree);
  const cubic = longReach(3);
  const reachFinding: Finding = {
    ...base,
    id: 'degree-reach',
    applies: true,
    indices: { ...base.indices, reach, longReach: longest, cubicReach: cubic },
    sentences: [
      all ? S.reach.all : S.reach.here,
      degree === 3 ? S.reach.cubic : longest > cubic ? S.reach.less : S.reach.more,
    ],
    values: {
      l2: degreeRatio(2),
      l3: degreeRatio(3),
      l4: degreeRatio(4),
      l5: degreeRatio(5),
    },
    flags: { all, lessLocal: longest > cubic },
    main: [`l${degree}`],
  };
  return [centre, ratio, reachFinding];
}
