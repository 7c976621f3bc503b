import {
  assertDegree,
  type Degree,
  SEAMS,
  type Seam,
  SPACINGS,
  type Spacing,
} from '../spline/degrees.ts';
import { type Curve, ENDS, type End } from '../spline/index.ts';
import { integerFlag, UsageError } from './args.ts';

/** The flags issue 27 added to `table` and `curve`: the degree, spacing, seam and knots. */
export const DEGREE_FLAGS = ['degree', 'spacing', 'seam', 'knots'] as const;

/** `--curve open|closed`, open by default. */
export function curveFlag(flags: Map<string, string>): Curve {
  const curve = flags.get('curve') ?? 'open';
  if (curve !== 'open' && curve !== 'closed')
    throw new UsageError(`--curve must be open or closed (got ${JSON.stringify(curve)})`);
  return curve;
}

/** `--degree D`, 2 to 5, 3 by default. */
export function degreeFlag(flags: Map<string, string>): Degree {
  if (!flags.has('degree')) return 3;
  const d = integerFlag(flags, 'degree');
  try {
    assertDegree(d);
  } catch {
    throw new UsageError(`--degree must be 2, 3, 4 or 5 (got ${d})`);
  }
  return d;
}

/** `--spacing uniform|chord|centripetal`, uniform by default. */
export function spacingFlag(flags: Map<string, string>): Spacing {
  const s = (flags.get('spacing') ?? 'uniform') as Spacing;
  if (!SPACINGS.includes(s))
    throw new UsageError(`--spacing must be ${SPACINGS.join(', ')} (got ${JSON.stringify(s)})`);
  return s;
}

/** `--seam mid|scipy` (a closed curve of even degree), or undefined. */
export function seamFlag(flags: Map<string, string>): Seam | undefined {
  const s = flags.get('seam');
  if (s === undefined) return undefined;
  if (!SEAMS.includes(s as Seam))
    throw new UsageError(`--seam must be ${SEAMS.join(' or ')} (got ${JSON.stringify(s)})`);
  return s as Seam;
}

/** `--end paper|natural|not-a-knot`, or undefined (the curve's default). */
export function endFlag(flags: Map<string, string>): End | undefined {
  const end = flags.get('end');
  if (end === undefined) return undefined;
  if (!ENDS.includes(end as End))
    throw new UsageError(`--end must be ${ENDS.join(', ')} (got ${JSON.stringify(end)})`);
  return end as End;
}

/** A number from a flag's text, or a usage error naming the flag. */
function num(text: string, what: string): number {
  const t = text.trim();
  const v = t === '' ? Number.NaN : Number(t);
  if (!Number.isFinite(v))
    throw new UsageError(`${what} must be a finite number (got ${JSON.stringify(text)})`);
  return v;
}

/** `--knots 'x,y;x,y;…'` (a trailing ';' allowed) as interleaved coordinates. */
export function knotsFlag(flags: Map<string, string>): Float64Array {
  const text = flags.get('knots');
  if (text === undefined) throw new UsageError('--knots is required');
  const pairs = text.trim().replace(/;\s*$/, '').split(';');
  const out = new Float64Array(2 * pairs.length);
  pairs.forEach((pair, j) => {
    const xy = pair.split(',');
    if (xy.length !== 2)
      throw new UsageError(`--knots must be 'x,y;x,y;…': knot ${j + 1} is ${JSON.stringify(pair)}`);
    out[2 * j] = num(xy[0]!, `--knots: knot ${j + 1}'s x`);
    out[2 * j + 1] = num(xy[1]!, `--knots: knot ${j + 1}'s y`);
  });
  return out;
}

/** `--d dx,dy`. */
export function moveFlag(flags: Map<string, string>): [number, number] {
  const text = flags.get('d')!;
  const xy = text.split(',');
  if (xy.length !== 2) throw new UsageError(`--d must be dx,dy (got ${JSON.stringify(text)})`);
  return [num(xy[0]!, '--d: dx'), num(xy[1]!, '--d: dy')];
}
