/** Path data of the paper's marks, centred on 0,0, in px: × for control points before, + after. */
export const CROSS = 'M-4.5,-4.5L4.5,4.5M-4.5,4.5L4.5,-4.5';
export const PLUS = 'M-6,0H6M0,-6V6';

let counter = 0;

/** A document-unique id prefix, so several figures on one page keep their markers apart. */
export function uniqueId(prefix: string): string {
  counter += 1;
  return `${prefix}-${counter}`;
}
