import { describe, expect, it } from 'vitest';
import {
  fixed,
  fixedOrNone,
  MINUS,
  percent,
  readable,
  sci,
  scientific,
  short,
  significant,
  timesTen,
} from '../../src/view/format.ts';

describe('the view’s numbers', () => {
  it('one minus sign, U+2212, and no hyphen anywhere in a number', () => {
    expect(MINUS).toBe('\u2212');
    const shown = [
      fixed(-1.5, 2),
      short(-1.5),
      significant(-1.5e-5, 3),
      scientific(-1.5e-5, 1),
      sci(-1.5e-5),
      readable(-1.5e-5),
      percent(-0.015, 1),
    ];
    for (const s of shown) {
      expect(s).not.toContain('-');
      expect(s).toContain(MINUS);
    }
  });

  it('fixed: true minus, no negative zero', () => {
    expect(fixed(-0.4641016, 4)).toBe('−0.4641');
    expect(fixed(1.7320508, 6)).toBe('1.732051');
    expect(fixed(-0.0001, 2)).toBe('0.00');
    expect(fixed(-0.4, 0)).toBe('0');
    expect(fixed(-12.5, 1)).toBe('−12.5');
    expect(fixedOrNone(null, 4)).toBe('—');
    expect(fixedOrNone(undefined, 4)).toBe('—');
    expect(fixedOrNone(-0.26794919, 4)).toBe('−0.2679');
  });

  it('sci: three significant figures, as printed: × 10 and a superscript exponent, true minus', () => {
    expect(sci(0.00128)).toBe('1.28 × 10⁻³');
    expect(sci(-6.61e-6)).toBe('−6.61 × 10⁻⁶');
    expect(sci(254)).toBe('2.54 × 10²');
    expect(sci(1.5e-12)).toBe('1.50 × 10⁻¹²');
    expect(sci(Math.PI)).toBe('3.14');
    expect(sci(0)).toBe('0');
  });

  it('timesTen reads back as the number scientific writes (every exponent, both signs)', () => {
    const SUP = '⁰¹²³⁴⁵⁶⁷⁸⁹';
    for (let e = -30; e <= 30; e++)
      for (const v of [1.234 * 10 ** e, -9.876 * 10 ** e]) {
        const m = /^(−?[\d.]+)(?: × 10(⁻?)([⁰¹²³⁴⁵⁶⁷⁸⁹]+))?$/.exec(timesTen(v, 3))!;
        expect(m, timesTen(v, 3)).not.toBeNull();
        const exp = m[3] ? Number([...m[3]].map((c) => SUP.indexOf(c)).join('')) : 0;
        const back = Number(m[1]!.replace('−', '-')) * 10 ** ((m[2] ? -1 : 1) * exp);
        const plain = Number(scientific(v, 3).replaceAll('−', '-'));
        expect(Math.abs(back / plain - 1), timesTen(v, 3)).toBeLessThan(1e-12);
      }
  });

  it('scientific: d3-format’s e+ unless told, trailing zeros on request', () => {
    expect(scientific(0.43, 1)).toBe('4.3e−1');
    expect(scientific(1.19e9, 1)).toBe('1.2e+9');
    expect(scientific(1.19e9, 1, { plus: false })).toBe('1.2e9');
    expect(scientific(1e-6, 2, { trim: true })).toBe('1e−6');
  });

  it('short: at most two decimals (unless told), no trailing zeros', () => {
    expect(short(14)).toBe('14');
    expect(short(-12.345)).toBe('−12.35');
    expect(short(0.5)).toBe('0.5');
    expect(short(-0.001)).toBe('0');
    expect(short(15.0000001, 6)).toBe('15');
  });

  it('significant and readable: significant digits, exponent form when tiny', () => {
    expect(significant(Math.sqrt(3), 4)).toBe('1.732');
    expect(significant(0.5, 4)).toBe('0.5000');
    expect(significant(0.5, 4, true)).toBe('0.5');
    expect(readable(0.267949)).toBe('0.268');
    expect(readable(-1.234e-5)).toBe('−1.23e−5');
    expect(readable(0)).toBe('0');
  });

  it('percent: a fraction with its digits and a spaced %', () => {
    expect(percent(0.0366, 1)).toBe('3.7 %');
    expect(percent(0.00012, 3)).toBe('0.012 %');
  });
});
