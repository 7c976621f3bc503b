import AxeBuilder from '@axe-core/playwright';
import { type Browser, expect, type Page, test } from '@playwright/test';
import { phonePage } from './helpers.ts';

// Issue 27's exercise set `beyond`: two kinds of choice question (which degree is the most or
// least local; does chord spacing keep −0.268 per step), answered with the mouse (or a finger)
// and with the keyboard, on a desktop and on a phone. The answers are computed by the page from
// each question's own knots; the reveal shows the numbers it computed them from.
// SHOTS=dir writes screenshots of each question and reveal there (kept out of the repository).

const SHOTS = process.env.SHOTS ?? '';

/** A screenshot of the page as it is, when SHOTS is set. */
async function shot(page: Page, name: string): Promise<void> {
  if (!SHOTS) return;
  // Next scrolls the figure and the question into view smoothly: wait for it to stop.
  await page.waitForFunction(
    () =>
      new Promise<boolean>((done) => {
        const y = window.scrollY;
        setTimeout(() => done(window.scrollY === y), 300);
      }),
  );
  await page.screenshot({ path: `${SHOTS}/${name}.png`, fullPage: false });
}

/**
 * Once revealed, the result in view: the score line at the window's foot, so the lines above it
 * show under the figure kept in view. A question is left where Next (or the link) put it: the
 * part brings the figure and the question into view together.
 */
async function inView(page: Page): Promise<void> {
  if (await page.getByTestId('exercise-verdict').count())
    await page.getByTestId('exercise-score').evaluate((el) => el.scrollIntoView({ block: 'end' }));
}

/** The radio of `choice`, and its label (the whole row a click or tap takes). */
const radio = (page: Page, choice: string) => page.getByTestId(`exercise-choice-${choice}`);
const row = (page: Page, choice: string) =>
  page.locator('label.ks-exercise-choice').filter({ has: radio(page, choice) });

/** Nothing in the document tells the answer before the reveal: the choices all alike, none checked. */
async function nothingGivesItAway(page: Page, choices: string[]): Promise<void> {
  const inputs = page.locator('[data-testid^="exercise-choice-"]');
  await expect(inputs).toHaveCount(choices.length);
  const attrs = await inputs.evaluateAll((els) =>
    els.map((el) => {
      const input = el as HTMLInputElement;
      const names = input.getAttributeNames().filter((n) => n !== 'value' && n !== 'data-testid');
      return {
        value: input.value,
        checked: input.checked,
        attrs: names.map((n) => `${n}=${input.getAttribute(n)}`).join(' '),
        label: (input.closest('label') as HTMLElement).className,
      };
    }),
  );
  expect(attrs.map((a) => a.value)).toEqual(choices);
  expect(new Set(attrs.map((a) => `${a.attrs}|${a.label}|${a.checked}`)).size).toBe(1);
  expect(attrs.every((a) => !a.checked)).toBe(true);
  // No result, no verdict, and none of the reveal's words anywhere in the page.
  await expect(page.getByTestId('exercise-verdict')).toHaveCount(0);
  const html = await page.evaluate(() => document.documentElement.outerHTML);
  expect(html).not.toMatch(/Degree \d is the|: it stays|: it varies|Segments \(of|degree 5: \d/);
}

/** A choice row is a big enough target for a finger: at least 44 × 44 CSS pixels. */
async function bigEnough(page: Page, choice: string): Promise<void> {
  const box = (await row(page, choice).boundingBox())!;
  expect(box.height).toBeGreaterThanOrEqual(44);
  expect(box.width).toBeGreaterThanOrEqual(44);
}

/** Opens the set `beyond` from its link and waits for its first question. */
async function openBeyond(page: Page): Promise<void> {
  await page.goto('/#exercise=beyond');
  await expect(page.getByTestId('exercise-reveal')).toBeVisible();
  await expect(page.getByTestId('exercise')).toContainText('question 1 of 4');
}

/** The four questions: the first with the pointer and wrong, the second and third by keys, the last by the pointer. */
async function runSet(page: Page, prefix: string, tap: boolean): Promise<void> {
  const ex = page.getByTestId('exercise');
  const press = (choice: string) => (tap ? row(page, choice).tap() : row(page, choice).click());
  const reveal = () =>
    tap ? page.getByTestId('exercise-reveal').tap() : page.getByTestId('exercise-reveal').click();

  // 1: degree, least local, Fig. 2's move. A wrong answer (2) scores wrong.
  await expect(ex).toContainText('Which degree is the least local');
  await expect(ex.locator('legend')).toHaveText('The degree');
  await nothingGivesItAway(page, ['2', '3', '5']);
  for (const c of ['2', '3', '5']) await bigEnough(page, c);
  await reveal();
  await expect(page.getByTestId('exercise-alert')).toHaveText('Choose one of the answers first.');
  await expect(page.getByTestId('exercise-score')).toHaveAttribute('data-total', '0');
  await inView(page);
  await shot(page, `${prefix}-q1`);
  await press('2');
  await expect(radio(page, '2')).toBeChecked();
  await expect(page.getByTestId('exercise-alert')).toHaveText('');
  await reveal();
  await expect(page.getByTestId('exercise-verdict')).toHaveAttribute('data-correct', 'false');
  await expect(page.getByTestId('exercise-verdict')).toHaveText('Not quite.');
  await expect(page.getByTestId('exercise-error')).toHaveText(
    'Degree 5 is the least local. Segments (of 10) that moved more than 1 % of |ΔP|: degree 2: 6, degree 3: 6, degree 5: 10.',
  );
  await expect(ex.locator('.ks-exercise-why')).toContainText(
    '−0.172 at degree 2, −0.268 at degree 3, −0.431 at degree 5',
  );
  await expect(page.getByTestId('exercise-score')).toHaveAttribute('data-correct', '0');
  await expect(page.getByTestId('exercise-score')).toHaveAttribute('data-total', '1');
  // Answered: the choices stay as they were, and cannot change; the true one is marked.
  for (const c of ['2', '3', '5']) await expect(radio(page, c)).toBeDisabled();
  await expect(radio(page, '2')).toBeChecked();
  await expect(page.getByTestId('exercise-choice-true')).toHaveText('Degree 5✓ the answer');
  await inView(page);
  await shot(page, `${prefix}-q1-reveal`);

  // 2: chord spacing on the letter S, by keys: the focus is on the first choice after Next.
  await page.getByTestId('exercise-next').press('Enter');
  await expect(ex).toContainText('question 2 of 4');
  await expect(ex).toContainText('chord-length parameters');
  await nothingGivesItAway(page, ['stays', 'varies']);
  await expect(radio(page, 'stays')).toBeFocused();
  await inView(page);
  await shot(page, `${prefix}-q2`);
  // The arrow key moves to the next choice and picks it (a radio group); Enter reveals.
  await page.keyboard.press('ArrowDown');
  await expect(radio(page, 'varies')).toBeChecked();
  await expect(radio(page, 'varies')).toBeFocused();
  await page.keyboard.press('Enter');
  await expect(page.getByTestId('exercise-verdict')).toHaveAttribute('data-correct', 'true');
  await expect(page.getByTestId('exercise-error')).toHaveText(
    'With chord spacing the ratios near P₅ are m₆/m₅ = −0.258, m₇/m₆ = −0.326, m₄/m₅ = −0.230, m₃/m₄ = −0.320: at most 0.058 from √3 − 2 ≈ −0.268, beyond ±0.02: it varies.',
  );
  await expect(page.getByTestId('exercise-score')).toHaveAttribute('data-correct', '1');
  await inView(page);
  await shot(page, `${prefix}-q2-reveal`);

  // 3: degree, most local, the zigzag, by keys: Space picks the focused choice (degree 2).
  await page.getByTestId('exercise-next').press('Enter');
  await expect(ex).toContainText('question 3 of 4');
  await expect(ex).toContainText('Which degree is the most local');
  await nothingGivesItAway(page, ['2', '3', '5']);
  await expect(radio(page, '2')).toBeFocused();
  await inView(page);
  await shot(page, `${prefix}-q3`);
  await page.keyboard.press('Space');
  await expect(radio(page, '2')).toBeChecked();
  await page.keyboard.press('Enter');
  await expect(page.getByTestId('exercise-verdict')).toHaveAttribute('data-correct', 'true');
  await expect(page.getByTestId('exercise-error')).toHaveText(
    'Degree 2 is the most local. Segments (of 8) that moved more than 1 % of |ΔP|: degree 2: 6, degree 3: 8, degree 5: 8.',
  );
  await inView(page);
  await shot(page, `${prefix}-q3-reveal`);

  // 4: chord spacing round a circle (equal chords), by the pointer: it stays.
  await (tap ? page.getByTestId('exercise-next').tap() : page.getByTestId('exercise-next').click());
  await expect(ex).toContainText('question 4 of 4');
  await nothingGivesItAway(page, ['stays', 'varies']);
  await press('stays');
  await reveal();
  await expect(page.getByTestId('exercise-verdict')).toHaveAttribute('data-correct', 'true');
  await expect(page.getByTestId('exercise-error')).toHaveText(
    'With chord spacing the ratios near P₂ are m₃/m₂ = −0.268, m₄/m₃ = −0.269, m₁/m₂ = −0.268, m₀/m₁ = −0.269: at most 0.001 from √3 − 2 ≈ −0.268, within ±0.02: it stays.',
  );
  await expect(page.getByTestId('exercise-score')).toHaveAttribute('data-correct', '3');
  await expect(page.getByTestId('exercise-score')).toHaveAttribute('data-total', '4');
  await inView(page);
  await shot(page, `${prefix}-q4-reveal`);
  await page.getByTestId('exercise-next').click();
  await expect(ex).toContainText('Done: 3 of 4 right.');
}

test('beyond at 1280×800: mouse and keyboard, a wrong answer scores wrong, the reveals show the computed numbers', async ({
  page,
}) => {
  test.setTimeout(90_000);
  await page.setViewportSize({ width: 1280, height: 800 });
  await openBeyond(page);
  // The radio group passes axe (a fieldset with its legend, labelled radios).
  const results = await new AxeBuilder({ page }).include('[data-testid="exercise"]').analyze();
  const bad = results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
  expect(bad.map((v) => v.id)).toEqual([]);
  await runSet(page, 'desktop', false);
  expect(page.url()).toContain('exercise=beyond');
});

test('beyond at 390×844 on a phone: taps and keys, 44 px targets', async ({ browser }) => {
  test.setTimeout(90_000);
  const { context, page } = await phonePage(browser as Browser);
  await openBeyond(page);
  await runSet(page, 'phone', true);
  await context.close();
});

test('beyond in Japanese: the question and the reveal’s numbers', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.goto('/#exercise=beyond');
  await expect(page.getByTestId('exercise-reveal')).toBeVisible();
  await page.locator('.lang-switch [data-lang="ja"]').click();
  const ex = page.getByTestId('exercise');
  await expect(ex).toContainText('全4問中の第1問');
  await expect(ex).toContainText('最も局所的でない次数');
  await row(page, '5').click();
  await page.getByTestId('exercise-reveal').click();
  await expect(page.getByTestId('exercise-verdict')).toHaveAttribute('data-correct', 'true');
  await expect(page.getByTestId('exercise-error')).toHaveText(
    '最も局所的でないのは 5 次です。|ΔP| の 1 % を超えて動いた曲線セグメント（全 10）：2 次：6、3 次：6、5 次：10。',
  );
  if (SHOTS) {
    await inView(page);
    await shot(page, 'desktop-ja-q1-reveal');
  }
});
