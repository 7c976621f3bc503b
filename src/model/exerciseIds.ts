/**
 * The built-in exercise sets' ids (the link's and the element's `exercise=ID`), apart from the
 * sets themselves (exercises.ts), so what validates the key does not carry every question: the
 * element's core checks the attribute, the exercise part's chunk brings the questions.
 * tests/model/exercises.test.ts checks this list against the sets.
 */
export const EXERCISE_SET_IDS: readonly string[] = ['basics', 'closed', 'beyond'];
