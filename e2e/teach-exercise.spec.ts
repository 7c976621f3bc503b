import AxeBuilder from '@axe-core/playwright';
import { expect, type Locator, type Page, test } from '@playwright/test';
import { finger, mouseDrag, type Pt, phonePage, points, screenOf, tool } from './helpers.ts';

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
  // The ring is held 44 px above the finger (issue 25 §3): the finger ended 40 px below where
  // the ring was, so the ring is 4 px above it — up on screen is up in the model.
  expect(after[1]).toBeGreaterThan(start[1]);
  const ring = await centre(page.locator('.ks-guess-ring'));
  expect(ring[1]).toBeCloseTo(y + 40 - 44, 0);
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
  // 1: where (a guess a quarter unit off Q₇: the ring must move before Reveal grades it).
  await page.getByTestId('exercise-focus-guess').click();
  await page.keyboard.press('ArrowRight');
  await page.getByTestId('exercise-reveal').click();
  await page.getByTestId('exercise-next').click();
  // 2: the sign of m₈ two knots from the end of a curve of 8 knots (k = 6): + (0.0910, not the
  // 0.1243 inside Fig. 2, which question 1's reveal showed).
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
  await expect(page.getByTestId('exercise-error')).toContainText('m₈ = 0.0910');
  await expect(csv).toBeEnabled();
  await expect(page.getByTestId('exercise-score')).toHaveAttribute('data-correct', '1');
  await expect(page.getByTestId('exercise-score')).toHaveAttribute('data-total', '2');
  // 3: the first segment below 4 % on six knots (n = 7, k = 3): 5 (3.86 %), typed; a bad one is
  // said, kept.
  await page.getByTestId('exercise-next').click();
  await expect(ex).toContainText('question 3 of 6');
  const input = page.getByTestId('exercise-answer');
  await expect(input).toBeFocused();
  await input.fill('eight');
  await page.getByTestId('exercise-reveal').click();
  await expect(page.getByTestId('exercise-alert')).toContainText('“eight” is not a segment number');
  await expect(input).toHaveValue('eight');
  await expect(page.getByTestId('exercise-score')).toHaveAttribute('data-total', '2');
  await input.fill('5');
  await input.press('Enter');
  await expect(page.getByTestId('exercise-verdict')).toHaveAttribute('data-correct', 'true');
  await expect(page.getByTestId('exercise-error')).toContainText('D = 3.86 %');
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
  // Right so far: 2 (the sign, the segment); wrong: the nudged guess and 1.4.
  await expect(page.getByTestId('exercise-score')).toHaveAttribute('data-correct', '2');
  await expect(page.getByTestId('exercise-score')).toHaveAttribute('data-total', '4');
  // 5, then the end: the score, and leaving drops exercise= from the address.
  await page.getByTestId('exercise-next').click();
  await expect(ex).toContainText('question 5 of 6');
  // The keyboard goes on where the new answer is given: the way to the guess marker.
  await expect(page.getByTestId('exercise-focus-guess')).toBeFocused();
  await expect(page.getByTestId('curve-after')).toBeHidden();
  await page.getByTestId('exercise-focus-guess').click();
  await page.keyboard.press('ArrowRight');
  await page.getByTestId('exercise-reveal').click();
  // 6: not-a-knot ends, k = 2: D_max = 1.10, so below 10 % of it is segment 3 (D = 9.57 % of
  // D_max, 10.52 % of |ΔP|: "of 1" would give 4), typed with a Japanese IME's full-width digit.
  await page.getByTestId('exercise-next').click();
  await expect(ex).toContainText('question 6 of 6');
  await expect(ex).toContainText('towards P₃');
  await expect(ex).toContainText('An open curve with not-a-knot ends, n = 12');
  await expect(ex).toContainText('below 10 % of the largest');
  await expect(csv).toBeDisabled();
  await page.getByTestId('exercise-answer').fill('３');
  await page.getByTestId('exercise-reveal').click();
  await expect(page.getByTestId('exercise-verdict')).toHaveAttribute('data-correct', 'true');
  await expect(page.getByTestId('exercise-error')).toContainText(
    'Segment 3 is the first below 10 %: D = 9.57 % (the one before it, 90.91 %)',
  );
  await expect(ex).toContainText('90.9 %, 9.6 %');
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
  // Not moved yet: the Japanese sentence, no grade.
  await expect(page.getByTestId('exercise-alert')).toContainText(
    'まず輪を予想の位置へ動かしてください',
  );
  await page.getByTestId('exercise-focus-guess').click();
  await page.keyboard.press('ArrowRight');
  await page.getByTestId('exercise-reveal').click();
  await expect(page.getByTestId('exercise-true')).toBeVisible();
  await expect(page.getByTestId('exercise-score')).toContainText('得点');
  await axeClean(page);
});

// Issue 25 §1: nothing in the toolbar, no key and no gesture answers the question. Every control
// that would change the hidden move or start from the moved curve is off and says why; the keys
// and gestures that would do the same are refused with that sentence; the state stays the question's.
test('while a question is open no control, shortcut or gesture shows or changes the hidden move', async ({
  page,
}) => {
  test.setTimeout(90_000);
  await page.setViewportSize({ width: 1280, height: 800 });
  await openSet(page, '#exercise=basics');
  const locked = page.getByTestId('toolbar-locked');
  await expect(locked).toBeVisible();
  const reason = (await locked.textContent())!;
  expect(reason).toContain('While a question is open');
  const hash = new URL(page.url()).hash;
  const knots = await points(page, 'knot-');
  const before = await points(page, 'ctrl-before-');
  const hidden = (await points(page, 'ctrl-after-')).get(7)!;
  /** The question's state as it was, and no before-× where the hidden Q₇′ is. */
  const unchanged = async (what: string) => {
    expect(new URL(page.url()).hash, what).toBe(hash);
    expect(await points(page, 'knot-'), what).toEqual(knots);
    const now = await points(page, 'ctrl-before-');
    expect(now, what).toEqual(before);
    for (const [, p] of now)
      expect(Math.hypot(p[0] - hidden[0], p[1] - hidden[1]), what).toBeGreaterThan(0.5);
    await expectHidden(page);
  };
  const ids = [
    'commit',
    'reset',
    'undo',
    'redo',
    'mode-control',
    'mode-knot',
    'curve-closed',
    'curve-open',
    'count-knots',
    'add-knot',
    'add-start',
    'add-end',
    'remove-knot',
    'preset',
    'end',
    'copy-link',
    'export-svg',
    'export-png',
    'export-csv',
    'export-json',
    'import-json',
  ];
  const describedBy = await locked.getAttribute('id');
  for (const id of ids) {
    const c = page.getByTestId(id);
    await expect(c, id).toBeDisabled();
    await expect(c, id).toHaveAttribute('title', reason);
    await expect(c, id).toHaveAttribute('aria-describedby', describedBy!);
    // A click on it (forced past Playwright's own check) does nothing.
    if (await c.isVisible()) await c.click({ force: true, timeout: 2000 }).catch(() => {});
    await unchanged(id);
  }
  // Looking stays: the arrows, the layers and Fit view.
  await expect(page.getByTestId('show-arrows')).toBeEnabled();
  await expect(page.getByTestId('fit-view')).toBeEnabled();

  // Keys: Enter (Keep this move), Escape (Reset) and the arrows on the moved knot and another.
  const alert = page.getByTestId('alert');
  for (const k of [6, 3]) {
    await page.getByTestId(`knot-${k}`).focus();
    for (const key of ['Enter', 'Escape', 'ArrowUp', 'Shift+ArrowLeft']) {
      await page.keyboard.press(key);
      await unchanged(`${key} on knot ${k}`);
      await expect(alert).toHaveText(reason);
    }
  }
  // Undo / redo, on the widget and with nothing focused.
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  for (const key of ['Control+z', 'Control+Shift+z', 'Control+y']) {
    await page.keyboard.press(key);
    await unchanged(key);
  }
  // Gestures: a drag of another knot (it would keep the move as the new "before"), of the moved
  // knot, and a double click on the curve (a knot added on the moved curve).
  await mouseDrag(page, 3, 0, -40);
  await unchanged('a drag of knot 3');
  await mouseDrag(page, 6, 30, 0);
  await unchanged('a drag of knot 6');
  const [ax, ay] = await screenOf(page, 2);
  const [bx, by] = await screenOf(page, 3);
  await page.mouse.dblclick((ax + bx) / 2, (ay + by) / 2);
  await unchanged('a double click on the curve');
  await expect(alert).toHaveText(reason);

  // Leaving is explicit: the Leave button, which gives every control back.
  await expect(page.getByTestId('exercise-leave')).toHaveText('Leave exercises');
  await page.getByTestId('exercise-leave').click();
  await expect(locked).toBeHidden();
  for (const id of [
    'commit',
    'mode-control',
    'curve-closed',
    'count-knots',
    'add-knot',
    'export-svg',
  ])
    await expect(page.getByTestId(id), id).toBeEnabled();
  await (await tool(page, 'commit')).click();
  // Kept: the move the question showed is now the "before" (the student's own choice now).
  await expect
    .poll(async () => (await points(page, 'ctrl-before-')).get(7)![1])
    .toBeCloseTo(hidden[1], 6);
});

// Issue 25 §3: a phone. The ring is held above the finger, a guess within 12 screen pixels counts
// (20 % of |ΔQ₇| is a few pixels there), Reveal without a move says so, and Next brings the figure
// and the next question into view together (at once under reduced motion).
test('on a phone: the ring above the finger, the 12 px floor, “move the ring first”, Next shows figure and question', async ({
  browser,
}) => {
  test.setTimeout(90_000);
  const { context, page } = await phonePage(browser);
  await page.emulateMedia({ reducedMotion: 'reduce' });
  const touch = await finger(page);
  await openSet(page, '#exercise=basics');
  // Reveal before moving the ring: a sentence, no grade.
  await page.getByTestId('exercise-reveal').tap();
  await expect(page.getByTestId('exercise-alert')).toHaveText(
    'Move the ring to your guess first: drag it, or focus it and use the arrow keys.',
  );
  await expect(page.getByTestId('exercise-verdict')).toHaveCount(0);
  await expect(page.getByTestId('exercise-score')).toHaveAttribute('data-total', '0');

  const marker = page.getByTestId('exercise-answer');
  await marker.scrollIntoViewIfNeeded();
  const truth = await centre(page.getByTestId('ctrl-after-7'));
  const ring = () => centre(page.locator('.ks-guess-ring'));
  const [x, y] = await ring();
  // The first touch lifts the ring above the finger (44 px), so the finger does not hide it.
  await touch('touchStart', x, y);
  const lifted = await ring();
  expect(lifted[0]).toBeCloseTo(x, 0);
  expect(y - lifted[1]).toBeGreaterThan(40);
  expect(y - lifted[1]).toBeLessThan(48);
  // Place it 9 px right of the true Q₇′: the finger 44 px below that, in steps.
  const target: Pt = [truth[0] + 9, truth[1]];
  for (let i = 1; i <= 8; i++)
    await touch('touchMove', x + ((target[0] - x) * i) / 8, y + ((target[1] + 44 - y) * i) / 8);
  await touch('touchEnd', target[0], target[1] + 44);
  const placed = await ring();
  expect(Math.hypot(placed[0] - target[0], placed[1] - target[1])).toBeLessThan(1.5);
  await page.getByTestId('exercise-reveal').tap();
  const error = page.getByTestId('exercise-error');
  // More than 20 % of the move off, but within 12 px on this screen: right.
  expect(Number(await error.getAttribute('data-relative'))).toBeGreaterThan(0.2);
  await expect(page.getByTestId('exercise-verdict')).toHaveAttribute('data-correct', 'true');

  // Scroll away, then Next: the figure and the question come into view together.
  await page.evaluate(() => window.scrollTo(0, document.documentElement.scrollHeight));
  await page.getByTestId('exercise-next').tap();
  await expect(page.getByTestId('exercise')).toContainText('question 2 of 6');
  const view = await page.evaluate(() => {
    const r = (s: string) => document.querySelector(s)!.getBoundingClientRect();
    const fig = r('[data-testid="figure"]');
    const ask = r('.ks-exercise-ask');
    const reveal = r('[data-testid="exercise-reveal"]');
    return {
      h: innerHeight,
      fig: [fig.top, fig.bottom],
      ask: [ask.top, ask.bottom],
      reveal: [reveal.top, reveal.bottom],
    };
  });
  expect(view.fig[0]).toBeGreaterThanOrEqual(-1);
  expect(view.fig[1]).toBeLessThanOrEqual(view.h + 1);
  expect(view.ask[0]).toBeGreaterThanOrEqual(0);
  expect(view.ask[1]).toBeLessThanOrEqual(view.h);
  await context.close();
});

/** Answers whatever question is open (any answer) and goes on to the next. */
async function skip(page: Page): Promise<void> {
  const ask = (await page.locator('.ks-exercise-ask').textContent()) ?? '';
  if (ask.includes('control point Q') && ask.includes('go?')) {
    await page.getByTestId('exercise-focus-guess').click();
    await page.keyboard.press('ArrowRight');
  } else if (ask.includes('sign')) await page.getByTestId('exercise-sign-plus').click();
  else await page.getByTestId('exercise-answer').fill('1');
  await page.getByTestId('exercise-reveal').click();
  await page.getByTestId('exercise-next').click();
}

// Issue 25 §4: the segment question numbers the segments on the figure (Pᵢ → Pᵢ₊₁ is segment i),
// every one alike, while it is open; a tap on a number answers; gone once revealed.
for (const set of ['basics', 'closed'])
  test(`${set}: the segment question numbers the segments on the figure while it is open`, async ({
    page,
  }) => {
    test.setTimeout(90_000);
    await page.setViewportSize({ width: 1280, height: 800 });
    await openSet(page, `#exercise=${set}`);
    const numbers = page.locator('[data-testid^="segment-number-"]');
    await expect(numbers).toHaveCount(0);
    for (let i = 0; i < 6; i++) {
      const ask = (await page.locator('.ks-exercise-ask').textContent()) ?? '';
      if (ask.includes('first segment')) break;
      await skip(page);
    }
    await expect(page.locator('.ks-exercise-ask')).toContainText(
      'Segment i runs from knot Pᵢ to Pᵢ₊₁',
    );
    const range = (await page.locator('label[for="ks-exercise-input"]').textContent())!;
    const [, first, last] = /\((\d+) to (\d+)\)/.exec(range)!.map(Number);
    const texts = await numbers.allTextContents();
    expect(texts).toEqual(Array.from({ length: last! - first! + 1 }, (_, j) => String(first! + j)));
    // All alike: the same size and look (none marks the answer).
    const looks = await numbers.evaluateAll((gs) =>
      gs.map((g) => {
        const c = g.querySelector('circle')!;
        return `${c.getAttribute('r')} ${getComputedStyle(c).fill} ${getComputedStyle(g).opacity}`;
      }),
    );
    expect(new Set(looks).size).toBe(1);
    // A tap (click) on one fills the answer field.
    await page.getByTestId(`segment-number-${first! + 1}`).click();
    await expect(page.getByTestId('exercise-answer')).toHaveValue(String(first! + 1));
    await page.getByTestId('exercise-reveal').click();
    await expect(page.getByTestId('exercise-verdict')).toBeVisible();
    await expect(numbers).toHaveCount(0);
  });
