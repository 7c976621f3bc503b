import { expect, type FrameLocator, type Locator, type Page } from '@playwright/test';

// Answering the exercise part's questions as a student does, for the tests that follow its
// results out of the widget (the event, the SCORM package).

/** Where the widget is: the page, an element, or a frame (nested frames too). */
export type Scope = Page | FrameLocator | Locator;
const hook = (scope: Scope, id: string): Locator => scope.getByTestId(id);
const xy = async (loc: Locator): Promise<[number, number]> => [
  Number(await loc.getAttribute('data-x')),
  Number(await loc.getAttribute('data-y')),
];

/**
 * Answers the open question the way a student would (the ring moved by keys, +, a number), reveals
 * it, and returns what the part shows: the kind, the answer given, the verdict, the score, the
 * true point (where) and the error (the others).
 */
export async function answerOne(scope: Scope, n: number) {
  await expect(hook(scope, 'exercise-reveal')).toBeEnabled();
  let kind: string;
  let answer: [number, number] | number;
  if (await hook(scope, 'exercise-focus-guess').count()) {
    kind = 'where';
    await hook(scope, 'exercise-focus-guess').click();
    for (let i = 0; i < n + 2; i++) await hook(scope, 'exercise-answer').press('ArrowRight');
    answer = await xy(hook(scope, 'exercise-answer'));
    await hook(scope, 'exercise-reveal').click();
  } else if (await hook(scope, 'exercise-sign-plus').count()) {
    kind = 'sign';
    answer = 1;
    await hook(scope, 'exercise-sign-plus').click();
    await hook(scope, 'exercise-reveal').click();
  } else {
    const input = hook(scope, 'exercise-answer');
    kind = (await input.getAttribute('inputmode')) === 'numeric' ? 'segment' : 'distance';
    answer = kind === 'segment' ? 3 : 0.5;
    await input.fill(String(answer));
    await hook(scope, 'exercise-reveal').click();
  }
  await expect(hook(scope, 'exercise-verdict')).toBeVisible();
  const correct = (await hook(scope, 'exercise-verdict').getAttribute('data-correct')) === 'true';
  const score = {
    correct: Number(await hook(scope, 'exercise-score').getAttribute('data-correct')),
    total: Number(await hook(scope, 'exercise-score').getAttribute('data-total')),
  };
  const error = Number(await hook(scope, 'exercise-error').getAttribute('data-error'));
  const truth = kind === 'where' ? await xy(hook(scope, 'exercise-true')) : null;
  return { kind, answer, correct, score, error, truth };
}
