import { describe, expect, it } from 'vitest';
import { fixed, sci, short } from '../../../src/view/teach/format.ts';

describe('the teaching parts’ numbers', () => {
  it('fixed: true minus, no negative zero', () => {
    expect(fixed(-0.4641016, 4)).toBe('−0.4641');
    expect(fixed(1.7320508, 6)).toBe('1.732051');
    expect(fixed(-0.0001, 2)).toBe('0.00');
    expect(fixed(-0.4, 0)).toBe('0');
    expect(fixed(-12.5, 1)).toBe('−12.5');
  });

  it('sci: three significant figures, e without +, true minus', () => {
    expect(sci(0.00128)).toBe('1.28e−3');
    expect(sci(-6.61e-6)).toBe('−6.61e−6');
    expect(sci(254)).toBe('2.54e2');
    expect(sci(0)).toBe('0');
  });

  it('short: at most two decimals, no trailing zeros', () => {
    expect(short(14)).toBe('14');
    expect(short(-12.345)).toBe('−12.35');
    expect(short(0.5)).toBe('0.5');
  });
});
