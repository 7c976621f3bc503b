import { type Degree, interpolate, type Spacing, splineMultipliers } from '../spline/degrees.ts';
import type { End } from '../spline/index.ts';
import { COMPARED_DEGREES, compareDegrees, hasPanel } from './degreeCompare.ts';
import type { Model } from './model.ts';

// Issue 27's two questions beyond the paper, answered by a choice: which degree is the most (or
// least) local, and whether chord-length spacing keeps the paper's ratio √3 − 2 per step. Both
// answers are computed from the question's own knots and move, never stored.

/** The question kinds answered by picking one of a few choices. */
export type ChoiceKind = 'degree' | 'spacing';

/** The choices of each kind, as the panel offers them and the wire carries them. */
export const EXERCISE_CHOICES: Readonly<Record<ChoiceKind, readonly string[]>> = {
  degree: COMPARED_DEGREES.map(String),
  spacing: ['stays', 'varies'],
};

/** A degree question asks for the most local degree (fewest segments changed) or the least. */
export type LocalAsk = 'most' | 'least';
/** The asks a set file's `local` may give. */
export const LOCAL_ASKS: readonly LocalAsk[] = ['most', 'least'];

/** The paper's ratio per step, √3 − 2 ≈ −0.268, that a spacing question compares against. */
export const PAPER_RATIO = Math.sqrt(3) - 2;
/** The chord ratios "stay" when every one is within this of √3 − 2 (absolute, about 7.5 %). */
export const SPACING_TOLERANCE = 0.02;
/**
 * A figure whose farthest ratio is within this of the tolerance is too close to call, and a set
 * file asking it is refused: "stays" needs every ratio within 0.01 of √3 − 2, "varies" one at
 * least 0.03 away.
 */
export const SPACING_MARGIN = 0.01;
/** The steps measured each side of k: m_{k±1} / m_k and m_{k±2} / m_{k±1}. */
export const SPACING_STEPS = 2;

/** One degree's evidence: segments changed by more than 1 % of |ΔP_k|, and its ratio per step. */
export interface DegreeCount {
  degree: Degree;
  changed: number;
  ratio: number;
}

/** A degree question's answer: the degree picked out, and every compared degree's count. */
export interface DegreeAnswer {
  kind: 'degree';
  choice: string;
  local: LocalAsk;
  k: number;
  /** The curve's segments (open: knots − 1, closed: knots). */
  segments: number;
  degrees: DegreeCount[];
}

/** One measured ratio m_to / m_from (paper indices of the control points). */
export interface MeasuredRatio {
  from: number;
  to: number;
  ratio: number;
}

/** A spacing question's answer: the chord spacing's ratios near k against √3 − 2. */
export interface SpacingAnswer {
  kind: 'spacing';
  choice: 'stays' | 'varies';
  k: number;
  /** m_{k+1}/m_k, m_{k+2}/m_{k+1}, then m_{k−1}/m_k, m_{k−2}/m_{k−1}. */
  ratios: MeasuredRatio[];
  /** The largest |ratio − (√3 − 2)|. */
  worst: number;
  tolerance: number;
  /** The chord-spaced cubic's open ends (chordEnd), null for a closed curve. */
  end: 'natural' | 'not-a-knot' | null;
}

/** A degree the curve has too few knots for (the fewest it needs). */
export interface DegreeTooFew {
  degree: Degree;
  fewest: number;
}

/**
 * Each compared degree's count for the question's knots and move (compareDegrees, the Compare
 * degrees view's own counts), or the first degree the curve has too few knots for.
 */
export function degreeCounts(model: Model): DegreeCount[] | DegreeTooFew {
  const c = compareDegrees(model.knotsBefore, model.curve, model.end, model.k, model.d);
  const degrees: DegreeCount[] = [];
  for (const p of c.panels) {
    if (!hasPanel(p)) return p;
    degrees.push({ degree: p.degree, changed: p.changed ?? 0, ratio: p.ratio });
  }
  return degrees;
}

/**
 * The degree question's answer: the degree with the fewest segments changed by more than 1 %
 * (`most` local) or the most (`least`), at degree 2, 3 and 5 for the same knots and move. Null
 * with no move, when a degree has too few knots, or when two share the count asked for (uniform,
 * far from the ends, degree 2 and 3 both change 6 segments: "most local" has no single answer).
 */
export function degreeAnswer(model: Model, local: LocalAsk = 'most'): DegreeAnswer | null {
  const k = model.k;
  if (k === null) return null;
  const degrees = degreeCounts(model);
  if (!Array.isArray(degrees)) return null;
  const counts = degrees.map((d) => d.changed);
  const best = local === 'most' ? Math.min(...counts) : Math.max(...counts);
  const at = degrees.filter((d) => d.changed === best);
  if (at.length !== 1) return null;
  const segments =
    model.curve === 'open' ? model.knotsBefore.length / 2 - 1 : model.knotsBefore.length / 2;
  return { kind: 'degree', choice: String(at[0]!.degree), local, k, segments, degrees };
}

/**
 * The end a chord-spaced cubic takes for the question's end: not-a-knot stays, else natural. The
 * paper's end (Q_0 = Q_1) has no chord-spaced twin; natural ends keep the B-splines' knots at the
 * knots' own parameters as the paper's curve does, so equal chords give the paper's ratios
 * (not-a-knot's knot vector drops two of them, which changes the ratios of a short curve even
 * with equal chords).
 */
export function chordEnd(model: Pick<Model, 'curve' | 'end'>): End | undefined {
  if (model.curve === 'closed') return undefined;
  return model.end === 'not-a-knot' ? 'not-a-knot' : 'natural';
}

/**
 * The ratios of the question's knots at `spacing`: the cubic through them (chordEnd's end), its
 * multipliers of knot k (the linear response at the knots' own parameters), and the ratios of
 * SPACING_STEPS successive steps each side of k; null when a step reaches an open end's
 * coefficient, a closed curve is too short for the two sides to be apart, or two neighbouring
 * knots coincide.
 */
export function stepRatios(model: Model, spacing: Spacing): MeasuredRatio[] | null {
  const k = model.k;
  if (k === null) return null;
  const count = model.knotsBefore.length / 2;
  if (model.curve === 'closed' && count < 2 * SPACING_STEPS + 2) return null;
  let m: Float64Array;
  let first: number;
  try {
    const end = chordEnd(model);
    const spline = interpolate({
      degree: 3,
      curve: model.curve,
      knots: model.knotsBefore,
      spacing,
      ...(end ? { end } : {}),
    });
    m = splineMultipliers(spline, k);
    first = spline.firstLabel;
  } catch {
    return null;
  }
  const size = m.length;
  const slot = (i: number): number | null => {
    if (model.curve === 'closed') return (((i - first) % size) + size) % size;
    // Not an end coefficient: a natural or not-a-knot end pins it to the end knot.
    const j = i - first;
    return j >= 1 && j < size - 1 ? j : null;
  };
  const label = (i: number) => (model.curve === 'closed' ? ((i % size) + size) % size : i);
  const out: MeasuredRatio[] = [];
  for (const side of [1, -1])
    for (let s = 1; s <= SPACING_STEPS; s++) {
      const a = slot(k + side * (s - 1));
      const b = slot(k + side * s);
      if (a === null || b === null || m[a] === 0) return null;
      out.push({ from: label(k + side * (s - 1)), to: label(k + side * s), ratio: m[b]! / m[a]! });
    }
  return out;
}

/** The largest |ratio − (√3 − 2)| of a list. */
const farthest = (ratios: readonly MeasuredRatio[]) =>
  ratios.reduce((w, r) => Math.max(w, Math.abs(r.ratio - PAPER_RATIO)), 0);

/** Why a spacing question does not fit: no steps, too close to call, or too near an open end. */
export type SpacingProblem =
  { problem: 'steps' } | { problem: 'close'; worst: number } | { problem: 'end'; worst: number };

/**
 * The spacing question's answer, or why it does not fit: "stays" when every chord ratio near k is
 * within SPACING_TOLERANCE of √3 − 2, else "varies"; `steps` as stepRatios's null. `strict` (a
 * set file's check) also refuses a figure whose farthest chord ratio is within SPACING_MARGIN of
 * the tolerance (`close`: too close to call), and a knot so near an open end that uniform
 * spacing's own ratios there are more than SPACING_MARGIN from √3 − 2 (`end`: the question is
 * about the spacing, not the end).
 */
export function spacingVerdict(model: Model, strict = false): SpacingAnswer | SpacingProblem {
  const ratios = stepRatios(model, 'chord');
  if (!ratios) return { problem: 'steps' };
  const worst = farthest(ratios);
  if (strict) {
    const uniform = stepRatios(model, 'uniform');
    if (!uniform) return { problem: 'steps' };
    const off = farthest(uniform);
    if (off > SPACING_MARGIN) return { problem: 'end', worst: off };
    if (Math.abs(worst - SPACING_TOLERANCE) < SPACING_MARGIN) return { problem: 'close', worst };
  }
  const choice = worst <= SPACING_TOLERANCE ? 'stays' : 'varies';
  const end =
    chordEnd(model) === 'not-a-knot' ? 'not-a-knot' : model.curve === 'open' ? 'natural' : null;
  return { kind: 'spacing', choice, k: model.k!, ratios, worst, tolerance: SPACING_TOLERANCE, end };
}

/** The spacing question's answer (spacingVerdict), or null when it does not fit. */
export function spacingAnswer(model: Model, strict = false): SpacingAnswer | null {
  const v = spacingVerdict(model, strict);
  return 'problem' in v ? null : v;
}
