import { format } from 'd3-format';

// Every number the view shows is written here, one way: d3-format's specs, with the true minus
// sign (U+2212) for the sign and for an exponent (d3-format writes "−1.2e-4": the exponent keeps
// the hyphen), and a negative that rounds to zero shown without its sign.

/** The minus sign of every number shown (U+2212, not the hyphen-minus). */
export const MINUS = '\u2212';

/** What a table cell or sentence shows for a value that does not exist. */
export const NONE = '—';

const specs = new Map<string, (v: number) => string>();
/** d3-format's formatter for `spec`, built once, with the true minus in the exponent too. */
function d3(spec: string, v: number): string {
  let f = specs.get(spec);
  if (!f) {
    f = format(spec);
    specs.set(spec, f);
  }
  return f(v).replace('e-', `e${MINUS}`);
}

/** `digits` decimals: `fixed(-0.4641016, 4)` is "−0.4641", `fixed(-0.0001, 2)` is "0.00". */
export function fixed(v: number, digits: number): string {
  return d3(`.${digits}f`, v);
}

/** `digits` decimals, or "—" when there is no value. */
export function fixedOrNone(v: number | null | undefined, digits: number): string {
  return v === null || v === undefined ? NONE : fixed(v, digits);
}

/** At most `digits` decimals (2 unless told), trailing zeros dropped: 14, −12.35, 0.5. */
export function short(v: number, digits = 2): string {
  return d3(`.${digits}~f`, v);
}

/** `digits` significant digits (`trim`: trailing zeros dropped): 1.732, −0.2679, 0.03664. */
export function significant(v: number, digits: number, trim = false): string {
  return d3(`.${digits}${trim ? '~' : ''}r`, v);
}

/** How `scientific` writes its exponent and mantissa. */
export interface ScientificOptions {
  /** Drop the mantissa's trailing zeros (1e−6, not 1.00e−6). */
  trim?: boolean;
  /** Write a positive exponent with its sign, as d3-format does (2.4e+1); else 2.4e1. */
  plus?: boolean;
}

/** Scientific notation with `decimals` in the mantissa: 4.3e−1, −6.61e−6, 2.4e+1. */
export function scientific(v: number, decimals: number, o: ScientificOptions = {}): string {
  const s = d3(`.${decimals}${o.trim ? '~' : ''}e`, v);
  return o.plus === false ? s.replace('e+', 'e') : s;
}

const SUPERSCRIPT = '⁰¹²³⁴⁵⁶⁷⁸⁹';

/**
 * Scientific notation as it is printed, for a reader: `timesTen(0.00128, 2)` is "1.28 × 10⁻³",
 * `timesTen(254, 2)` "2.54 × 10²", and an exponent 0 is left out ("3.14"). Exports and CSV keep
 * `scientific`'s plain form, which programs read.
 */
export function timesTen(v: number, decimals: number, trim = false): string {
  const [mantissa, exponent] = scientific(v, decimals, { trim, plus: false }).split('e') as [
    string,
    string,
  ];
  if (exponent === '0') return mantissa;
  const sup = exponent.replace(MINUS, '⁻').replace(/\d/g, (d) => SUPERSCRIPT[Number(d)]!);
  return `${mantissa} × 10${sup}`;
}

/** A small value's size, 3 significant figures, and 0 as "0": 1.28 × 10⁻³, 2.54 × 10². */
export function sci(v: number): string {
  return v === 0 ? '0' : timesTen(v, 2);
}

/** A value as a person reads it: `digits` significant digits, exponent form below 10⁻³. */
export function readable(v: number, digits = 3): string {
  return Math.abs(v) < 1e-3 && v !== 0
    ? scientific(v, digits - 1, { trim: true })
    : significant(v, digits, true);
}

/** `readable` as printed for a reader: 3 significant digits, × 10ⁿ below 10⁻³ (1.2 × 10⁻⁵). */
export function printed(v: number, digits = 3): string {
  return Math.abs(v) < 1e-3 && v !== 0
    ? timesTen(v, digits - 1, true)
    : significant(v, digits, true);
}

/** A fraction as a percentage with `digits` decimals: `percent(0.0366, 1)` is "3.7 %". */
export function percent(fraction: number, digits: number): string {
  return `${fixed(100 * fraction, digits)} %`;
}
