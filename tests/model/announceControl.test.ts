import { readFileSync } from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { en, subscript } from '../../src/i18n/en.ts';
import { ja } from '../../src/i18n/ja.ts';
import { describeMove } from '../../src/model/announce.ts';
import { buildModel } from '../../src/model/model.ts';
import { presetState } from '../../src/model/presets.ts';
import type { AppState } from '../../src/model/state.ts';
import { segmentDifferences } from '../../src/spline/index.ts';

const fig2 = (k: number | null, d: [number, number]): AppState => ({
  ...presetState('fig2')!,
  k,
  d,
  mode: 'control',
});

describe('control mode in words', () => {
  it('says how many segments the move of Q_k changed, against the knot move of P_k, with its numbers', () => {
    const text = describeMove(buildModel(fig2(6, [0, 6])));
    // Q_6 is used by segments 4…7; the nearest segments left alone are 3 and 8, the third ones away.
    const D = segmentDifferences(12, 6, 'open');
    const pct = (Math.max(D[3 - 1]!, D[8 - 1]!) * 100).toFixed(1);
    expect(pct).toBe('3.7');
    expect(text).toContain(
      `Moving Q₆ changed 4 of 10 segments; moving knot P₆ as far as it just moved changes all 10, the third one away by ${pct} %.`,
    );
    expect(text).toContain('The knots P₅, P₆, P₇ moved 0.167, 0.667, 0.167 of ΔQ.');
    expect(text).not.toMatch(/end condition/);
  });

  it('near the paper’s end says what the end condition does: Q₀ = Q₁ moves with it, P₁ by 5/6', () => {
    const text = describeMove(buildModel(fig2(1, [2, 0])));
    expect(text).toContain('Moving Q₁ changed 2 of 10 segments');
    // The nearest segment left alone is segment 3, the third after P₁.
    const pct = (segmentDifferences(12, 1, 'open')[3 - 1]! * 100).toFixed(1);
    expect(text).toContain(`the third one away by ${pct} %.`);
    expect(text).toContain('The knots P₁, P₂ moved 0.833, 0.167 of ΔQ.');
    expect(text).toContain('Q₀ = Q₁ (the paper’s end condition)');
    expect(text).toContain('knot P₁ moved 0.833 of ΔQ, not 4/6.');
  });

  it('under the natural and not-a-knot ends says how far Q₀ followed, from the model', () => {
    const natural = describeMove(buildModel({ ...fig2(1, [2, 0]), end: 'natural' }));
    // Q₀ = 2Q₁ − Q₂: Q₀ moves 2ΔQ; P₁ = (Q₀ + 4Q₁ + Q₂)/6 moves (2 + 4)/6 = 1 of ΔQ.
    expect(natural).toContain(
      'Q₀ follows from the natural end condition, so it moved 2.000 × ΔQ; knot P₁ moved 1.000 of ΔQ, not 4/6.',
    );
    expect(natural).not.toContain('paper’s end condition');
    // Not-a-knot: Q₀ = 4Q₁ − 6Q₂ + 4Q₃ − Q₄, so moving Q₂ moves Q₀ by −6 ΔQ.
    const nak = describeMove(buildModel({ ...fig2(2, [2, 0]), end: 'not-a-knot' }));
    expect(nak).toContain('Q₀ follows from the not-a-knot end condition, so it moved −6.000 × ΔQ');
  });

  it('says nothing moved yet, and speaks Japanese', () => {
    expect(describeMove(buildModel(fig2(null, [0, 0])))).toMatch(/drag a control point/);
    expect(describeMove(buildModel(fig2(4, [0, 0])))).toMatch(/Q₄ is selected/);
    const text = describeMove(buildModel(fig2(6, [0, 6])), ja.announce);
    expect(text).toContain('Q₆ を動かすと 10 個のセグメントのうち 4 個が変わりました。');
    expect(text).toContain('10 個すべてが変わり、3 番目に離れたセグメントは 3.7 % 動きます。');
  });

  it('on a closed curve counts the segments around the loop', () => {
    const s = presetState('fig3')!;
    const text = describeMove(buildModel({ ...s, k: 0, d: [1, 1], mode: 'control' }));
    expect(text).toContain('Moving Q₀ changed 4 of 12 segments');
    const D = segmentDifferences(11, 0, 'closed');
    // Q_0 is used by segments 10, 11, 0, 1; segment 2 is the third after P_0, 9 the third before.
    const pct = (Math.max(D[2]!, D[9]!) * 100).toFixed(1);
    expect(text).toContain(`the third one away by ${pct} %.`);
  });
});

describe('describeMove under not-a-knot ends', () => {
  it('stops the step-by-step ratios at a control point that did not move (no Infinity)', () => {
    const text = describeMove(
      buildModel({
        curve: 'open',
        knots: Float64Array.from([0, 0, 10, 0, 20, 5, 30, 0, 40, 0]),
        k: 2,
        d: [0, 8],
        end: 'not-a-knot',
      }),
    );
    expect(text).not.toMatch(/Infinity|NaN/);
  });
});

describe('control mode’s words under every end (issue 25 §16, §18)', () => {
  const at = (end: 'paper' | 'natural' | 'not-a-knot', k: number, lang = en.announce) =>
    describeMove(buildModel({ ...fig2(k, [2, 0]), end }), lang);

  it('writes every number with U+2212, never a hyphen: not-a-knot Q₂ moves P₁ by −0.833 beside Q₀’s −6.000', () => {
    const text = at('not-a-knot', 2);
    expect(text).toContain('The knots P₁, P₂, P₃ moved −0.833, 0.667, 0.167 of ΔQ.');
    expect(text).toContain('so it moved −6.000 × ΔQ');
    for (const end of ['paper', 'natural', 'not-a-knot'] as const)
      for (let k = 1; k <= 11; k++) {
        expect(at(end, k), `${end} Q${k}`).not.toMatch(/-\d/);
        expect(at(end, k, ja.announce), `${end} Q${k}`).not.toMatch(/-\d/);
      }
  });

  it('says what Q₀ did and how many segments changed, as docs/page.md’s table has it', () => {
    // The oracle: the end rows (Q₀ = Q₁; 2Q₁ − Q₂; 4Q₁ − 6Q₂ + 4Q₃ − Q₄) and the segments i = 1 … 10
    // that hold a control point that moved (segment i uses Q_{i−1} … Q_{i+2}).
    const rows: Record<string, number[]> = {
      paper: [1],
      natural: [2, -1],
      'not-a-knot': [4, -6, 4, -1],
    };
    const readme = readFileSync(path.resolve(import.meta.dirname, '../../docs/page.md'), 'utf8');
    for (const end of ['paper', 'natural', 'not-a-knot'] as const)
      for (let k = 1; k <= 6; k++) {
        const q0 = rows[end][k - 1] ?? 0;
        const moved = new Set([k, ...(q0 !== 0 ? [0] : [])]);
        let changed = 0;
        for (let i = 1; i <= 10; i++)
          if ([i - 1, i, i + 1, i + 2].some((j) => moved.has(j))) changed++;
        const text = at(end, k);
        expect(text, `${end} Q${k}`).toContain(
          `Moving Q${subscript(k)} changed ${changed} of 10 segments`,
        );
        if (end !== 'paper' && q0 !== 0)
          expect(text, `${end} Q${k}`).toContain(
            `so it moved ${q0.toFixed(3).replace('-', '\u2212')} × ΔQ`,
          );
        if (q0 === 0) expect(text, `${end} Q${k}`).not.toMatch(/Q₀/);
      }
    // Not-a-knot: Q₄ changes five, "exactly four" from Q₅ on.
    expect(at('not-a-knot', 4)).toContain('Moving Q₄ changed 5 of 10 segments');
    expect(at('not-a-knot', 5)).toContain('Moving Q₅ changed 4 of 10 segments');
    expect(readme).toContain('Q₄: 1–5 (five); four from Q₅ on');
    expect(readme).toContain('4, −6, 4, −1 for Q₁…Q₄');
    expect(readme).toContain('2 for Q₁, −1 for Q₂');
  });

  it('the sentence docs/page.md and the code’s comment quote is what Fig. 2 says', () => {
    const text = describeMove(buildModel(fig2(4, [0, 6])));
    const quote =
      'Moving Q₄ changed 4 of 10 segments; moving knot P₄ as far as it just moved changes all 10, the third one away by 3.9 %.';
    expect(text).toContain(quote);
    const readme = readFileSync(path.resolve(import.meta.dirname, '../../docs/page.md'), 'utf8');
    expect(readme.replace(/\s+/g, ' ')).toContain(quote);
    const source = readFileSync(
      path.resolve(import.meta.dirname, '../../src/model/announceControl.ts'),
      'utf8',
    );
    expect(source.replace(/\s*\*\s*/g, ' ')).toContain(quote);
  });

  it('spaces Japanese around numbers and Latin words: 「動かすと 10 個」「は not-a-knot の」', () => {
    const text = at('not-a-knot', 2, ja.announce);
    expect(text).toContain('同じだけ動かすと 10 個すべて');
    expect(text).toContain('Q₀ は not-a-knot の端点条件から');
    expect(text).not.toMatch(/[ぁ-んァ-ヶ一-龯]not-a-knot|not-a-knot[ぁ-んァ-ヶ一-龯]/);
    expect(text).not.toMatch(/[ぁ-んァ-ヶ一-龯]\d/);
    expect(at('natural', 1, ja.announce)).toContain('Q₀ は自然端（natural）の端点条件から');
  });
});
