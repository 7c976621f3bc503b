import type { Spacing } from '../../spline/spacing.ts';
import { SPACING_NAMES } from '../en.ts';

// Issue 27: the paper's findings restated at the curve's own degree and spacing
// (model/degreeFindings.ts), with the degree's own long-curve value and ratio. A catalogue of
// its own, in the findings' restatement chunk (parts/findings/restate.ts): an element that stays
// at the paper's uniform cubic never fetches these words. Same rules as ../en.ts.

/** The restated findings' sentences, in English. */
export const enDegreeFindings = {
  centre: {
    about:
      'Q_{{k}} moves the same way as P_{{k}}, m_{{k}} = {mk} times as far — about {limit}, the long uniform curve’s value at degree {degree} (within 2%; the paper’s cubic has √3 = 1.732).',
    off: 'Q_{{k}} moves m_{{k}} = {mk} times as far as P_{{k}}; a long uniform curve of degree {degree} gives {limit}, {off}% away from this (an end, a short curve or uneven spacing moves it).',
    resolved:
      'These are the linear response at the parameters before the move; the move also recomputes the parameters, and the re-solved curve’s Q_{{k}} moved {resolved} times as far, {departs}% from it.',
  },
  ratio: {
    both: 'Each step away flips the sign and shrinks the change: going right the ratios are {right}, going left {left}.',
    right:
      'Each step away flips the sign and shrinks the change: going right the ratios are {right} (k is at the left end).',
    left: 'Each step away flips the sign and shrinks the change: going left the ratios are {left} (k is at the right end).',
    about:
      'Each is about λ = {expected}, the ratio of degree {degree} (within 2%), not the cubic’s −(2 − √3) = −0.2679.',
    aboutTwo:
      'Each is about a long uniform curve’s ratio at the same step, {long} (within 2%): at degree {degree} a second root, {second}, still adds near k, and the ratios tend to λ = {expected}, not the cubic’s −(2 − √3) = −0.2679.',
    notAbout:
      'A long uniform curve of degree {degree} has the ratios {long} at these steps, tending to λ = {expected}; near an end or on a short curve these are more than 2% from them.',
    spacing: (spacing: Spacing): string =>
      `With ${SPACING_NAMES[spacing]} spacing the ratio is not one number: these run from {lo} to {hi}, where uniform spacing at degree {degree} gives λ = {expected} at every step.`,
    none: 'The curve is too short for a step away from k.',
  },
  reach: {
    here: 'Every control point more than {reach} steps from Q_{{k}} moves less than 1% as far as P_{{k}}; on a long uniform curve that is {longReach} steps at degree {degree} and {cubicReach} for the paper’s cubic.',
    all: 'On so short a curve every control point moves at least 1% as far as P_{{k}}; on a long uniform curve the change passes 1% for {longReach} steps at degree {degree} and {cubicReach} for the paper’s cubic.',
    less: 'So degree {degree} is less local than the cubic: |λ| grows with the degree, λ = {l2}, {l3}, {l4}, {l5} for degrees 2 to 5.',
    more: 'So degree {degree} is more local than the cubic: |λ| grows with the degree, λ = {l2}, {l3}, {l4}, {l5} for degrees 2 to 5.',
    cubic:
      'The degree is the paper’s: the difference from its findings is the spacing. For degrees 2 to 5 λ = {l2}, {l3}, {l4}, {l5}: higher degree is less local.',
  },
};

/** The shape of the restated findings' strings in every language. */
export type DegreeFindingMessages = typeof enDegreeFindings;
