import { en, type Messages } from '../i18n/index.ts';
import {
  type Curve,
  differencesFromMultipliers,
  firstIndex,
  openCentreLimit,
  segmentCount,
  shiftMultipliers,
} from '../spline/index.ts';
import type { FormulaName } from './formulas.ts';

/** The sentence templates of one language: `en.findings` or its twin. */
export type FindingStrings = Messages['findings'];

/** Which of the paper's four findings (NOTES.md, "Findings to demonstrate"). */
export type FindingId = 'centre' | 'symmetry' | 'ratio' | 'falloff';

/** One finding stated with the live numbers of the current curve: data for a panel, no DOM. */
export interface Finding {
  id: FindingId;
  /** False when the curve is too small for the finding; `sentences` then say why. */
  applies: boolean;
  /** Sentence templates from `en.findings`, to be filled with `values` and `indices`. */
  sentences: readonly string[];
  /** Real numbers at full precision, by placeholder name (lists for a run of steps). */
  values: Readonly<Record<string, number | readonly number[]>>;
  /** Paper indices (knots, segments), by placeholder name: shown as integers. */
  indices: Readonly<Record<string, number>>;
  /** Yes/no facts, e.g. `below` (three segments away D < 0.04) or `overshoots` (some D > 1). */
  flags: Readonly<Record<string, boolean>>;
  /** Names in `values` of the finding's main number(s), most important first. */
  main: readonly string[];
  /** The page formulas that state the finding, names in `FORMULAS`. */
  formulas: readonly FormulaName[];
  /** The id of a related erratum, or null. */
  erratum: string | null;
}

const SQRT3 = Math.sqrt(3);
/** The step ratio the paper predicts, −(2 − √3). */
const RATIO = -(2 - SQRT3);
/** How many steps each side the ratio finding shows. */
const STEPS = 3;
/** The paper's printed end values for k = 1, 2, 3 (Sec. 3.1), by distance from the end. */
const END_PRINTED = [90 / 71, 120 / 71, 1.73] as const;
const END_ERRATA = ['k1-limit', 'k2-limit', null] as const;

type Parts = Partial<Finding> & Pick<Finding, 'sentences' | 'values' | 'main' | 'formulas'>;

/** A finding with the usual defaults: it applies, its only index is k, no flags, no erratum. */
function make(id: FindingId, k: number, parts: Parts): Finding {
  return { id, applies: true, indices: { k }, flags: {}, erratum: null, ...parts };
}

/** The paper's four findings for moving knot k of a curve with the paper's n, with live numbers. */
export function findings(
  curve: Curve,
  n: number,
  k: number,
  strings: FindingStrings = en.findings,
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
  const flags = { sameWay: mk > 0 };
  // Distance from the nearer open end: k counts from P_1, its mirror n − k from P_{n−1}.
  const j = curve === 'open' ? Math.min(k, n - k) : Number.POSITIVE_INFINITY;
  if (j > 3) {
    const values = { mk, sqrt3: SQRT3 };
    return make('centre', k, {
      sentences: [S.centre.interior],
      values,
      flags,
      main: ['mk'],
      formulas: ['shift', 'centre'],
    });
  }
  return make('centre', k, {
    sentences: [k === j ? S.centre.endStart : S.centre.endMirror],
    values: { mk, printed: END_PRINTED[j - 1]!, limit: openCentreLimit(j), sqrt3: SQRT3 },
    indices: { k, j },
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
  let asym = 0;
  for (let i = 1; i <= reach; i++) asym = Math.max(asym, Math.abs(at(k - i) - at(k + i)));
  const middle = curve === 'open' && 2 * k === n;
  const exact = curve === 'closed' || middle;
  const s = S.symmetry;
  const sentence = curve === 'closed' ? s.closed : middle ? s.middle : reach > 0 ? s.open : s.end;
  return make('symmetry', k, {
    applies: reach > 0,
    sentences: [sentence, s.erratum],
    values: reach > 0 ? { asym } : {},
    flags: { exact },
    main: reach > 0 ? ['asym'] : [],
    formulas: [exact ? 'symmetric' : 'nearlySymmetric'],
    erratum: 'abstract-symmetry',
  });
}

function ratio(curve: Curve, n: number, k: number, m: Float64Array, S: FindingStrings): Finding {
  const count = n + 1;
  // Open: Q_1 … Q_{n−1} (Q_0, Q_n are copies, their ratio is 1). Closed: up to half the loop.
  const at = (i: number) => m[curve === 'closed' ? (i + count) % count : i]!;
  const reach = curve === 'closed' ? Math.floor((count - 1) / 2) : Number.POSITIVE_INFINITY;
  const right: number[] = [];
  const left: number[] = [];
  for (let s = 1; s <= Math.min(STEPS, reach); s++) {
    if (curve === 'closed' || k + s <= n - 1) right.push(at(k + s) / at(k + s - 1));
    if (curve === 'closed' || k - s >= 1) left.push(at(k - s) / at(k - s + 1));
  }
  const worst = Math.max(0, ...[...right, ...left].map((x) => Math.abs(x - RATIO)));
  const s = S.ratio;
  const sentence =
    right.length && left.length ? s.both : right.length ? s.right : left.length ? s.left : s.none;
  return make('ratio', k, {
    applies: right.length + left.length > 0,
    sentences: [sentence],
    values: { expected: RATIO, right, left, worst },
    main: ['right', 'left'],
    formulas: ['ratio', 'decay'],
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
    // Around a loop of fewer than 5 segments the "third" one is nearer on the other side.
    if (count < 5) sleft = sright = null;
    else [sleft, sright] = [(k - 3 + count) % count, (k + 2) % count];
  } else {
    if (sleft < 1) sleft = null;
    if (sright > segmentCount(n, curve)) sright = null;
  }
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
    flags[`below${name === 'left' ? 'Left' : 'Right'}`] = d[s - first]! < 0.04;
    main.push(`d${name}`);
  }
  const f = S.falloff;
  const sentences: string[] = [];
  if (sleft !== null || sright !== null) {
    sentences.push(sleft !== null && sright !== null ? f.both : sleft !== null ? f.left : f.right);
    const below = Object.values(flags).every(Boolean);
    flags.below = below;
    sentences.push(below ? f.below : f.notBelow);
  } else sentences.push(f.none);
  // D_i > 1 happens near an open end (NOTES.md: open, n = 15, k = 2, D_1 = 1.0004); a margin keeps
  // the rounding of D = 1 next to k (1 + 4e−16) from counting.
  let jmax = 0;
  for (let j = 1; j < count; j++) if (d[j]! > d[jmax]!) jmax = j;
  values.dmax = d[jmax]!;
  flags.overshoots = d[jmax]! > 1 + 1e-12;
  if (flags.overshoots) {
    values.overshoot = d[jmax]! - 1;
    indices.smax = jmax + first;
    indices.snext = curve === 'closed' ? (jmax + 1) % count : jmax + first + 1;
    sentences.push(f.overshoot);
  }
  const formulas: FormulaName[] = ['difference', 'threeAway'];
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
