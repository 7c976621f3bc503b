import { type Browser, type BrowserContext, devices, expect, type Page } from '@playwright/test';

/** A phone: Pixel 7's screen, touch and mobile viewport, in Chromium. */
export const PHONE = devices['Pixel 7'];

/** The teacher's page with a new room; its code and the students' join URL. */
export async function teacherRoom(browser: Browser, base: string) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  const page = await context.newPage();
  await page.goto(`${base}/classroom.html`);
  await page.getByTestId('room-start').click();
  await expect(page.getByTestId('room-code')).toHaveText(/^[A-Z0-9]{6}$/);
  const code = (await page.getByTestId('room-code').textContent())!;
  const join = (await page.getByTestId('room-url').getAttribute('href'))!;
  await expect(page.getByTestId('room-alert')).toHaveText('');
  return { context, page, code, join };
}

/** `n` phones joined to the room at `join`, each waiting. */
export async function students(browser: Browser, join: string, n: number) {
  const out: { context: BrowserContext; page: Page }[] = [];
  for (let i = 0; i < n; i++) {
    const context = await browser.newContext({ ...PHONE });
    const page = await context.newPage();
    await page.goto(join);
    out.push({ context, page });
  }
  for (const s of out)
    await expect(s.page.getByTestId('room-status')).toHaveAttribute(
      'data-state',
      /waiting|question/,
    );
  return out;
}

/** The open question's kind on a student's page (from the answer controls it shows). */
export async function kindOf(page: Page): Promise<'where' | 'sign' | 'segment' | 'distance'> {
  await expect(page.getByTestId('room-send')).toBeVisible();
  if (await page.getByTestId('exercise-focus-guess').count()) return 'where';
  if (await page.getByTestId('exercise-sign-plus').count()) return 'sign';
  const mode = await page.getByTestId('exercise-answer').getAttribute('inputmode');
  return mode === 'numeric' ? 'segment' : 'distance';
}

/**
 * Answers the open question as student `j` does, by touch (a tap on the guess button, the arrow
 * keys on the ring it focuses; a tap on + or −; a number typed), sends it and waits for the
 * acknowledgement (room-status data-state="sent"). Returns the kind.
 */
export async function answer(page: Page, j: number) {
  const kind = await kindOf(page);
  if (kind === 'where') {
    await page.getByTestId('exercise-focus-guess').tap();
    const ring = page.getByTestId('exercise-answer');
    for (let i = 0; i < 2 + (j % 5); i++) await ring.press(j % 2 ? 'ArrowRight' : 'ArrowDown');
  } else if (kind === 'sign') {
    await page.getByTestId(j % 3 ? 'exercise-sign-plus' : 'exercise-sign-minus').tap();
  } else if (kind === 'segment') {
    await page.getByTestId('exercise-answer').fill(String(3 + (j % 3)));
  } else {
    await page.getByTestId('exercise-answer').fill(String(1 + (j % 4) * 0.25));
  }
  await page.getByTestId('room-send').tap();
  await expect(page.getByTestId('room-status')).toHaveAttribute('data-state', 'sent');
  return kind;
}
