import { enParts, type PartMessages } from '../i18n/parts/en.ts';
import { R, SQRT3 } from '../spline/constants.ts';
import {
  type Curve,
  differencesFromMultipliers,
  firstIndex,
  openCentreLimit,
  segmentCount,
  shiftMultipliers,
} from '../spline/index.ts';
import type { FormulaName } from './formulas.ts';
import {
  about,
  aboutSqrt3,
  END_CASES,
  endDistance,
  FOUR_PERCENT,
  overshoots,
  symmetryGap,
} from './rules.ts';

/** The sentence templates of one language: `enParts.findings` or its twin. */
export type FindingStrings = PartMessages['findings'];

/** Which of the paper's four findings (NOTES.md, "Findings to demonstrate"). */
export type FindingId =
  | 'centre'
  | 'symmetry'
  | 'ratio'
  | 'falloff'
  /** Issue 27: the findings restated at another degree or spacing (degreeFindings.ts). */
  | 'degree-centre'
  | 'degree-ratio'
  | 'degree-reach';

/** One finding stated with the live numbers of the current curve: data for a panel, no DOM. */
export interface Finding {
  id: FindingId;
  /** False when the curve is too small for the finding; `sentences` then say why. */
  applies: boolean;
  /** Sentence templates from `enParts.findings`, to be filled with `values` and `indices`. */
  sentences: readonly string[];
  /** Real numbers at full precision, by placeholder name (lists for a run of steps). */
  values: Readonly<Record<string, number | readonly number[]>>;
  /** Paper indices (knots, segments), by placeholder name: shown as integers. */
  indices: Readonly<Record<string, number>>;
  /**
   * Decimals a value is stated with where its source has fewer than the panel would show (the
   * paper's "≈ 1.73" has two); values not named here get the panel's own precision.
   */
  decimals: Readonly<Record<string, number>>;
  /** Yes/no facts, e.g. `below` (three segments away D < 0.04) or `overshoots` (some D > 1). */
  flags: Readonly<Record<string, boolean>>;
  /** Names in `values` of the finding's main number(s), most important first. */
  main: readonly string[];
  /** The page formulas that state the finding, names in `FORMULAS`. */
  formulas: readonly FormulaName[];
  /** The id of a related erratum, or null. */
  erratum: string | null;
}

/** How many steps each side the ratio finding shows. */
const STEPS = 3;
/**
 * The paper's end values for k = 1, 2, 3 (Sec. 3.1): "ΔQ_1 ≈ 90/71 ΔP_1 ≈ 1.27 ΔP_1",
 * "≈ (120/71) ΔP_2 ≈ 1.69", "ΔQ_3 ≈ 1.73 ΔP_3" — a fraction, or two decimals and nothing more.
 */
const END_PRINTED = [
  { num: 90, den: 71 },
  { num: 120, den: 71 },
  { value: 1.73, decimals: 2 },
] as const;
const END_ERRATA = ['k1-limit', 'k2-limit', null] as const;

type Parts = Partial<Finding> & Pick<Finding, 'sentences' | 'values' | 'main' | 'formulas'>;

/** A finding with the usual defaults: it applies, its only index is k, no flags, no erratum. */
function make(id: FindingId, k: number, parts: Parts): Finding {
  return { id, applies: true, indices: { k }, decimals: {}, flags: {}, erratum: null, ...parts };
}

/** The paper's four findings for moving knot k of a curve with the paper's n, with live numbers. */
export function findings(
  curve: Curve,
  n: number,
  k: number,
  strings: FindingStrings = enParts.findings,
): Finding[] {
  const m = shiftMultipliers(n, k, curve); // validates curve, n and k
  const d = differencesFromMultipliers(m, curve);
  return [
    centre(curve, n, k, m, strings),
    symmetry(curve, n, k, m, strings),
    ratio(curve, n, k, m, strings),
    falloff(curve, n, k, d, strings),
  ];
}

function centre(curve: Curve, n: number, k: number, m: Float64Array, S: FindingStrings): Finding {
  const mk = m[k]!;
  const flags = { sameWay: mk > 0, aboutSqrt3: aboutSqrt3(curve, n, k, mk) };
  // Distance from the nearer open end: k counts from P_1, its mirror n − k from P_{n−1}.
  const j = endDistance(curve, n, k);
  if (j > END_CASES) {
    return make('centre', k, {
      sentences: [flags.aboutSqrt3 ? S.centre.interior : S.centre.short],
      values: { mk, sqrt3: SQRT3, off: Math.abs(mk / SQRT3 - 1) * 100 },
      flags,
      main: ['mk'],
      formulas: flags.aboutSqrt3 ? ['shift', 'centre'] : ['shift'],
    });
  }
  const p = END_PRINTED[j - 1]!;
  const fraction = 'num' in p;
  const printed = fraction ? p.num / p.den : p.value;
  return make('centre', k, {
    sentences: [
      k === j ? S.centre.endStart : S.centre.endMirror,
      fraction ? S.centre.printedFraction : S.centre.printedDecimal,
    ],
    values: { mk, printed, limit: openCentreLimit(j), sqrt3: SQRT3 },
    indices: fraction ? { k, j, pnum: p.num, pden: p.den } : { k, j },
    decimals: fraction ? {} : { printed: p.decimals },
    flags,
    main: ['mk'],
    formulas: ['shift', `end${j as 1 | 2 | 3}Printed`, `end${j as 1 | 2 | 3}Limit`],
    erratum: END_ERRATA[j - 1]!,
  });
}

function symmetry(curve: Curve, n: number, k: number, m: Float64Array, S: FindingStrings): Finding {
  const count = n + 1;
  // Closed: cyclic, every Q has a partner across k. Open: Q_1 … Q_{n−1}, as Q_0 and Q_n are copies.
  const at = (i: number) => m[curve === 'closed' ? (i + count) % count : i]!;
  const reach = curve === 'closed' ? Math.floor(count / 2) : Math.min(k - 1, n - 1 - k);
  // The stated rule for "nearly" (rules.ts, also the why panel's step 4): the largest gap is
  // within ABOUT of m_k.
  const { asym, worst, asymPct, nearly: near } = symmetryGap(at, k, reach);
  const middle = curve === 'open' && 2 * k === n;
  const exact = curve === 'closed' || middle;
  // With no pairs (k next to an open end) nothing is asymmetric: the formula stays the nearly one.
  const nearly = exact || near || reach === 0;
  const s = S.symmetry;
  const sentence =
    curve === 'closed'
      ? s.closed
      : middle
        ? s.middle
        : reach === 0
          ? s.end
          : nearly
            ? s.open
            : s.lopsided;
  const values: Record<string, number> = {};
  const indices: Record<string, number> = { k };
  if (reach > 0) {
    values.asym = asym;
    values.asymPct = asymPct;
    if (sentence === s.lopsided) {
      Object.assign(values, { mleft: at(k - worst), mright: at(k + worst) });
      Object.assign(indices, { ileft: k - worst, iright: k + worst });
    }
  }
  return make('symmetry', k, {
    applies: reach > 0,
    sentences: [sentence, s.erratum],
    values,
    indices,
    flags: { exact, nearly: reach > 0 && nearly },
    main: reach > 0 ? ['asym'] : [],
    formulas: [exact ? 'symmetric' : nearly ? 'nearlySymmetric' : 'asymmetric'],
    erratum: 'abstract-symmetry',
  });
}

/**
 * Where a step's ratio is not about −(2 − √3), and why: the ends of the recurrence. An open
 * curve's first row is 5Q_1 + Q_2 = 6P_1 (Q_0 = Q_1), so the step into Q_1 is exactly −1/5 (the
 * paper's 1/5 after eq. (28)), and likewise into Q_{n−1}. On a loop of odd N = n + 1 the two
 * farthest points from k mirror each other and move alike, so their rows read the same
 * 5ΔQ_a + ΔQ_{a−1} = 0: −1/5 again. On a loop of even N the point opposite k moves −1/2 as much
 * as its two (equal) neighbours, which makes the step into them −2/7.
 */
type StepKind = 'first' | 'last' | 'far' | 'nearOpposite' | null;

function stepKind(curve: Curve, n: number, i: number, s: number): StepKind {
  if (curve === 'open') return i === 1 ? 'first' : i === n - 1 ? 'last' : null;
  const count = n + 1;
  if (count % 2 === 1 && s === (count - 1) / 2) return 'far';
  if (count % 2 === 0 && s === count / 2 - 1) return 'nearOpposite';
  return null;
}

function ratio(curve: Curve, n: number, k: number, m: Float64Array, S: FindingStrings): Finding {
  const count = n + 1;
  const wrap = (i: number) => (curve === 'closed' ? (i + count) % count : i);
  // Open: Q_1 … Q_{n−1} (Q_0, Q_n are copies, their ratio is 1). Closed: up to half the loop.
  const reach = curve === 'closed' ? Math.floor((count - 1) / 2) : Number.POSITIVE_INFINITY;
  const right: number[] = [];
  const left: number[] = [];
  const values: Record<string, number | readonly number[]> = { expected: R, right, left };
  const indices: Record<string, number> = { k };
  const special: string[] = [];
  let regular = 0;
  for (let s = 1; s <= Math.min(STEPS, reach); s++) {
    for (const [side, list] of [
      [1, right],
      [-1, left],
    ] as const) {
      const i = k + side * s;
      if (curve === 'open' && (i < 1 || i > n - 1)) continue;
      const r = m[wrap(i)]! / m[wrap(i - side)]!;
      list.push(r);
      const kind = stepKind(curve, n, i, s);
      if (kind === null) {
        regular++;
        continue;
      }
      // The loop's far pair is reached from both sides at once: one sentence names both.
      if (kind === 'first' || kind === 'last' || side === 1) {
        special.push(S.ratio[kind]);
        values[`${kind}Ratio`] = r;
        indices[`${kind}I`] = wrap(i);
        if (kind === 'far' || kind === 'nearOpposite') indices[`${kind}J`] = wrap(k - s);
        if (kind === 'nearOpposite') indices.opposite = wrap(k + count / 2);
      }
    }
  }
  const steps = [...right, ...left];
  const worst = Math.max(0, ...steps.map((x) => Math.abs(x - R)));
  values.worst = worst;
  const s = S.ratio;
  const sentences: string[] = [];
  if (steps.length === 0) sentences.push(s.none);
  else {
    sentences.push(right.length && left.length ? s.both : right.length ? s.right : s.left);
    if (regular > 0) sentences.push(special.length ? s.othersAbout : s.allAbout);
    sentences.push(...special);
  }
  return make('ratio', k, {
    applies: steps.length > 0,
    sentences,
    values,
    indices,
    flags: { flips: steps.every((x) => x < 0), allAbout: steps.every((x) => about(x, R)) },
    main: ['right', 'left'],
    formulas: regular > 0 ? ['ratio', 'decay'] : ['decay'],
  });
}

function falloff(curve: Curve, n: number, k: number, d: Float64Array, S: FindingStrings): Finding {
  const count = d.length; // segments: open 1 … n−2, closed 0 … n
  const first = firstIndex(curve);
  // The third segment on each side of knot k: segments k−1, k−2, k−3 end left of it, k, k+1, k+2
  // start right of it (segment i runs from P_i to P_{i+1}); Table 2 puts 0.0367 there.
  let sleft: number | null = k - 3;
  let sright: number | null = k + 2;
  if (curve === 'closed') {
    // Around a loop of fewer than 5 segments the "third" one is nearer on the other side; with
    // exactly 5, both sides reach the same segment, which is then named once.
    if (count < 5) sleft = sright = null;
    else [sleft, sright] = [(k - 3 + count) % count, (k + 2) % count];
  } else {
    if (sleft < 1) sleft = null;
    if (sright > segmentCount(n, curve)) sright = null;
  }
  const same = sleft !== null && sleft === sright;
  if (same) sright = null;
  const values: Record<string, number> = {};
  const indices: Record<string, number> = { k };
  const flags: Record<string, boolean> = {};
  const main: string[] = [];
  for (const [name, s] of [
    ['left', sleft],
    ['right', sright],
  ] as const) {
    if (s === null) continue;
    values[`d${name}`] = d[s - first]!;
    indices[`s${name}`] = s;
    flags[`below${name === 'left' ? 'Left' : 'Right'}`] = d[s - first]! < FOUR_PERCENT;
    main.push(`d${name}`);
  }
  const f = S.falloff;
  const sentences: string[] = [];
  const formulas: FormulaName[] = ['difference'];
  if (sleft !== null || sright !== null) {
    sentences.push(
      same
        ? f.same
        : sleft !== null && sright !== null
          ? f.both
          : sleft !== null
            ? f.left
            : f.right,
    );
    const below = Object.values(flags).every(Boolean);
    flags.below = below;
    sentences.push(below ? f.below : f.notBelow);
    // The bound "< 0.04" is shown only where this curve meets it.
    if (below) formulas.push('threeAway');
  } else sentences.push(f.none);
  // D_i > 1 happens near an open end (NOTES.md: open, n = 15, k = 2, D_1 = 1.0004). The exact
  // excess is always in `values`; the sentence says "overshoots" only where a person can see it.
  let jmax = 0;
  for (let j = 1; j < count; j++) if (d[j]! > d[jmax]!) jmax = j;
  values.dmax = d[jmax]!;
  values.excess = d[jmax]! - 1;
  flags.overshoots = overshoots(d[jmax]!);
  if (flags.overshoots) {
    values.overshoot = d[jmax]! - 1;
    indices.smax = jmax + first;
    indices.snext = curve === 'closed' ? (jmax + 1) % count : jmax + first + 1;
    sentences.push(f.overshoot);
  }
  return make('falloff', k, {
    applies: main.length > 0,
    sentences,
    values,
    indices,
    flags,
    main,
    formulas,
  });
}
