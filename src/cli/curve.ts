import { csvFormatRows } from 'd3-dsv';
import { interpolate, respline, sampleSpline } from '../spline/degrees.ts';
import { integerFlag, parseFlags, UsageError } from './args.ts';
import {
  curveFlag,
  DEGREE_FLAGS,
  degreeFlag,
  endFlag,
  knotsFlag,
  moveFlag,
  seamFlag,
  spacingFlag,
} from './degreeFlags.ts';

/** The usage lines of the curve command. */
export const CURVE_USAGE = `usage: knotshift curve --curve open|closed --knots 'x,y;…' --samples M [--degree 2|3|4|5]
                [--spacing uniform|chord|centripetal] [--end paper|natural|not-a-knot] [--seam mid|scipy]
                [--k K --d dx,dy] [--format json|csv]
  Prints M points of the curve at equal steps of the normalised parameter from the first knot to
  the last (closed: the whole loop, back to P_0); with --k and --d, also the curve after moving
  knot k by (dx, dy), re-solved through the moved knots: {"points": [[x, y], …], "after": […]}.`;

/** The most points curve prints. */
export const MAX_SAMPLES = 100_000;

const FLAGS = ['curve', 'samples', 'end', 'k', 'd', 'format', ...DEGREE_FLAGS];

const pairs = (flat: Float64Array): [number, number][] =>
  Array.from({ length: flat.length / 2 }, (_, j) => [flat[2 * j]!, flat[2 * j + 1]!]);

/** Runs `knotshift curve …`: returns the text, or throws a UsageError (or SplineError). */
export function curveCommand(argv: string[]): string {
  const flags = parseFlags(argv, FLAGS);
  const format = flags.get('format') ?? 'json';
  if (format !== 'json' && format !== 'csv')
    throw new UsageError(`--format must be json or csv (got ${JSON.stringify(format)})`);
  const curve = curveFlag(flags);
  const knots = knotsFlag(flags);
  const samples = integerFlag(flags, 'samples');
  if (samples < 2 || samples > MAX_SAMPLES)
    throw new UsageError(`--samples must be from 2 to ${MAX_SAMPLES} (got ${samples})`);
  if (flags.has('k') !== flags.has('d'))
    throw new UsageError('--k and --d go together: give both or neither');
  const end = endFlag(flags);
  const seam = seamFlag(flags);
  const spec = {
    degree: degreeFlag(flags),
    curve,
    knots,
    spacing: spacingFlag(flags),
    ...(end === undefined ? {} : { end }),
    ...(seam === undefined ? {} : { seam }),
  };
  let before = interpolate(spec);
  let after: Float64Array | null = null;
  if (flags.has('k')) {
    const [dx, dy] = moveFlag(flags);
    const moved = respline(spec, integerFlag(flags, 'k'), dx, dy);
    before = moved.before;
    after = sampleSpline(moved.after, samples);
  }
  const points = sampleSpline(before, samples);
  if (format === 'json')
    return `${JSON.stringify(after ? { points: pairs(points), after: pairs(after) } : { points: pairs(points) })}\n`;
  const rows: string[][] = [after ? ['i', 'x', 'y', 'after_x', 'after_y'] : ['i', 'x', 'y']];
  for (let j = 0; j < samples; j++) {
    const row = [j, points[2 * j]!, points[2 * j + 1]!];
    if (after) row.push(after[2 * j]!, after[2 * j + 1]!);
    rows.push(row.map(String));
  }
  return `${csvFormatRows(rows)}\n`;
}
