/** The error every spline function throws for bad input: it names the argument and the allowed range. */
export class SplineError extends Error {
  /** The name of the offending argument, e.g. `"k"` or `"knots"`. */
  readonly argument: string;
  /** What would have been accepted, in words, e.g. `"an integer from 1 to 11"`. */
  readonly allowed: string;

  constructor(argument: string, allowed: string, got: string) {
    super(`${argument} must be ${allowed} (got ${got})`);
    this.name = 'SplineError';
    this.argument = argument;
    this.allowed = allowed;
  }
}

/** A short, safe rendering of a bad value for an error message. */
export function showValue(value: unknown): string {
  if (typeof value === 'number') return String(value);
  if (typeof value === 'string')
    return JSON.stringify(value.length > 40 ? `${value.slice(0, 40)}…` : value);
  if (value === null || value === undefined) return String(value);
  if (Array.isArray(value) || ArrayBuffer.isView(value))
    return `an array of length ${(value as ArrayLike<unknown>).length}`;
  return typeof value;
}
