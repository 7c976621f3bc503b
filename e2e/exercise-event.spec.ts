import { expect, type FrameLocator, type Locator, type Page, test } from '@playwright/test';
import { PREVIEW_PORT } from '../playwright.config.ts';

// Issue 26 §1: the element fires `knotshift-exercise` on every reveal and at the end of a set, and
// embed.html posts it to its parent as `knotshift:exercise`. The oracle is the exercise part
// itself: the guess ring's and the true point's data-x/y, the verdict, the score, the error.

const BASE = `http://127.0.0.1:${PREVIEW_PORT}`;

interface Detail {
  set: string;
  question: number;
  of: number;
  kind: string | null;
  answer: [number, number] | number | null;
  truth: [number, number] | number | null;
  correct: boolean | null;
  score: { correct: number; total: number };
  done: boolean;
  type?: string;
}

/** Serves a page of the built site's origin at `path` (a course page as a teacher writes it). */
async function host(page: Page, path: string, body: string): Promise<void> {
  await page.route(`${BASE}${path}`, (route) =>
    route.fulfill({
      status: 200,
      contentType: 'text/html; charset=utf-8',
      body: `<!doctype html><html lang="en"><head><meta charset="utf-8" /><title>host</title>
<script type="module" src="/knotshift-embed.js"></script></head><body>${body}</body></html>`,
    }),
  );
}

type Scope = Page | FrameLocator;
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
async function answerOne(scope: Scope, n: number) {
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

/** Runs the `closed` set (4 questions) to its end, checking each event against the part. */
async function runSet(scope: Scope, events: () => Promise<Detail[]>, type?: string) {
  const of = 4;
  for (let q = 1; q <= of; q++) {
    const shown = await answerOne(scope, q);
    await expect.poll(async () => (await events()).length).toBe(q);
    const d = (await events())[q - 1]!;
    expect(d).toMatchObject({
      set: 'closed',
      question: q,
      of,
      kind: shown.kind,
      answer: shown.answer,
      correct: shown.correct,
      score: shown.score,
      done: false,
      ...(type ? { type } : {}),
    });
    if (shown.kind === 'where') expect(d.truth).toEqual(shown.truth);
    else if (shown.kind === 'sign') expect(d.truth === d.answer).toBe(shown.correct);
    else expect(Math.abs((d.truth as number) - (d.answer as number))).toBeCloseTo(shown.error, 12);
    if (shown.kind === 'where') {
      const [tx, ty] = d.truth as [number, number];
      const [ax, ay] = d.answer as [number, number];
      expect(Math.hypot(tx - ax, ty - ay)).toBeCloseTo(shown.error, 9);
    }
    await hook(scope, 'exercise-next').click();
  }
  await expect(hook(scope, 'exercise-again')).toBeVisible();
  await expect.poll(async () => (await events()).length).toBe(of + 1);
  const all = await events();
  const last = all[of]!;
  const final = all[of - 1]!.score;
  expect(last).toMatchObject({
    set: 'closed',
    question: of,
    of,
    kind: null,
    answer: null,
    truth: null,
    correct: null,
    score: final,
    done: true,
  });
  expect(final.total).toBe(of);
  await expect(hook(scope, 'exercise-score')).toHaveAttribute(
    'data-correct',
    String(final.correct),
  );
}

test('the element fires knotshift-exercise (bubbling, composed) on each reveal and at the end, with the part’s own numbers', async ({
  page,
}) => {
  test.setTimeout(60_000);
  await host(
    page,
    '/exercise-host.html',
    `<div id="wrap"><knot-shift-demo panels="figure,exercise" exercise="closed"></knot-shift-demo></div>
<script>
  window.events = [];
  // On an ancestor outside the shadow root: the event bubbles and is composed.
  document.getElementById('wrap').addEventListener('knotshift-exercise', (e) => {
    window.events.push({ ...e.detail, composed: e.composed, bubbles: e.bubbles });
  });
</script>`,
  );
  await page.goto(`${BASE}/exercise-host.html`);
  const events = () => page.evaluate(() => (window as unknown as { events: Detail[] }).events);
  const el = page.locator('knot-shift-demo');
  await expect(el.getByTestId('exercise-reveal')).toBeVisible();
  await runSet(page, events);
  for (const e of await events()) expect(e).toMatchObject({ composed: true, bubbles: true });
});

test('embed.html posts knotshift:exercise to its parent with the same values', async ({ page }) => {
  test.setTimeout(60_000);
  await host(
    page,
    '/exercise-frame-host.html',
    `<iframe id="f" sandbox="allow-scripts" style="width: 900px; height: 900px"
  src="/embed.html?panels=figure,exercise&exercise=closed"></iframe>
<script>
  window.events = [];
  window.addEventListener('message', (e) => {
    if (e.data && e.data.type === 'knotshift:exercise') window.events.push(e.data);
  });
</script>`,
  );
  await page.goto(`${BASE}/exercise-frame-host.html`);
  const frame = page.frameLocator('#f');
  await expect(frame.getByTestId('exercise-reveal')).toBeVisible();
  const events = () => page.evaluate(() => (window as unknown as { events: Detail[] }).events);
  await runSet(frame, events, 'knotshift:exercise');
});
