import type { MagnifyFactor } from './magnify.ts';

/**
 * The steps of presentation mode's lesson (issue 22 §3), in their order: the paper's move at ×1,
 * ×10 and ×100, the four steps of the derivation, the influence map, the exercises. A teacher may
 * keep some (`lesson-steps=`), in this order.
 */
export const LESSON_STEPS = [
  'move',
  'x10',
  'x100',
  'why1',
  'why2',
  'why3',
  'why4',
  'influence',
  'exercise',
] as const;

/** One step's name. */
export type LessonStep = (typeof LESSON_STEPS)[number];

/** What a step shows: the magnifier's factor, the why step, or a part scrolled into view. */
export interface LessonView {
  /** The panel the step is about (the figure for the move's three steps). */
  panel: 'figure' | 'why' | 'influence' | 'exercise';
  magnify: MagnifyFactor | null;
  why: number | null;
}

/** What step `s` shows. */
export function lessonView(s: LessonStep): LessonView {
  if (s === 'move' || s === 'x10' || s === 'x100')
    return { panel: 'figure', magnify: s === 'move' ? 1 : s === 'x10' ? 10 : 100, why: null };
  if (s.startsWith('why')) return { panel: 'why', magnify: null, why: Number(s.slice(3)) };
  return { panel: s as 'influence' | 'exercise', magnify: null, why: null };
}

/**
 * Reads a `lesson-steps` list (names separated by commas, in any order, each once): the steps
 * in the lesson's order, or the first name it does not know (`error`).
 */
export function parseLessonSteps(text: string): { steps: LessonStep[]; error: string | null } {
  const names = text
    .split(',')
    .map((s) => s.trim())
    .filter((s) => s !== '');
  const unknown = names.find((s) => !(LESSON_STEPS as readonly string[]).includes(s));
  if (unknown !== undefined) return { steps: [], error: unknown };
  if (names.length === 0) return { steps: [], error: '' };
  return { steps: LESSON_STEPS.filter((s) => names.includes(s)), error: null };
}

/**
 * The lesson a widget runs: the steps asked for (all by default) whose panel it shows (the
 * figure's steps need the magnifier).
 */
export function lessonSequence(
  asked: readonly LessonStep[] | null,
  has: (panel: LessonView['panel'] | 'magnify') => boolean,
): LessonStep[] {
  return (asked ?? LESSON_STEPS).filter((s) => {
    const v = lessonView(s);
    return v.panel === 'figure' ? has('figure') && (s === 'move' || has('magnify')) : has(v.panel);
  });
}
