/** Path data of the paper's marks, centred on 0,0, in px: × for control points before, + after. */
export const CROSS = 'M-4.5,-4.5L4.5,4.5M-4.5,4.5L4.5,-4.5';
export const PLUS = 'M-6,0H6M0,-6V6';

const r = (v: number) => Math.round(v * 100) / 100;

/** The × of a control point before the move, centred on (x, y) px: absolute path data, no transform. */
export function crossAt(x: number, y: number): string {
  const [a, b, c, d] = [r(x - 4.5), r(x + 4.5), r(y - 4.5), r(y + 4.5)];
  return `M${a},${c}L${b},${d}M${a},${d}L${b},${c}`;
}

/** The + of a control point after the move, centred on (x, y) px. */
export function plusAt(x: number, y: number): string {
  const [cx, cy] = [r(x), r(y)];
  return `M${r(x - 6)},${cy}H${r(x + 6)}M${cx},${r(y - 6)}V${r(y + 6)}`;
}

let counter = 0;

/** A document-unique id prefix, so several figures on one page keep their markers apart. */
export function uniqueId(prefix: string): string {
  counter += 1;
  return `${prefix}-${counter}`;
}
