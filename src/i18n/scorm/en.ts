// The SCORM package's launch page (scripts/scorm.ts): its title and what it says about the score.
// Not in any bundle: the package builder writes the chosen language into the page.

/** The launch page's strings, in English. */
export const enScorm = {
  title: (set: string) => `knotshift exercises: ${set}`,
  recorded: 'Your score is recorded in your course after each question.',
  notRecorded:
    'No learning management system was found: the exercises work, but your score is not being recorded.',
  noConnection:
    'The learning management system did not start this session: your score is not being recorded.',
};

/** The shape of the launch page's strings in every language. */
export type ScormMessages = typeof enScorm;
