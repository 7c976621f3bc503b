// The model's few sentences with numbers in them (control mode's words) write those numbers here:
// the true minus sign (U+2212), as src/view/format.ts writes every number the view shows. The
// model may not import the view (scripts/layers.ts), so this is its own two lines.

/** `digits` decimals with U+2212 for a negative, and no sign on one that rounds to zero: "−0.833". */
export function fixedText(v: number, digits: number): string {
  const t = v.toFixed(digits);
  return /^-0\.?0*$/.test(t) ? t.slice(1) : t.replace('-', '\u2212');
}
