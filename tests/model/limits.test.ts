import { describe, expect, it } from 'vitest';
import { isBig, STEP_KNOTS } from '../../src/model/limits.ts';

describe('isBig', () => {
  it('is true from STEP_KNOTS knots on, false below', () => {
    expect(isBig(STEP_KNOTS - 1)).toBe(false);
    expect(isBig(STEP_KNOTS)).toBe(true);
    expect(isBig(100_000)).toBe(true);
    expect(isBig(0)).toBe(false);
  });
});
