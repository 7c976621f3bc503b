import { expect, type Locator, type Page, test } from '@playwright/test';
import { PREVIEW_PORT } from '../playwright.config.ts';
import { answerOne, type Scope } from './exerciseRun.ts';
import { hostPage } from './helpers.ts';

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
const host = (page: Page, path: string, body: string) => hostPage(page, `${BASE}${path}`, body);

const hook = (scope: Scope, id: string): Locator => scope.getByTestId(id);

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
