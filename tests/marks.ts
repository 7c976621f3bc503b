// Recognises the figure's marks by the shape of their absolute path data (see src/view/marks.ts).
const N = '-?[\\d.]+(?:e-?\\d+)?';
const CROSS = new RegExp(`^M${N},${N}L${N},${N}M${N},${N}L${N},${N}$`);
const PLUS = new RegExp(`^M${N},${N}H${N}M${N},${N}V${N}$`);

/** Is this path data a × mark (a control point before the move)? */
export const isCross = (d: string | null) => d !== null && CROSS.test(d);
/** Is this path data a + mark (a control point after the move)? */
export const isPlus = (d: string | null) => d !== null && PLUS.test(d);
