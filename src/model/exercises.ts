/** The built-in exercise sets' ids (the link's exercise=ID). */
export const EXERCISE_SET_IDS: readonly string[] = ['basics'];
