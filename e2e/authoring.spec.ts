import { readFileSync } from 'node:fs';
import AxeBuilder from '@axe-core/playwright';
import { type Browser, expect, type Page, test } from '@playwright/test';
import { strFromU8, unzipSync } from 'fflate';
import { PREVIEW_PORT } from '../playwright.config.ts';
import { answerOne, type Scope } from './exerciseRun.ts';
import { hostPage, mouseDrag } from './helpers.ts';
import { cmi, lms } from './scormHost.ts';

// Issue 26 §5: the share dialog's authoring view on the built site. A teacher makes questions of
// three kinds from the figure (moving a knot between them), is refused the same move twice,
// removes and reorders, previews the set as a student, copies the element snippet into a fresh
// page and answers the set there, downloads the JSON file (loaded by exercise-src) and the SCORM
// package (run under scorm-again, the score landing in the LMS).

const BASE = `http://127.0.0.1:${PREVIEW_PORT}`;
const TITLE = 'Fig. 2, my way';

/** Opens the share dialog and the authoring view in it (loaded the first time it is asked for). */
async function openAuthoring(page: Page) {
  await page.getByTestId('share').click();
  const open = page.getByTestId('author-open');
  if (await open.isVisible()) await open.click();
  await expect(page.getByTestId('author')).toBeVisible();
}

/** Adds a question of `kind` on the move shown; expects the status to say `said`. */
async function add(page: Page, kind: string, said: string | RegExp) {
  await page.getByTestId('author-kind').selectOption(kind);
  await page.getByTestId('author-add').click();
  await expect(page.getByTestId('author-status')).toHaveText(said);
}

/** Closes the dialog, drags knot k on the figure, opens the authoring view again. */
async function moveThenReopen(page: Page, k: number, dx: number, dy: number) {
  await page.getByTestId('share-close').click();
  await mouseDrag(page, k, dx, dy, 8);
  await expect(page.getByTestId('ghost')).toBeVisible();
  await openAuthoring(page);
  await expect(page.getByTestId('author-current')).toContainText(`moved by`);
}

/** Answers every question of a set of `of` in `scope` and returns the part's final score. */
async function answerAll(scope: Scope, of: number) {
  for (let q = 1; q <= of; q++) {
    await answerOne(scope, q);
    await scope.getByTestId('exercise-next').click();
  }
  await expect(scope.getByTestId('exercise-again')).toBeVisible();
  const score = scope.getByTestId('exercise-score');
  return {
    correct: Number(await score.getAttribute('data-correct')),
    total: Number(await score.getAttribute('data-total')),
  };
}

/** A fresh page of its own on the built site's origin whose body is the pasted `html`. */
async function pasted(browser: Browser, html: string, name: string) {
  const page = await (await browser.newContext()).newPage();
  await page.route(`${BASE}/${name}`, (route) =>
    route.fulfill({
      contentType: 'text/html; charset=utf-8',
      body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>course</title></head><body>${html}</body></html>`,
    }),
  );
  await page.goto(`${BASE}/${name}`);
  return page;
}

test('make → copy → paste → answer: a set of three kinds from the figure, its snippet, JSON file and SCORM package', async ({
  page,
  browser,
  context,
}) => {
  test.setTimeout(180_000);
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: BASE });
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.goto(`${BASE}/#preset=fig2`);
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);

  // Fig. 2's own move (knot 6 by (0, 14)): a where question, with the teacher's words.
  await openAuthoring(page);
  await expect(page.getByTestId('author-current')).toHaveText(
    'Now on the figure: an open curve of 11 knots, knot P₆ moved by (0, 14).',
  );
  await expect(page.getByTestId('author-link')).toHaveValue('Add a question first.');
  await expect(page.getByTestId('author-copy-element')).toBeDisabled();
  await page.getByTestId('author-title').fill(TITLE);
  await page.getByTestId('author-words').fill('Watch the neighbour.');
  await add(page, 'where', 'Question 1 added.');
  // The same move again is refused with its reason, and the set keeps its one question.
  await add(
    page,
    'sign',
    'Not added: question 1 asks about this same move, so its reveal would answer question 2. Close this dialog, move a knot somewhere else, and add it then.',
  );
  await expect(page.getByTestId('author-list').locator('li')).toHaveCount(1);

  // Knot 3 moved: a sign question. Knot 9: a distance question. Knot 2: a segment question.
  await moveThenReopen(page, 3, 0, -40);
  await expect(page.getByTestId('author-list').locator('li')).toHaveCount(1);
  await page.getByTestId('author-words').fill('');
  await add(page, 'sign', 'Question 2 added.');
  await moveThenReopen(page, 9, 30, 20);
  // By keyboard: the kind, then Tab past the words to Add, and Enter.
  await page.getByTestId('author-kind').selectOption('distance');
  await page.getByTestId('author-words').focus();
  await page.keyboard.press('Tab');
  await expect(page.getByTestId('author-add')).toBeFocused();
  await page.keyboard.press('Enter');
  await expect(page.getByTestId('author-status')).toHaveText('Question 3 added.');
  // A move whose kind has no answer is refused with the reader's sentence naming the question.
  await moveThenReopen(page, 11, 0, 30);
  await add(page, 'sign', /^Not added: question 4: a sign question needs Q_\{k\+2\} on the curve/);
  await moveThenReopen(page, 2, -20, 30);
  await add(page, 'segment', 'Question 4 added.');
  const items = page.getByTestId('author-list').locator('li');
  await expect(items).toHaveCount(4);

  // Remove the distance question, then (by keyboard) move the segment question up: where, segment, sign.
  await page.getByTestId('author-remove-3').click();
  await expect(page.getByTestId('author-status')).toHaveText('Question 3 removed.');
  await page.getByTestId('author-up-3').focus();
  await page.keyboard.press('Enter');
  await expect(page.getByTestId('author-status')).toHaveText('Question 3 is now question 2.');
  await expect(page.getByTestId('author-up-2')).toBeFocused();
  await expect(items).toHaveCount(3);
  await expect(items.nth(0)).toContainText('Where Qₖ₊₁ goes: open curve of 11 knots, P₆');
  await expect(items.nth(1)).toContainText('First segment below 4 %: open curve of 11 knots, P₂');
  await expect(items.nth(2)).toContainText('Sign of mₖ₊₂: open curve of 11 knots, P₃');

  // No serious accessibility problem in the dialog with the view open (WCAG A and AA).
  const axe = await new AxeBuilder({ page })
    .withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa'])
    .exclude('iframe')
    .analyze();
  expect(axe.violations.map((v) => `${v.id}: ${v.nodes.length}`)).toEqual([]);

  // Preview as a student: the real exercise part in embed.html, answering question 1.
  await page.getByTestId('author-preview-open').click();
  const preview = page.frameLocator('[data-testid="author-preview"]');
  await expect(preview.getByTestId('exercise')).toContainText(`${TITLE}: question 1 of 3`);
  await expect(preview.getByTestId('exercise-words')).toHaveText('Watch the neighbour.');
  const first = await answerOne(preview, 1);
  expect(first.kind).toBe('where');
  // The preview is the iframe snippet's own page.
  const src = (await page.getByTestId('author-preview').getAttribute('src'))!;
  expect(await page.getByTestId('author-iframe').inputValue()).toContain(
    `src="${src.replace(/&/g, '&amp;')}"`,
  );
  // The link opens the teaching page running the set.
  const linked = await (await browser.newContext()).newPage();
  await linked.goto(await page.getByTestId('author-link').inputValue());
  await expect(linked.getByTestId('exercise')).toContainText(`${TITLE}: question 1 of 3`);
  await linked.context().close();
  // What a teacher sees (looked at by a person, not compared): the list, and the preview answered.
  await page.getByTestId('author-list').scrollIntoViewIfNeeded();
  await page.screenshot({ path: test.info().outputPath('authoring-1280-list.png') });
  await page.getByTestId('author-preview').scrollIntoViewIfNeeded();
  await page.screenshot({ path: test.info().outputPath('authoring-1280-preview.png') });

  // Copy the element snippet; paste it into a fresh page and answer the set there.
  await page.getByTestId('author-copy-element').click();
  const snippet = await page.evaluate(() => navigator.clipboard.readText());
  expect(snippet).toBe(await page.getByTestId('author-element').inputValue());
  expect(snippet).toMatch(
    /<knot-shift-demo [^>]*panels="figure,exercise"[^>]* exercise-set="[\w-]+"/,
  );
  const course = await pasted(browser, snippet, 'lesson.html');
  await expect(course.getByTestId('exercise')).toContainText(`${TITLE}: question 1 of 3`);
  const kinds: string[] = [];
  for (let q = 1; q <= 3; q++) {
    kinds.push((await answerOne(course, q)).kind);
    await course.getByTestId('exercise-next').click();
  }
  expect(kinds).toEqual(['where', 'segment', 'sign']);
  await expect(course.getByTestId('exercise-score')).toHaveAttribute('data-total', '3');
  await course.context().close();

  // The JSON file, a real download, given to the element as exercise-src.
  const [json] = await Promise.all([
    page.waitForEvent('download'),
    page.getByTestId('author-json').click(),
  ]);
  expect(json.suggestedFilename()).toBe('fig-2-my-way.json');
  const text = readFileSync((await json.path())!, 'utf8');
  const file = JSON.parse(text);
  expect(file.format).toBe('knotshift-exercises');
  expect(file.questions.map((q: { kind: string }) => q.kind)).toEqual(['where', 'segment', 'sign']);
  const host = await (await browser.newContext()).newPage();
  await host.route(`${BASE}/sets/mine.json`, (route) =>
    route.fulfill({ contentType: 'application/json', body: text }),
  );
  await hostPage(
    host,
    `${BASE}/from-file.html`,
    '<knot-shift-demo panels="figure,exercise" exercise-src="sets/mine.json"></knot-shift-demo>',
  );
  await host.goto(`${BASE}/from-file.html`);
  await expect(host.getByTestId('exercise')).toContainText(`${TITLE}: question 1 of 3`);
  expect((await answerAll(host, 3)).total).toBe(3);
  await host.context().close();

  // The SCORM package, built in this browser: the build's shape, and under scorm-again the
  // LMS's score equals the page's.
  const [pkg] = await Promise.all([
    page.waitForEvent('download'),
    page.getByTestId('author-scorm').click(),
  ]);
  expect(pkg.suggestedFilename()).toBe('fig-2-my-way-scorm.zip');
  await expect(page.getByTestId('author-status')).toHaveText('Saved fig-2-my-way-scorm.zip.');
  const zip = readFileSync((await pkg.path())!);
  const files = unzipSync(zip);
  expect(Object.keys(files).sort()).toEqual(['embed.html', 'imsmanifest.xml', 'index.html']);
  expect(strFromU8(files['imsmanifest.xml']!)).toContain(
    `<title>knotshift exercises: ${TITLE}</title>`,
  );
  expect(Buffer.from(files['embed.html']!).equals(readFileSync('dist/embed.html'))).toBe(true);
  const lmsPage = await (await browser.newContext()).newPage();
  await lms(lmsPage, zip);
  const sco = lmsPage.frameLocator('#sco');
  await expect(sco.getByTestId('scorm-status')).toHaveText(
    'Your score is recorded in your course after each question.',
  );
  const widget = sco.frameLocator('#knotshift-frame');
  const score = await answerAll(widget, 3);
  expect(score.total).toBe(3);
  const raw = Math.round((10000 * score.correct) / 3) / 100;
  expect(Number(await cmi(lmsPage, 'cmi.core.score.raw'))).toBe(raw);
  expect(await cmi(lmsPage, 'cmi.core.score.max')).toBe('100');
  expect(await cmi(lmsPage, 'cmi.core.lesson_status')).toBe('completed');
  await lmsPage.context().close();
});

test('on a phone (390×844) the authoring view fits and works; a bad title is one sentence and the questions stay', async ({
  browser,
}) => {
  const context = await browser.newContext({
    viewport: { width: 390, height: 844 },
    isMobile: true,
    hasTouch: true,
  });
  const page = await context.newPage();
  await page.goto(`${BASE}/?lang=ja#preset=fig2`);
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await page.getByTestId('share').click();
  await page.getByTestId('author-open').click();
  await expect(page.getByTestId('author-current')).toHaveText(
    'いまの図：節点 11 個の開いた曲線、節点 P₆ を (0, 14) 動かしています。',
  );
  await page.getByTestId('author-add').click();
  await expect(page.getByTestId('author-status')).toHaveText('問題 1 を追加しました。');
  // Nothing wider than the phone.
  const wide = await page.getByTestId('author').evaluate((root) => {
    const w = document.documentElement.clientWidth;
    return [...root.querySelectorAll<HTMLElement>('*')]
      .filter((e) => e.getBoundingClientRect().right > w + 1)
      .map((e) => e.dataset.testid ?? e.tagName);
  });
  expect(wide).toEqual([]);
  // An empty title: the outputs say why, the question is still there.
  await page.getByTestId('author-title').fill('');
  await expect(page.getByTestId('author-element')).toHaveValue(
    /^問題セットには title（1〜200文字の文字列）が必要です/,
  );
  await expect(page.getByTestId('author-list').locator('li')).toHaveCount(1);
  await page.getByTestId('author-title').fill('スマホで');
  await expect(page.getByTestId('author-element')).toHaveValue(/exercise-set=/);
  await page.getByTestId('author-add').scrollIntoViewIfNeeded();
  await page.screenshot({ path: test.info().outputPath('authoring-390.png') });
  await page.getByTestId('author-copy-element').scrollIntoViewIfNeeded();
  await page.screenshot({ path: test.info().outputPath('authoring-390-copy.png') });
  await context.close();
});

test('on the development server the SCORM button says the package needs the built site; the set stays', async ({
  page,
}) => {
  test.setTimeout(60_000);
  // baseURL: the dev server, whose embed.html loads its script from a file of its own.
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/, { timeout: 30_000 });
  await page.getByTestId('share').click();
  await page.getByTestId('author-open').click();
  await page.getByTestId('author-add').click();
  await expect(page.getByTestId('author-status')).toHaveText('Question 1 added.');
  await page.getByTestId('author-scorm').click();
  await expect(page.getByTestId('author-status')).toHaveText(
    'The SCORM package holds this site’s embed.html as one self-contained file, which only the built site has: run npm run build and open the built page.',
  );
  await expect(page.getByTestId('author-list').locator('li')).toHaveCount(1);
  await expect(page.getByTestId('author-element')).toHaveValue(/exercise-set=/);
});
