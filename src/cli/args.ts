/** A command-line usage error: printed as one line on stderr, exit status 2. */
export class UsageError extends Error {
  override name = 'UsageError';
}

/**
 * Parses `--name value` and `--name=value` pairs; every flag takes a value except the `switches`
 * (`--name` alone, read as ''); unknown ones are errors.
 */
export function parseFlags(
  argv: string[],
  known: readonly string[],
  switches: readonly string[] = [],
): Map<string, string> {
  const flags = new Map<string, string>();
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i]!;
    if (!arg.startsWith('--')) throw new UsageError(`unexpected argument ${JSON.stringify(arg)}`);
    const eq = arg.indexOf('=');
    const name = arg.slice(2, eq < 0 ? undefined : eq);
    if (!known.includes(name)) {
      throw new UsageError(
        `unknown option --${name} (known: ${known.map((k) => `--${k}`).join(', ')})`,
      );
    }
    if (switches.includes(name)) {
      if (eq >= 0) throw new UsageError(`--${name} takes no value`);
      if (flags.has(name)) throw new UsageError(`--${name} given twice`);
      flags.set(name, '');
      continue;
    }
    const value = eq < 0 ? argv[++i] : arg.slice(eq + 1);
    if (value === undefined || (eq < 0 && value.startsWith('--')))
      throw new UsageError(`--${name} needs a value`);
    if (flags.has(name)) throw new UsageError(`--${name} given twice`);
    flags.set(name, value);
  }
  return flags;
}

/** A strict integer from a flag's text: digits only, with an optional minus sign. */
export function integerFlag(flags: Map<string, string>, name: string): number {
  const text = flags.get(name);
  if (text === undefined) throw new UsageError(`--${name} is required`);
  if (!/^-?\d{1,15}$/.test(text.trim()))
    throw new UsageError(`--${name} must be an integer (got ${JSON.stringify(text)})`);
  return Number(text);
}
