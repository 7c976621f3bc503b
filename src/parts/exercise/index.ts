import type { TeachMessages } from '../../i18n/index.ts';
import { adoptPartStyles } from '../../view/styles/index.ts';
import teach from '../../view/styles/teach.css?inline';
import type { PartFactory } from '../part.ts';
import css from './exercise.css?inline';
import { createExercisePart } from './part.ts';

/**
 * Predict, then reveal, with its stylesheet — adopted after every other part's, since while a
 * question is open it hides their marks.
 */
export const make =
  (T: TeachMessages): PartFactory =>
  (host, slots) => {
    adoptPartStyles(slots.get('exercise')!, teach, 0);
    adoptPartStyles(slots.get('exercise')!, css, 9);
    return createExercisePart(host, slots, T.exercise);
  };
