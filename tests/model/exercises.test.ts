import { describe, expect, it } from 'vitest';
import { exerciseAnswer } from '../../src/model/exerciseGrade.ts';
import {
  EXERCISE_KINDS,
  EXERCISE_SET_IDS,
  EXERCISE_SETS,
  exerciseSet,
  questionState,
} from '../../src/model/exercises.ts';
import { buildModel, unsolvable } from '../../src/model/model.ts';
import { presetState } from '../../src/model/presets.ts';

describe('the exercise sets (data a teacher could write)', () => {
  it('are plain JSON: a round trip gives the same sets', () => {
    expect(JSON.parse(JSON.stringify(EXERCISE_SETS))).toEqual(EXERCISE_SETS);
  });

  it('have unique ids, and EXERCISE_SET_IDS (the link reader’s list, a module of its own) names exactly them, in order', () => {
    expect(EXERCISE_SET_IDS).toEqual(EXERCISE_SETS.map((s) => s.id));
    expect(new Set(EXERCISE_SET_IDS).size).toBe(EXERCISE_SET_IDS.length);
    expect(EXERCISE_SET_IDS).toEqual(expect.arrayContaining(['basics', 'closed']));
    expect(exerciseSet('basics')?.id).toBe('basics');
    expect(exerciseSet('nope')).toBeNull();
  });

  it('each ask several questions of known kinds, every kind asked somewhere', () => {
    const kinds = new Set<string>();
    for (const set of EXERCISE_SETS) {
      expect(set.questions.length, set.id).toBeGreaterThanOrEqual(3);
      for (const q of set.questions) {
        expect(EXERCISE_KINDS).toContain(q.kind);
        kinds.add(q.kind);
        // A setup names a preset we have, or gives its curve and knots.
        if (q.setup.preset) expect(presetState(q.setup.preset), q.setup.preset).not.toBeNull();
        else {
          expect(q.setup.curve).toMatch(/^(open|closed)$/);
          expect(q.setup.knots!.every((p) => p.length === 2)).toBe(true);
        }
      }
    }
    expect([...kinds].sort()).toEqual([...EXERCISE_KINDS].sort());
  });

  it('basics is on open curves, closed on closed ones; the first is the page’s Fig. 2', () => {
    const curves = (id: string) => exerciseSet(id)!.questions.map((q) => questionState(q)!.curve);
    expect(new Set(curves('basics'))).toEqual(new Set(['open']));
    expect(new Set(curves('closed'))).toEqual(new Set(['closed']));
    expect(questionState(exerciseSet('basics')!.questions[0]!)).toEqual(presetState('fig2'));
  });

  it('set up valid states with a move, each question answerable from its model', () => {
    for (const set of EXERCISE_SETS)
      set.questions.forEach((q, i) => {
        const s = questionState(q);
        const where = `${set.id} #${i + 1}`;
        expect(s, where).not.toBeNull();
        expect(unsolvable(s!), where).toBeNull();
        expect(s!.k, where).not.toBeNull();
        expect(Math.hypot(...s!.d), where).toBeGreaterThan(0);
        expect(exerciseAnswer(q.kind, buildModel(s!), q.limit, q.local), where).not.toBeNull();
      });
  });

  it('a setup overrides its preset’s k and ΔP, and an unknown preset gives no state', () => {
    const s = questionState({ kind: 'distance', setup: { preset: 'fig2', k: 1, d: [0, 12] } })!;
    expect([s.k, s.d]).toEqual([1, [0, 12]]);
    expect(s.knots).toEqual(presetState('fig2')!.knots);
    expect(questionState({ kind: 'where', setup: { preset: 'nope' } })).toBeNull();
    expect(questionState({ kind: 'where', setup: { k: 2 } })).toBeNull();
  });
});
