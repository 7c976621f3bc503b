import { expect, it } from 'vitest';
import { CROSS, crossAt, PLUS, plusAt } from '../../src/view/marks.ts';
import { isCross, isPlus } from '../marks.ts';

/** Path data with every coordinate pair shifted by (dx, dy); H and V take one coordinate. */
function shifted(d: string, dx: number, dy: number): string {
  return d.replace(/([MLHV])(-?[\d.]+)(?:,(-?[\d.]+))?/g, (_, c: string, a: string, b?: string) =>
    c === 'H'
      ? `H${Number(a) + dx}`
      : c === 'V'
        ? `V${Number(a) + dy}`
        : `${c}${Number(a) + dx},${Number(b) + dy}`,
  );
}

it('crossAt and plusAt are the legend’s × and + moved to (x, y), rounded to 0.01 px', () => {
  for (const [x, y] of [
    [0, 0],
    [100.25, 37.5],
    [-3, 720],
  ] as const) {
    expect(crossAt(x, y)).toBe(shifted(CROSS, x, y));
    expect(plusAt(x, y)).toBe(shifted(PLUS, x, y));
  }
  expect(crossAt(1 / 3, 2 / 3)).toBe('M-4.17,-3.83L4.83,5.17M-4.17,5.17L4.83,-3.83');
  expect([isCross(crossAt(5, 6)), isPlus(crossAt(5, 6))]).toEqual([true, false]);
  expect([isCross(plusAt(5, 6)), isPlus(plusAt(5, 6))]).toEqual([false, true]);
});
