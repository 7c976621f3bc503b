import { expect, type Page, test } from '@playwright/test';

// Issue 22 §3: presentation mode's lesson, stepped by what a presenter's clicker sends.

const step = (page: Page) => page.getByTestId('lesson-step');

async function present(page: Page, link = '#preset=fig2', query = '?present') {
  await page.setViewportSize({ width: 1024, height: 768 });
  await page.goto(`/${query}${link}`);
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(step(page)).toBeVisible();
  // Nothing focused, as after a click on the page's background.
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
}

test('PageDown, PageDown, PageUp with nothing focused: lesson-step 0 → 1 → 2 → 1, each step shown', async ({
  page,
}) => {
  await present(page);
  await expect(step(page)).toHaveAttribute('data-step', '0');
  await expect(step(page)).toHaveAttribute('data-of', '9');
  await page.keyboard.press('PageDown');
  await expect(step(page)).toHaveAttribute('data-step', '1');
  // ×10: the magnifier shows it, as the person's own choice would.
  await expect(page.getByTestId('magnify-10')).toBeChecked();
  await expect(page.getByTestId('magnify-badge')).toContainText('10');
  await page.keyboard.press('PageDown');
  await expect(step(page)).toHaveAttribute('data-step', '2');
  await expect(page.getByTestId('magnify-100')).toBeChecked();
  await page.keyboard.press('PageUp');
  await expect(step(page)).toHaveAttribute('data-step', '1');
  // → and Space step too; ← back. The link keeps the step (a reload opens it).
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press(' ');
  await expect(step(page)).toHaveAttribute('data-step', '3');
  await expect(step(page)).toContainText('Step 4 of 9');
  await expect(page.locator('.ks-why-step:not([hidden])')).toHaveAttribute(
    'data-testid',
    'why-step-1',
  );
  await expect(page.getByTestId('why')).toBeInViewport();
  await page.keyboard.press('ArrowRight');
  await expect(page.locator('.ks-why-step:not([hidden])')).toHaveAttribute(
    'data-testid',
    'why-step-2',
  );
  await expect.poll(() => page.evaluate(() => location.hash)).toContain('lesson=4');
  await page.keyboard.press('ArrowLeft');
  await expect(step(page)).toHaveAttribute('data-step', '3');
  // Back to the first step: ×1 again, and no further back.
  for (let i = 0; i < 5; i++) await page.keyboard.press('PageUp');
  await expect(step(page)).toHaveAttribute('data-step', '0');
  await expect(page.getByTestId('magnify-1')).toBeChecked();
  await expect(page.getByTestId('lesson-prev')).toBeDisabled();
});

test('the keys are not the lesson’s while a knot is moved by keys or a field has the focus', async ({
  page,
}) => {
  await present(page);
  const knot = page.getByTestId('knot-6');
  await knot.focus();
  const x = Number(await knot.getAttribute('data-x'));
  await page.keyboard.press('ArrowRight');
  await expect.poll(async () => Number(await knot.getAttribute('data-x'))).toBeGreaterThan(x);
  await expect(step(page)).toHaveAttribute('data-step', '0');
  // A radio group's arrows are its own.
  await page.getByTestId('magnify-1').focus();
  await page.keyboard.press('ArrowRight');
  await expect(page.getByTestId('magnify-10')).toBeChecked();
  await expect(step(page)).toHaveAttribute('data-step', '0');
  // A text field (the share dialog's): typing there is typing.
  await page.getByTestId('share').click();
  const field = page.locator('dialog input[type="text"], dialog textarea').first();
  if (await field.count()) {
    await field.focus();
    await page.keyboard.press('PageDown');
    await page.keyboard.press(' ');
    await page.keyboard.press('Escape');
  }
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press('PageDown');
  await expect(step(page)).toHaveAttribute('data-step', '1');
  // The Next button, clicked, keeps taking the clicker's PageDown.
  await page.getByTestId('lesson-next').click();
  await expect(step(page)).toHaveAttribute('data-step', '2');
  await page.keyboard.press('PageDown');
  await expect(step(page)).toHaveAttribute('data-step', '3');
  // Space on the focused Next button is its click: one step, not two.
  await page.keyboard.press(' ');
  await expect(step(page)).toHaveAttribute('data-step', '4');
  await page.waitForTimeout(300);
  await expect(step(page)).toHaveAttribute('data-step', '4');
});

test('F toggles full screen (the Fullscreen API’s events), and the button does too', async ({
  page,
}) => {
  await present(page);
  await page.evaluate(() => {
    const w = window as unknown as { changes: boolean[] };
    w.changes = [];
    document.addEventListener('fullscreenchange', () =>
      w.changes.push(document.fullscreenElement !== null),
    );
  });
  const changes = () => page.evaluate(() => (window as unknown as { changes: boolean[] }).changes);
  await page.keyboard.press('f');
  await expect.poll(changes).toEqual([true]);
  await expect(page.getByTestId('lesson-fullscreen')).toHaveAttribute('aria-pressed', 'true');
  await page.keyboard.press('F');
  await expect.poll(changes).toEqual([true, false]);
  await page.getByTestId('lesson-fullscreen').click();
  await expect.poll(changes).toEqual([true, false, true]);
  await page.getByTestId('lesson-fullscreen').click();
  await expect.poll(changes).toEqual([true, false, true, false]);
  // Still presenting, and the lesson still steps.
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press('PageDown');
  await expect(step(page)).toHaveAttribute('data-step', '1');
});

test('lesson=N opens a step; lesson-steps= picks the sequence; a bad list is said, all steps kept', async ({
  page,
}) => {
  await present(page, '#preset=fig2&lesson=4');
  await expect(step(page)).toHaveAttribute('data-step', '4');
  await expect(page.locator('.ks-why-step:not([hidden])')).toHaveAttribute(
    'data-testid',
    'why-step-2',
  );
  await present(page, '#preset=fig2&lesson-steps=influence,x10,why2');
  await expect(step(page)).toHaveAttribute('data-of', '3');
  await expect(step(page)).toHaveAttribute('data-name', 'x10');
  await page.keyboard.press('PageDown');
  await expect(step(page)).toHaveAttribute('data-name', 'why2');
  await page.keyboard.press('PageDown');
  await expect(step(page)).toHaveAttribute('data-name', 'influence');
  await expect(page.getByTestId('influence-map')).toBeInViewport();
  await present(page, '#preset=fig2&lesson-steps=x10,nope');
  await expect(page.getByTestId('alert')).toContainText('nope');
  await expect(step(page)).toHaveAttribute('data-of', '9');
});

test('at 1024×768 in presentation mode every text is at least 20 px, the magnifier’s too', async ({
  page,
}) => {
  for (const lang of ['en', 'ja']) {
    await present(page, '#preset=fig2', `?present&lang=${lang}`);
    const small = await page.evaluate(() => {
      const out: string[] = [];
      const root = document.querySelector('.ks-app')!;
      const walker = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
      for (let n = walker.nextNode(); n; n = walker.nextNode()) {
        const el = n.parentElement!;
        if (!n.textContent?.trim() || el.closest('svg')) continue;
        const r = el.getBoundingClientRect();
        // What is shown on the first screen (the tables and parts below are read by scrolling).
        if (r.width === 0 || r.top > innerHeight || r.bottom < 0) continue;
        const size = Number.parseFloat(getComputedStyle(el).fontSize);
        if (size < 20) out.push(`${size}px ${n.textContent.trim().slice(0, 30)}`);
      }
      return out;
    });
    expect(small, lang).toEqual([]);
  }
});

test('the element takes lesson and lesson-steps, and steps by its own bar', async ({ page }) => {
  await page.setViewportSize({ width: 1024, height: 768 });
  await page.goto(
    '/embed.html?preset=fig2&panels=figure,magnify,table1&present&lesson-steps=move,x10,x100&lesson=1',
  );
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(step(page)).toHaveAttribute('data-step', '1');
  await expect(step(page)).toHaveAttribute('data-of', '3');
  await expect(page.getByTestId('magnify-10')).toBeChecked();
  await page.getByTestId('lesson-next').click();
  await expect(step(page)).toHaveAttribute('data-step', '2');
  await expect(page.locator('knot-shift-demo')).toHaveAttribute('lesson', '2');
  await expect(page.getByTestId('lesson-next')).toBeDisabled();
  // A step whose part the element does not show is left out (no why panel here).
  await page
    .locator('knot-shift-demo')
    .evaluate((el) => el.setAttribute('lesson-steps', 'x10,why2'));
  await expect(step(page)).toHaveAttribute('data-of', '1');
  // Out of presentation mode the bar goes; the clicker's keys scroll the page again.
  await page.locator('knot-shift-demo').evaluate((el) => el.removeAttribute('present'));
  await expect(step(page)).toHaveCount(0);
});
