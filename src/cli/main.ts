import { ENDS, type End, nFromKnotCount, SplineError } from '../spline/index.ts';
import { integerFlag, parseFlags, UsageError } from './args.ts';
import { CURVE_USAGE, curveCommand } from './curve.ts';
import { DEGREE_FLAGS, degreeFlag, knotsFlag, seamFlag, spacingFlag } from './degreeFlags.ts';
import { degreeTableData } from './degreeTable.ts';
import { FIGURE_USAGE, figureCommand } from './figure.ts';
import { type Format, formatTable, tableData } from './table.ts';

const USAGE = `usage: knotshift table --curve open|closed --n N --k K [--format md|csv|json]
                      [--end paper|natural|not-a-knot] [--degree 2|3|4|5]
                      [--knots 'x,y;…' [--spacing uniform|chord|centripetal]] [--seam mid|scipy]
  Prints Tables 1 (multipliers m_i) and 2 (segment differences D_i) of Yamasaki & Aizawa (1987)
  for a move of knot k: exact values, the paper's corrected closed forms, and the print where it exists.
  --end picks an open curve's end condition (default paper; the others have no paper or printed values).
  --degree (default 3) and --spacing (with --knots, which then give n) go beyond the paper: its
  columns are empty unless the degree is 3 and the spacing uniform; --seam places a closed
  even-degree curve's knots (mid-points, the default, or scipy's).
${CURVE_USAGE}
${FIGURE_USAGE}`;

/** Runs the CLI; returns the exit status. Output goes through the given writers (testable). */
export function run(argv: string[], out: (s: string) => void, err: (s: string) => void): number {
  try {
    const [command, ...rest] = argv;
    if (command === undefined || command === '--help' || command === '-h' || command === 'help') {
      // Asked for help: usage on stdout, status 0. No command at all: a usage error, on stderr.
      if (command === undefined) {
        err(`${USAGE}\n`);
        return 2;
      }
      out(`${USAGE}\n`);
      return 0;
    }
    if (command === 'figure') {
      out(figureCommand(rest));
      return 0;
    }
    if (command === 'curve') {
      out(curveCommand(rest));
      return 0;
    }
    if (command !== 'table')
      throw new UsageError(
        `unknown command ${JSON.stringify(command)} (try: table, figure) or curve`,
      );
    const flags = parseFlags(rest, ['curve', 'n', 'k', 'format', 'end', ...DEGREE_FLAGS]);
    const curve = flags.get('curve') ?? 'open';
    if (curve !== 'open' && curve !== 'closed') {
      throw new UsageError(`--curve must be open or closed (got ${JSON.stringify(curve)})`);
    }
    const format = (flags.get('format') ?? 'md') as Format;
    if (!['md', 'csv', 'json'].includes(format)) {
      throw new UsageError(`--format must be md, csv or json (got ${JSON.stringify(format)})`);
    }
    const end = (flags.get('end') ?? 'paper') as End;
    if (!ENDS.includes(end)) {
      throw new UsageError(`--end must be ${ENDS.join(', ')} (got ${JSON.stringify(end)})`);
    }
    const degree = degreeFlag(flags);
    const spacing = spacingFlag(flags);
    const seam = seamFlag(flags);
    const knots = flags.has('knots') ? knotsFlag(flags) : null;
    const n = knots ? nFromKnotCount(knots.length / 2, curve) : integerFlag(flags, 'n');
    if (knots && flags.has('n') && integerFlag(flags, 'n') !== n)
      throw new UsageError(`--n must match --knots: ${knots.length / 2} knots make n = ${n}`);
    if (n > 1_000_000) throw new UsageError(`--n must be at most 1000000 (got ${n})`);
    const k = integerFlag(flags, 'k');
    const paper = degree === 3 && spacing === 'uniform';
    if (!paper && n > 100_000)
      throw new UsageError(`--n must be at most 100000 beyond the paper's curve (got ${n})`);
    out(
      formatTable(
        paper
          ? tableData(curve, n, k, end)
          : degreeTableData(
              curve,
              n,
              k,
              degree,
              spacing,
              knots,
              flags.get('end') as End | undefined,
              seam,
            ),
        format,
      ),
    );
    return 0;
  } catch (e) {
    if (e instanceof UsageError || e instanceof SplineError) {
      err(`knotshift: ${e.message.replace(/\s+/g, ' ')}\n`);
      return 2;
    }
    throw e;
  }
}
