import { expect, type FrameLocator, type Locator, type Page, test } from '@playwright/test';
import { PREVIEW_PORT } from '../playwright.config.ts';
import { encodeSetLink } from '../src/formats/exerciseSet.ts';
import type { ExerciseSetFile } from '../src/model/exercises.ts';
import { hostPage } from './helpers.ts';

// Issue 26 §4: a teacher's exercise set (JSON) of three questions of three kinds on a figure of
// their own runs in the element (exercise-set, exercise-src), in embed.html and on the page (the
// link's exercise-set=); a bad one is one sentence in the section, the figure still drawn.

const BASE = `http://127.0.0.1:${PREVIEW_PORT}`;
const knots: [number, number][] = [
  [10, 40],
  [20, 62],
  [32, 48],
  [44, 70],
  [56, 44],
  [68, 66],
  [80, 42],
  [92, 58],
  [104, 45],
];
const SET: ExerciseSetFile = {
  format: 'knotshift-exercises',
  version: 1,
  id: 'lesson-3',
  title: 'Nine knots of my own',
  questions: [
    { kind: 'where', figure: { curve: 'open', knots }, k: 4, d: [0, 12], words: 'Knot 4 goes up.' },
    { kind: 'sign', figure: { curve: 'open', knots, end: 'natural' }, k: 6, d: [-6, 6] },
    { kind: 'segment', figure: { curve: 'open', knots }, k: 2, d: [8, 0] },
  ],
};
const attr = (text: string) => text.replace(/&/g, '&amp;').replace(/'/g, '&#39;');

const host = (page: Page, path: string, body: string) =>
  hostPage(
    page,
    `${BASE}${path}`,
    `${body}
<script>
  window.events = [];
  addEventListener('knotshift-exercise', (e) => events.push(e.detail));
  addEventListener('message', (e) => e.data?.type === 'knotshift:exercise' && events.push(e.data));
</script>`,
  );

type Scope = Page | FrameLocator | Locator;
const events = (page: Page) =>
  page.evaluate(() => (window as unknown as { events: Record<string, unknown>[] }).events);

/** Answers the three questions (the ring moved by keys, +, segment 4) and checks the end. */
async function runTeacherSet(scope: Scope, page: Page | null) {
  const ex = scope.getByTestId('exercise');
  await expect(ex).toContainText('Nine knots of my own: question 1 of 3');
  await expect(scope.getByTestId('exercise-words')).toHaveText('Knot 4 goes up.');
  // The teacher's own figure: nine knots, P₁ at (10, 40), knot 4 moved.
  await expect(scope.getByTestId('knot-9')).toHaveAttribute('data-x', '104');
  await expect(scope.getByTestId('knot-1')).toHaveAttribute('data-y', '40');
  await scope.getByTestId('exercise-focus-guess').click();
  for (let i = 0; i < 3; i++) await scope.getByTestId('exercise-answer').press('ArrowUp');
  await scope.getByTestId('exercise-reveal').click();
  await expect(scope.getByTestId('exercise-true')).toBeVisible();
  await scope.getByTestId('exercise-next').click();
  await expect(ex).toContainText('question 2 of 3');
  await expect(ex).toContainText('natural ends');
  await scope.getByTestId('exercise-sign-plus').click();
  await scope.getByTestId('exercise-reveal').click();
  await scope.getByTestId('exercise-next').click();
  await expect(ex).toContainText('question 3 of 3');
  await scope.getByTestId('exercise-answer').fill('4');
  await scope.getByTestId('exercise-reveal').click();
  await expect(scope.getByTestId('exercise-verdict')).toBeVisible();
  await scope.getByTestId('exercise-next').click();
  await expect(scope.getByTestId('exercise-again')).toBeVisible();
  await expect(scope.getByTestId('exercise-score')).toHaveAttribute('data-total', '3');
  if (page) {
    await expect.poll(async () => (await events(page)).length).toBe(4);
    const all = await events(page);
    expect(all.map((e) => [e.set, e.question, e.of, e.kind, e.done])).toEqual([
      ['lesson-3', 1, 3, 'where', false],
      ['lesson-3', 2, 3, 'sign', false],
      ['lesson-3', 3, 3, 'segment', false],
      ['lesson-3', 3, 3, null, true],
    ]);
    const correct = await scope.getByTestId('exercise-score').getAttribute('data-correct');
    expect(all[3]!.score).toEqual({ correct: Number(correct), total: 3 });
  }
}

test('the element runs a teacher’s set given as exercise-set (JSON) and as exercise-src (same origin)', async ({
  page,
}) => {
  test.setTimeout(60_000);
  await host(
    page,
    '/teacher-set.html',
    `<knot-shift-demo panels="figure,exercise" exercise-set='${attr(JSON.stringify(SET))}'></knot-shift-demo>`,
  );
  await page.goto(`${BASE}/teacher-set.html`);
  await runTeacherSet(page.locator('knot-shift-demo'), page);

  await page.route(`${BASE}/sets/lesson-3.json`, (route) =>
    route.fulfill({ status: 200, contentType: 'application/json', body: JSON.stringify(SET) }),
  );
  await host(
    page,
    '/teacher-src.html',
    '<knot-shift-demo panels="figure,exercise" exercise-src="sets/lesson-3.json"></knot-shift-demo>',
  );
  await page.goto(`${BASE}/teacher-src.html`);
  await runTeacherSet(page.locator('knot-shift-demo'), page);
});

test('embed.html and the page run the set from the link (exercise-set=, base64url of the JSON)', async ({
  page,
}) => {
  test.setTimeout(60_000);
  const link = encodeSetLink(SET);
  await host(
    page,
    '/teacher-frame.html',
    `<iframe id="f" sandbox="allow-scripts" style="width: 900px; height: 1000px"
  src="/embed.html?panels=figure,exercise&exercise-set=${link}"></iframe>`,
  );
  await page.goto(`${BASE}/teacher-frame.html`);
  await runTeacherSet(page.frameLocator('#f'), page);

  await page.goto(`${BASE}/index.html#exercise-set=${link}`);
  await runTeacherSet(page, null);
  // The page keeps the set in its address (a reload or a copied link runs it again).
  expect(page.url()).toContain(`exercise-set=${link}`);
});

test('a bad set is one sentence naming the question and the field, and the figure is still drawn', async ({
  page,
}) => {
  const bad = { ...SET, questions: [{ ...SET.questions[0]!, k: 14 }] };
  const cases: [string, string][] = [
    [
      `exercise-set='${attr(JSON.stringify(bad))}'`,
      'question 1: k must be a knot of the curve, 1…9 (got 14).',
    ],
    [
      `exercise-set='${attr(JSON.stringify({ ...SET, questions: [{ ...SET.questions[1]!, kind: 'colour' }] }))}'`,
      'question 1: kind must be one of where, sign, segment, distance, degree, spacing (got "colour").',
    ],
    [
      `exercise-set='{"version": 1, "title": "x", "questions": [}'`,
      'The exercise set is not JSON: check its brackets, commas and quotes.',
    ],
    [
      'exercise-src="https://example.com/set.json"',
      'The exercise set must come from this page’s own site; https://example.com/set.json is on another.',
    ],
    [
      'exercise-src="sets/missing.json"',
      'The exercise set sets/missing.json could not be fetched (HTTP 404).',
    ],
  ];
  // (vite preview answers a missing file with index.html; a course site's server says 404.)
  await page.route(`${BASE}/sets/missing.json`, (route) =>
    route.fulfill({ status: 404, body: '' }),
  );
  for (const [i, [attribute, sentence]] of cases.entries()) {
    await host(
      page,
      `/bad-set-${i}.html`,
      `<knot-shift-demo panels="figure,exercise" ${attribute}></knot-shift-demo>`,
    );
    await page.goto(`${BASE}/bad-set-${i}.html`);
    await expect(page.getByTestId('exercise-alert')).toHaveText(sentence);
    await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
    await expect(page.getByTestId('knot-6')).toBeVisible();
    await expect(page.getByTestId('exercise-start')).toBeVisible();
  }
  // 10 MB of text through the attribute: refused by its length, at once.
  await host(
    page,
    '/bad-set-big.html',
    '<knot-shift-demo panels="figure,exercise"></knot-shift-demo>',
  );
  await page.goto(`${BASE}/bad-set-big.html`);
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await page.evaluate(() =>
    document
      .querySelector('knot-shift-demo')!
      .setAttribute('exercise-set', ' '.repeat(10 * 1024 * 1024)),
  );
  await expect(page.getByTestId('exercise-alert')).toHaveText(
    'The exercise set is 10,485,760 characters long; the most read is 1,000,000.',
  );
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
});
