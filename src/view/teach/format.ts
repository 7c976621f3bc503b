// Numbers in the teaching parts' sentences and tables, written one way in all four parts.

/** A number with fixed digits and a true minus sign (U+2212); a negative that rounds to zero is 0. */
export function fixed(v: number, digits: number): string {
  return v
    .toFixed(digits)
    .replace(/^-(?=\d)/, '−')
    .replace(/^−(0\.?0*)$/, '$1');
}

/** A small value in scientific notation, 3 significant figures, true minus signs: 1.28e−3. */
export function sci(v: number): string {
  return v === 0 ? '0' : v.toExponential(2).replaceAll('-', '−').replace('e+', 'e');
}

/** A short number (a move's components): at most two decimals, no trailing zeros, a true minus. */
export function short(v: number): string {
  return String(Number(v.toFixed(2))).replace(/^-/, '−');
}
