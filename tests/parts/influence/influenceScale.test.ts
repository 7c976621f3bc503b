import { lab, rgb } from 'd3-color';
import { describe, expect, it } from 'vitest';
import { influenceMatrix } from '../../../src/model/influenceMatrix.ts';
import {
  barTicks,
  labelled,
  tickText,
  topText,
} from '../../../src/parts/influence/influenceLegend.ts';
import {
  GAP,
  influenceCellColour,
  L_DEEP,
  L_PALE,
  LOG_MIN,
  labRgb,
  rampColour,
  scaleTop,
  signedLogT,
  TOP_MIN,
  ZERO_COLOUR,
} from '../../../src/parts/influence/influenceScale.ts';
import { ENDS } from '../../../src/spline/index.ts';
import { denseMatrix, denseSolve } from '../../helpers.ts';
import { denseAllMultipliers } from '../../spline/dense.ts';

/** CIE L*, a*, b* of a colour, by d3-color (an independent conversion: D50-adapted Lab). */
const labOf = (colour: string) => lab(rgb(colour));
/** How far apart two colours are, CIE76 ΔE (d3-color's Lab). */
const deltaE = (p: string, q: string) => {
  const [a, b] = [labOf(p), labOf(q)];
  return Math.hypot(a.l - b.l, a.a - b.a, a.b - b.b);
};

describe('the influence matrix’s colour scale', () => {
  it('writes CIE Lab as sRGB: d3-color reads back its lightness and hue', () => {
    for (const [L, a, b] of [
      [50, 0, 0],
      [30, 10, -45],
      [60, 35, 29],
      [96, -2, -7],
      [84, 0, 0],
    ] as const) {
      // d3-color's Lab is D50 (Bradford-adapted), ours D65: their L* agree (Y is kept).
      const back = labOf(labRgb(L, a, b));
      expect(Math.abs(back.l - L), `L* ${L}`).toBeLessThan(1.5);
      // The hue's quadrant too: the sign of a* and b* (both white points keep it).
      if (Math.abs(a) > 5) expect(Math.sign(back.a)).toBe(Math.sign(a));
      if (Math.abs(b) > 5) expect(Math.sign(back.b)).toBe(Math.sign(b));
    }
    expect(labRgb(100, 0, 0)).toBe('rgb(255, 255, 255)');
    expect(labRgb(0, 0, 0)).toBe('rgb(0, 0, 0)');
  });

  it('puts the sign in the hue (positive blue, negative red) and 0 in a grey of its own', () => {
    for (const v of [1e-9, 1e-4, 3.2e-4, 0.0333, 0.4641, 1, Math.sqrt(3)]) {
      const plus = labOf(influenceCellColour(v));
      const minus = labOf(influenceCellColour(-v));
      expect(plus.b, `${v}: blue`).toBeLessThan(-3);
      expect(minus.a, `${-v}: red`).toBeGreaterThan(3);
      expect(signedLogT(v)).toBeGreaterThan(0.5);
      expect(signedLogT(-v)).toBeLessThan(0.5);
    }
    expect(influenceCellColour(0)).toBe(ZERO_COLOUR);
    expect(influenceCellColour(Number.NaN)).toBe(ZERO_COLOUR);
    const zero = labOf(ZERO_COLOUR);
    expect(Math.hypot(zero.a, zero.b)).toBeLessThan(1); // neutral
    // An exact zero is told from the palest tint of either sign.
    expect(deltaE(ZERO_COLOUR, influenceCellColour(1e-12))).toBeGreaterThan(10);
    expect(deltaE(ZERO_COLOUR, influenceCellColour(-1e-12))).toBeGreaterThan(10);
  });

  it('keeps 1.732 and −0.464 apart and neither near-black; each step of the band is about 9 L* lighter', () => {
    // The band of Fig. 2's row 6 (NOTES.md, exact): every step × (√3 − 2).
    const band = [1.732049, -0.464098, 0.124343, -0.033275, 0.008757, -0.001751];
    const top = Math.sqrt(3);
    const L = band.map((v) => labOf(influenceCellColour(v, top)).l);
    expect(L[0]!).toBeGreaterThanOrEqual(L_DEEP - 2);
    expect(L[0]!).toBeGreaterThan(25); // not near-black
    expect(L[1]!).toBeGreaterThan(25);
    for (let j = 1; j < band.length; j++)
      expect(L[j]! - L[j - 1]!, `step ${j}`).toBeGreaterThan(7.5);
    // And the colours, not only their lightness, are far apart (hue and depth).
    expect(deltaE(influenceCellColour(band[0]!, top), influenceCellColour(band[1]!, top))).toBe(
      deltaE(influenceCellColour(band[1]!, top), influenceCellColour(band[0]!, top)),
    );
    expect(
      deltaE(influenceCellColour(band[0]!, top), influenceCellColour(band[1]!, top)),
    ).toBeGreaterThan(40);
    // The palest tint is at the floor and below it.
    expect(labOf(influenceCellColour(10 ** LOG_MIN, top)).l).toBeCloseTo(L_PALE, 0);
    expect(influenceCellColour(1e-30, top)).toBe(influenceCellColour(10 ** LOG_MIN, top));
  });

  it('places |m| on the bar linearly in log₁₀|m|, from GAP at 10⁻⁴ to the end at the top', () => {
    expect(signedLogT(0)).toBe(0.5);
    expect(signedLogT(10 ** LOG_MIN)).toBeCloseTo(0.5 + GAP / 2, 12);
    expect(signedLogT(TOP_MIN)).toBeCloseTo(1, 12);
    expect(signedLogT(-TOP_MIN)).toBeCloseTo(0, 12);
    expect(signedLogT(10)).toBe(1);
    const step = signedLogT(1e-2) - signedLogT(1e-3);
    expect(signedLogT(1e-1) - signedLogT(1e-2)).toBeCloseTo(step, 12);
    // The bar's colour at a value's place is that value's colour (within rounding of a channel).
    for (const v of [0.5, -0.02, 3e-4, 1.7]) {
      const [a, b] = [rgb(rampColour(signedLogT(v))), rgb(influenceCellColour(v))];
      expect(Math.abs(a.r - b.r) + Math.abs(a.g - b.g) + Math.abs(a.b - b.b)).toBeLessThanOrEqual(
        3,
      );
    }
    expect(rampColour(0.5)).toBe(ZERO_COLOUR);
  });

  it('takes its top from the largest |m| shown: the dense inverse’s, for every end condition and closed curves', () => {
    for (const end of ENDS) {
      const m = influenceMatrix(12, 'open', end, 6);
      const dense = [...denseAllMultipliers(12, end)!].map(Math.abs);
      expect(scaleTop(m.values), end).toBeCloseTo(Math.max(...dense), 12);
    }
    expect(scaleTop(influenceMatrix(12, 'open', 'paper', 6).values)).toBeCloseTo(1.732049, 6);
    expect(scaleTop(influenceMatrix(12, 'open', 'natural', 6).values)).toBeCloseTo(2.2679, 4);
    expect(scaleTop(influenceMatrix(12, 'open', 'not-a-knot', 6).values)).toBeCloseTo(5.4291, 4);
    // Natural ends: m₀ of row P₁ tends to 4 − √3 (spline/ends.ts).
    expect(scaleTop(influenceMatrix(40, 'open', 'natural', 6).values)).toBeCloseTo(
      4 - Math.sqrt(3),
      12,
    );
    // Closed: √3 only in the limit; an even number of control points is above it (n = 3: 7/4).
    for (const n of [3, 4, 5, 11]) {
      const rows = Array.from({ length: n + 1 }, (_, k) => {
        const rhs = new Array<number>(n + 1).fill(0);
        rhs[k] = 6;
        return denseSolve(denseMatrix(n, 'closed'), rhs);
      });
      const largest = Math.max(...rows.flat().map(Math.abs));
      expect(scaleTop(influenceMatrix(n, 'closed', 'paper', 0).values), `n = ${n}`).toBeCloseTo(
        largest,
        12,
      );
      if ((n + 1) % 2 === 0) expect(largest, `n = ${n}`).toBeGreaterThan(Math.sqrt(3));
    }
    expect(scaleTop(influenceMatrix(3, 'closed', 'paper', 0).values)).toBeCloseTo(7 / 4, 14);
    expect(scaleTop([0, 0])).toBe(TOP_MIN);
  });

  it('ends the bar at the real top with a labelled tick there, not at ±1', () => {
    for (const top of [1.732049, Math.sqrt(3), 2.2679, 5.4291, 1.75]) {
      const ticks = barTicks(top);
      expect(Math.max(...ticks)).toBe(top);
      expect(Math.min(...ticks)).toBe(-top);
      expect(labelled(top, top) && labelled(-top, top)).toBe(true);
      expect(tickText(top, top)).toBe(topText(top) === '√3' ? '1.73' : topText(top));
      expect(tickText(-top, top)).toBe(`\u2212${tickText(top, top)}`);
      expect(signedLogT(top, top)).toBe(1);
      // 1 is labelled only where its words do not run into the top's.
      expect(labelled(1, top)).toBe(Math.log10(top) >= 0.6);
    }
    expect(tickText(-1e-4, 2)).toBe('\u221210⁻⁴');
    expect(labelled(1e-2, 1.73)).toBe(true);
    expect(labelled(1e-4, 1.73)).toBe(false); // the floor: its label would meet 0's
    expect(labelled(1e-3, 1.73)).toBe(false);
  });
});
