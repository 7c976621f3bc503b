import AxeBuilder from '@axe-core/playwright';
import { expect, type Locator, type Page, test } from '@playwright/test';
import { finger, type Pt, phonePage, points } from './helpers.ts';

// Issue 12 §4, predict then reveal: a teacher's link `#exercise=basics` opens the first question
// with its answer hidden; the student answers (the guess marker by mouse, touch or keys; ± buttons;
// a number), reveals, and the score counts. The answers are the figure's own hooks (the solve).

/** The centre of an element on screen (CSS px), visible or hidden. */
async function centre(loc: Locator): Promise<Pt> {
  return loc.evaluate((el) => {
    const r = el.getBoundingClientRect();
    return [r.x + r.width / 2, r.y + r.height / 2] as [number, number];
  });
}

const modelOf = async (loc: Locator): Promise<Pt> => [
  Number(await loc.getAttribute('data-x')),
  Number(await loc.getAttribute('data-y')),
];

/** Opens a set by its link and waits for its first question. */
async function openSet(page: Page, hash: string): Promise<void> {
  await page.goto(`/${hash}`);
  await expect(page.getByTestId('exercise-reveal')).toBeVisible();
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
}

/** Everything that would tell the answer is out of sight while the question is open. */
async function expectHidden(page: Page): Promise<void> {
  await expect(page.getByTestId('curve-after')).toBeHidden();
  await expect(page.getByTestId('ctrl-after-7')).toBeHidden();
  await expect(page.getByTestId('announce')).toBeHidden();
  await expect(page.locator('.ks-tables')).toBeHidden();
  await expect(page.locator('.ks-plots')).toBeHidden();
  await expect(page.getByTestId('exercise-true')).toBeHidden();
}

async function axeClean(page: Page): Promise<void> {
  const results = await new AxeBuilder({ page }).analyze();
  const bad = results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
  expect(bad.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`)).toEqual(
    [],
  );
}

test('#exercise=basics opens Fig. 2’s first question hidden; a mouse drag of the guess and Reveal show the true Q₇′ and the error', async ({
  page,
}) => {
  test.setTimeout(90_000);
  await page.setViewportSize({ width: 1280, height: 800 });
  await openSet(page, '#exercise=basics');
  await expect(page.getByTestId('exercise')).toContainText('question 1 of 6');
  await expect(page.getByTestId('exercise')).toContainText('Q₇');
  // The page's Fig. 2 (knot 6 by (0, 14)); the answer is hidden, the marker starts at Q₇.
  await expect(page.getByTestId('knot-6')).toBeVisible();
  await expectHidden(page);
  const marker = page.getByTestId('exercise-answer');
  const before = (await points(page, 'ctrl-before-')).get(7)!;
  expect(await modelOf(marker)).toEqual(before);
  await axeClean(page);

  // Drag the ring onto the true Q₇′ (the figure's own hook) with the mouse.
  const truth = (await points(page, 'ctrl-after-')).get(7)!;
  const from = await centre(marker);
  const to = await centre(page.getByTestId('ctrl-after-7'));
  const scroll = await page.evaluate(() => window.scrollY);
  await page.mouse.move(from[0], from[1]);
  await page.mouse.down();
  await page.mouse.move(to[0], to[1], { steps: 10 });
  await page.mouse.up();
  const guess = await modelOf(marker);
  expect(Math.hypot(guess[0] - truth[0], guess[1] - truth[1])).toBeLessThan(0.5);
  // The knot under it did not move: the press was the marker's.
  expect(await modelOf(page.getByTestId('knot-6'))).toEqual((await points(page, 'knot-')).get(6));
  expect((await points(page, 'ctrl-after-')).get(7)).toEqual(truth);
  expect(await page.evaluate(() => window.scrollY)).toBe(scroll);

  await page.getByTestId('exercise-reveal').click();
  const shown = page.getByTestId('exercise-true');
  await expect(shown).toBeVisible();
  expect(await modelOf(shown)).toEqual(truth);
  await expect(page.getByTestId('curve-after')).toBeVisible();
  // While the set runs its section stands where the tables were, beside the figure: the question,
  // the figure and the result in one screen. Leaving the set brings the tables back.
  const section = (await page.getByTestId('exercise').boundingBox())!;
  const figure = (await page.getByTestId('figure').boundingBox())!;
  expect(section.x).toBeGreaterThanOrEqual(figure.x + figure.width);
  expect(section.y).toBeLessThan(figure.y + figure.height);
  await expect(page.locator('.ks-tables')).toBeHidden();
  const error = page.getByTestId('exercise-error');
  const e = Number(await error.getAttribute('data-error'));
  const moved = Math.hypot(truth[0] - before[0], truth[1] - before[1]);
  expect(e).toBeCloseTo(Math.hypot(guess[0] - truth[0], guess[1] - truth[1]), 9);
  expect(Number(await error.getAttribute('data-relative'))).toBeCloseTo(e / moved, 9);
  await expect(error).toContainText(`(${truth[0].toFixed(2)}, ${truth[1].toFixed(2)})`);
  await expect(page.getByTestId('exercise-verdict')).toHaveAttribute('data-correct', 'true');
  const score = page.getByTestId('exercise-score');
  await expect(score).toHaveAttribute('data-correct', '1');
  await expect(score).toHaveAttribute('data-total', '1');
  expect(page.url()).toContain('exercise=basics');
  await axeClean(page);
  await page.getByTestId('exercise-leave').click();
  await expect(page.locator('.ks-tables')).toBeVisible();
  await expect(page.locator('.ks-teach > .ks-teach-exercise')).toBeVisible();
});

test('the guess by keys: arrows move it by 0.25, Shift by 2.5, Enter reveals; staying put scores wrong', async ({
  page,
}) => {
  await openSet(page, '#exercise=basics');
  const marker = page.getByTestId('exercise-answer');
  const start = await modelOf(marker);
  const knot6 = (await points(page, 'knot-')).get(6);
  await page.getByTestId('exercise-focus-guess').click();
  await expect(marker).toBeFocused();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('Shift+ArrowUp');
  expect(await modelOf(marker)).toEqual([start[0] + 0.25, start[1] + 2.5]);
  // The page's own arrow-key shortcut (moving the selected knot) did not see the keys.
  expect((await points(page, 'knot-')).get(6)).toEqual(knot6);
  await page.keyboard.press('Shift+ArrowDown');
  await page.keyboard.press('ArrowLeft');
  expect(await modelOf(marker)).toEqual(start);
  await page.keyboard.press('Enter');
  // Q₇ does move (m₇ = −0.464): the guess "it stays" is off by all of |ΔQ₇|.
  await expect(page.getByTestId('exercise-verdict')).toHaveAttribute('data-correct', 'false');
  const truth = (await points(page, 'ctrl-after-')).get(7)!;
  const error = Number(await page.getByTestId('exercise-error').getAttribute('data-error'));
  expect(error).toBeCloseTo(Math.hypot(truth[0] - start[0], truth[1] - start[1]), 9);
  expect(error).toBeCloseTo(14 * 0.4641, 2);
  await expect(page.getByTestId('exercise-error')).toContainText('100.0 %');
  await expect(page.getByTestId('exercise-score')).toHaveAttribute('data-correct', '0');
  await expect(page.getByTestId('exercise-score')).toHaveAttribute('data-total', '1');
  await expect(page.getByTestId('exercise-next')).toBeFocused();
});

test('the guess by touch moves the ring without scrolling the page', async ({ browser }) => {
  const { context, page } = await phonePage(browser);
  const touch = await finger(page);
  await openSet(page, '#exercise=basics');
  const marker = page.getByTestId('exercise-answer');
  await marker.scrollIntoViewIfNeeded();
  const start = await modelOf(marker);
  const [x, y] = await centre(marker);
  const scroll = await page.evaluate(() => window.scrollY);
  await touch('touchStart', x, y);
  for (let i = 1; i <= 10; i++) await touch('touchMove', x, y + 4 * i);
  await touch('touchEnd', x, y + 40);
  const after = await modelOf(marker);
  expect(after[0]).toBeCloseTo(start[0], 1);
  expect(after[1]).toBeLessThan(start[1] - 1); // down on screen is down in the model
  expect(await page.evaluate(() => window.scrollY)).toBe(scroll);
  await expectHidden(page);
  await page.getByTestId('exercise-reveal').tap();
  await expect(page.getByTestId('exercise-true')).toBeVisible();
  await context.close();
});

test('the sign and the number questions: a clear sentence for a missing or bad answer, the score counts, the link keeps exercise=', async ({
  page,
}) => {
  test.setTimeout(90_000);
  await openSet(page, '#exercise=basics');
  // 1: where (put the guess on the true point with the keys' help: its hook says where).
  await page.getByTestId('exercise-reveal').click();
  await page.getByTestId('exercise-next').click();
  // 2: the sign of m₈ (Fig. 2, k = 6): + (0.1243), and what the hooks say.
  const ex = page.getByTestId('exercise');
  await expect(ex).toContainText('question 2 of 6');
  await expect(ex).toContainText('m₈');
  await expectHidden(page);
  expect(page.url()).toContain('exercise=basics');
  // Save tables would give every mᵢ: off while the question is open, back at the reveal.
  const csv = page.getByTestId('export-csv');
  await expect(csv).toBeDisabled();
  await page.getByTestId('exercise-reveal').click();
  await expect(page.getByTestId('exercise-alert')).toHaveText('Choose + or − first.');
  await page.getByTestId('exercise-sign-plus').click();
  await expect(page.getByTestId('exercise-sign-plus')).toHaveAttribute('aria-pressed', 'true');
  await page.getByTestId('exercise-reveal').click();
  await expect(page.getByTestId('exercise-verdict')).toHaveAttribute('data-correct', 'true');
  await expect(page.getByTestId('exercise-error')).toContainText('m₈ = 0.1243');
  await expect(csv).toBeEnabled();
  await expect(page.getByTestId('exercise-score')).toHaveAttribute('data-correct', '1');
  await expect(page.getByTestId('exercise-score')).toHaveAttribute('data-total', '2');
  // 3: the first segment below 4 %: 8 (Table 2(a): 3.66 %), typed; a bad one is said, kept.
  await page.getByTestId('exercise-next').click();
  await expect(ex).toContainText('question 3 of 6');
  const input = page.getByTestId('exercise-answer');
  await expect(input).toBeFocused();
  await input.fill('eight');
  await page.getByTestId('exercise-reveal').click();
  await expect(page.getByTestId('exercise-alert')).toContainText('“eight” is not a segment number');
  await expect(input).toHaveValue('eight');
  await expect(page.getByTestId('exercise-score')).toHaveAttribute('data-total', '2');
  await input.fill('8');
  await input.press('Enter');
  await expect(page.getByTestId('exercise-verdict')).toHaveAttribute('data-correct', 'true');
  await expect(page.getByTestId('exercise-error')).toContainText('D = 3.66 %');
  // 4: how far Q₁ moves for k = 1: m₁ = 1.2679 (≈ 90/71); the page loads that move.
  await page.getByTestId('exercise-next').click();
  await expect(ex).toContainText('question 4 of 6');
  await expect(page.getByTestId('knot-1')).toHaveAttribute('data-y', /./);
  expect(page.url()).toMatch(/exercise=basics/);
  expect(page.url()).toMatch(/k=1\b/);
  await page.getByTestId('exercise-answer').fill('1.4');
  await page.getByTestId('exercise-reveal').click();
  await expect(page.getByTestId('exercise-verdict')).toHaveAttribute('data-correct', 'false');
  await expect(page.getByTestId('exercise-error')).toContainText('= 1.2679');
  // Right so far: 2 (the sign, the segment); wrong: the unmoved guess and 1.4.
  await expect(page.getByTestId('exercise-score')).toHaveAttribute('data-correct', '2');
  await expect(page.getByTestId('exercise-score')).toHaveAttribute('data-total', '4');
  // 5, then the end: the score, and leaving drops exercise= from the address.
  await page.getByTestId('exercise-next').click();
  await expect(ex).toContainText('question 5 of 6');
  // The keyboard goes on where the new answer is given: the way to the guess marker.
  await expect(page.getByTestId('exercise-focus-guess')).toBeFocused();
  await expect(page.getByTestId('curve-after')).toBeHidden();
  await page.getByTestId('exercise-reveal').click();
  // 6: not-a-knot ends, k = 2: D_max = 1.10, so below 4 % of it is segment 4 (D = 2.56 %, not
  // 2.82 % of 1), typed with a Japanese IME's full-width digit.
  await page.getByTestId('exercise-next').click();
  await expect(ex).toContainText('question 6 of 6');
  await expect(ex).toContainText('towards P₃');
  await expect(ex).toContainText('An open curve with not-a-knot ends, n = 12');
  await expect(csv).toBeDisabled();
  await page.getByTestId('exercise-answer').fill('４');
  await page.getByTestId('exercise-reveal').click();
  await expect(page.getByTestId('exercise-verdict')).toHaveAttribute('data-correct', 'true');
  await expect(page.getByTestId('exercise-error')).toContainText(
    'D = 2.56 % (the one before it, 9.57 %)',
  );
  await expect(ex).toContainText('90.9 %, 9.6 %, 2.6 %');
  await page.getByTestId('exercise-next').click();
  await expect(ex).toContainText('of 6 right');
  await expect(page.getByTestId('exercise-score')).toHaveAttribute('data-total', '6');
  await axeClean(page);
  await page.getByTestId('exercise-leave').click();
  await expect(page.getByTestId('exercise-start')).toBeVisible();
  await expect(csv).toBeEnabled();
  expect(page.url()).not.toContain('exercise=');
});

test('a bad exercise= id says so clearly, and the page still works: Start writes exercise= into the address', async ({
  page,
}) => {
  await page.goto('/#exercise=nope');
  await expect(page.getByTestId('alert')).toContainText('There is no exercise set “nope”');
  await expect(page.getByTestId('alert')).toContainText('basics, closed');
  await expect(page.getByTestId('curve-after')).toBeVisible();
  await expect(page.getByTestId('exercise-reveal')).toHaveCount(0);
  await page.getByTestId('exercise-set').selectOption('closed');
  await page.getByTestId('exercise-start').click();
  await expect(page.getByTestId('exercise')).toContainText('Closed curves: question 1 of 4');
  await expect.poll(() => page.url()).toContain('exercise=closed');
  await expect(page.getByTestId('curve-after')).toBeHidden();
});

test('a hashchange to another set follows it; the Japanese page asks in Japanese and keeps the set', async ({
  page,
}) => {
  test.setTimeout(90_000);
  await openSet(page, '#exercise=basics');
  await page.evaluate(() => {
    location.hash = `${location.hash.replace(/exercise=basics/, 'exercise=closed')}`;
  });
  await expect(page.getByTestId('exercise')).toContainText('Closed curves: question 1 of 4');
  await page.locator('.lang-switch [data-lang="ja"]').click();
  const ex = page.getByTestId('exercise');
  await expect(ex).toContainText('予想してから確かめる');
  await expect(ex).toContainText('全4問中の第1問');
  await expect(page.getByTestId('curve-after')).toBeHidden();
  await page.getByTestId('exercise-reveal').click();
  await expect(page.getByTestId('exercise-true')).toBeVisible();
  await expect(page.getByTestId('exercise-score')).toContainText('得点');
  await axeClean(page);
});
