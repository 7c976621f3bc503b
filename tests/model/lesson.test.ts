import { describe, expect, it } from 'vitest';
import { splitTeachLink } from '../../src/formats/teachLink.ts';
import {
  LESSON_STEPS,
  lessonSequence,
  lessonView,
  parseLessonSteps,
} from '../../src/model/lesson.ts';

const ALL = () => true;
const CHOICES = { steps: 4, sets: ['basics'] };

describe('the lesson (presentation mode’s sequence)', () => {
  it('runs every step in order by default: the move ×1, ×10, ×100, why 1–4, the map, the exercises', () => {
    expect(lessonSequence(null, ALL)).toEqual([...LESSON_STEPS]);
    expect(LESSON_STEPS.map((s) => lessonView(s))).toEqual([
      { panel: 'figure', magnify: 1, why: null },
      { panel: 'figure', magnify: 10, why: null },
      { panel: 'figure', magnify: 100, why: null },
      ...[1, 2, 3, 4].map((why) => ({ panel: 'why', magnify: null, why })),
      { panel: 'influence', magnify: null, why: null },
      { panel: 'exercise', magnify: null, why: null },
    ]);
  });

  it('leaves out the steps whose part the widget does not show', () => {
    const has = (p: string) => p === 'figure';
    expect(lessonSequence(null, has)).toEqual(['move']);
    const withWhy = (p: string) => p === 'figure' || p === 'why' || p === 'magnify';
    expect(lessonSequence(['x10', 'why3', 'influence'], withWhy)).toEqual(['x10', 'why3']);
  });

  it('reads a teacher’s list in the lesson’s order, each step once; says the first unknown name', () => {
    expect(parseLessonSteps('influence, x10,why2,x10')).toEqual({
      steps: ['x10', 'why2', 'influence'],
      error: null,
    });
    expect(parseLessonSteps('x10,nope,also')).toEqual({ steps: [], error: 'nope' });
    expect(parseLessonSteps(' , ')).toEqual({ steps: [], error: '' });
  });

  it('the link carries lesson= and lesson-steps= as given (the lesson checks them)', () => {
    const r = splitTeachLink('#preset=fig2&lesson=4&lesson-steps=x10,why2', CHOICES);
    expect(r.error).toBeNull();
    expect(r.rest).toBe('preset=fig2');
    expect(r.teach.lesson).toBe(4);
    expect(r.teach.lessonSteps).toBe('x10,why2');
    expect(Number.isNaN(splitTeachLink('lesson=two', CHOICES).teach.lesson)).toBe(true);
    expect(splitTeachLink('lesson=1&lesson=2', CHOICES).error).toContain('lesson');
  });
});
