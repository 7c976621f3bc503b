import { interpolateCividis } from 'd3-scale-chromatic';
import { expect, it } from 'vitest';
import { classOf } from '../../src/view/encoding.ts';
import { cividis, influenceColour, influenceT } from '../../src/view/influence.ts';

it('inlined cividis equals d3-scale-chromatic’s interpolateCividis everywhere', () => {
  for (let j = -5; j <= 1005; j++) expect(cividis(j / 1000)).toBe(interpolateCividis(j / 1000));
});

it('maps influence on a log scale from 1e-4 (pale) to 1 (dark), sign ignored', () => {
  expect(influenceT(1e-5)).toBe(0);
  expect(influenceT(1e-2)).toBeCloseTo(0.5, 12);
  expect(influenceT(-1)).toBe(1);
  expect(influenceT(Number.NaN)).toBe(0);
  // The figure's one encoding (encoding.ts): the colour of the value's class.
  expect(influenceColour(1)).toBe(classOf(1).colour);
  expect(influenceColour(0.05)).toBe(classOf(0.05).colour);
});
