import { ENDS, type End, SplineError } from '../spline/index.ts';
import { integerFlag, parseFlags, UsageError } from './args.ts';
import { FIGURE_USAGE, figureCommand } from './figure.ts';
import { type Format, formatTable, tableData } from './table.ts';

const USAGE = `usage: knotshift table --curve open|closed --n N --k K [--format md|csv|json]
                      [--end paper|natural|not-a-knot]
  Prints Tables 1 (multipliers m_i) and 2 (segment differences D_i) of Yamasaki & Aizawa (1987)
  for a move of knot k: exact values, the paper's corrected closed forms, and the print where it exists.
  --end picks an open curve's end condition (default paper; the others have no paper or printed values).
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
    if (command !== 'table')
      throw new UsageError(`unknown command ${JSON.stringify(command)} (try: table, figure)`);
    const flags = parseFlags(rest, ['curve', 'n', 'k', 'format', 'end']);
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
    const n = integerFlag(flags, 'n');
    if (n > 1_000_000) throw new UsageError(`--n must be at most 1000000 (got ${n})`);
    out(formatTable(tableData(curve, n, integerFlag(flags, 'k'), end), format));
    return 0;
  } catch (e) {
    if (e instanceof UsageError || e instanceof SplineError) {
      err(`knotshift: ${e.message.replace(/\s+/g, ' ')}\n`);
      return 2;
    }
    throw e;
  }
}
