import { en, type Messages } from '../i18n/index.ts';
import type { MagnifyFactor } from '../model/magnify.ts';

/**
 * Where the teaching parts stand: the why panel's step (1…) and the exercise set, if any; `set` a
 * teacher's exercise set (JSON text, or the link's base64url of it) and `src` its URL, read by the
 * exercise part's chunk (src/formats/exerciseSet.ts), not here.
 */
export interface TeachLink {
  step: number | null;
  exercise: string | null;
  set?: string | null;
  src?: string | null;
  /** The toolbar choices whose controls are hidden (`lock=`, a comma list: src/formats/toolbar.ts). */
  lock?: string | null;
  /**
   * Presentation mode's lesson step (0-based, `lesson=`; NaN when not a number, said by the
   * lesson), and the steps it has (`lesson-steps=`).
   */
  lesson?: number | null;
  lessonSteps?: string | null;
  /** The magnifier's factor a lesson step asks for (not a link key: the person's switch is). */
  magnify?: MagnifyFactor | null;
}

/** What the page may name: how many steps the why panel has, and the exercise sets' ids. */
export interface TeachChoices {
  steps: number;
  sets: readonly string[];
}

const TEACH_KEYS = ['step', 'exercise', 'exercise-set', 'lock', 'lesson', 'lesson-steps'];

const clip = (s: string) => (s.length > 30 ? `${s.slice(0, 30)}…` : s);

/**
 * Takes `step=N`, `exercise=ID`, `exercise-set=…`, `lock=…`, `lesson=N` and `lesson-steps=…` out of a link (hash or query, '#'/'?' allowed): the rest goes
 * to parseLink, which refuses keys it does not know. The first bad value is one sentence in
 * `strings`' language (the good keys are still read); the figure's keys are left as they were.
 */
export function splitTeachLink(
  text: string,
  choices: TeachChoices,
  strings: Messages['partParams'] = en.partParams,
): { rest: string; teach: TeachLink; error: string | null } {
  const teach: TeachLink = { step: null, exercise: null };
  const kept: string[] = [];
  let error: string | null = null;
  const seen = new Set<string>();
  for (const part of text.replace(/^[#?]/, '').split('&')) {
    const eq = part.indexOf('=');
    const key = eq < 0 ? part : part.slice(0, eq);
    if (!TEACH_KEYS.includes(key)) {
      if (part !== '') kept.push(part);
      continue;
    }
    let value: string;
    try {
      value = decodeURIComponent(eq < 0 ? '' : part.slice(eq + 1)).trim();
    } catch {
      value = '\u0000'; // undecodable: refused below as a bad value
    }
    // The first problem is said; the other teaching keys are still read.
    let problem: string | null = null;
    if (seen.has(key)) problem = strings.twice(key);
    // Checked where they are used: the set by the exercise part, the lock by the toolbar.
    else if (key === 'lock') teach.lock = value;
    else if (key === 'exercise-set') teach.set = value;
    // Both checked by the lesson, which comes in a chunk of its own with presentation mode.
    else if (key === 'lesson') teach.lesson = /^\d{1,3}$/.test(value) ? Number(value) : Number.NaN;
    else if (key === 'lesson-steps') teach.lessonSteps = value;
    else if (key === 'step') {
      const n = /^\d{1,3}$/.test(value) ? Number(value) : Number.NaN;
      if (n >= 1 && n <= choices.steps) teach.step = n;
      else problem = strings.badStep(clip(value), choices.steps);
    } else if (choices.sets.includes(value)) teach.exercise = value;
    else problem = strings.badExercise(clip(value), choices.sets.join(', '));
    seen.add(key);
    error ??= problem;
  }
  return { rest: kept.join('&'), teach, error };
}

/** The teaching keys to append to a figure's link: '' when none is set, else `&step=…&exercise=…`. */
export function formatTeachLink(teach: TeachLink): string {
  let text = '';
  if (teach.step !== null) text += `&step=${teach.step}`;
  if (teach.exercise !== null) text += `&exercise=${encodeURIComponent(teach.exercise)}`;
  if (teach.set) text += `&exercise-set=${encodeURIComponent(teach.set)}`;
  if (teach.lock) text += `&lock=${encodeURIComponent(teach.lock)}`;
  if (teach.lessonSteps) text += `&lesson-steps=${encodeURIComponent(teach.lessonSteps)}`;
  if (teach.lesson != null && teach.lesson >= 0) text += `&lesson=${teach.lesson}`;
  return text;
}
