import { expect, type Locator, type Page, test } from '@playwright/test';
import { PREVIEW_PORT } from '../playwright.config.ts';
import { hostPage, tool } from './helpers.ts';

// Issue 26 §6: `lock` (attribute) / `lock=` (the page's and embed.html's link) hides the toolbar
// controls of the named choices, so a lesson shows only the choice it is about.

const BASE = `http://127.0.0.1:${PREVIEW_PORT}`;

/** Each lockable choice and the controls that make it (the Example menu changes curve and knots). */
const CONTROLS: Record<string, string[]> = {
  mode: ['mode'],
  curve: ['curve-open', 'curve-closed', 'preset'],
  end: ['end'],
  knots: ['count-knots', 'preset'],
  edit: ['add-knot', 'add-start', 'add-end', 'remove-knot'],
  compare: ['compare'],
};

async function expectLocked(scope: Page | Locator, locked: string[]): Promise<void> {
  await expect(scope.getByTestId('knot-6')).toBeVisible();
  // The locked choices' controls are in the Edit curve menu: open, they show or stay hidden.
  await tool(scope, 'count-knots');
  const hidden = new Set(locked.flatMap((n) => CONTROLS[n]!));
  for (const ids of Object.values(CONTROLS))
    for (const id of ids) {
      if (hidden.has(id)) await expect(scope.getByTestId(id)).toBeHidden();
      else await expect(scope.getByTestId(id)).toBeVisible();
    }
  // What no lock names stays: Reset, Undo, the layers, Fit view.
  for (const id of ['reset', 'undo', 'layers', 'fit-view'])
    await expect(scope.getByTestId(id)).toBeVisible();
}

const host = (page: Page, path: string, body: string) => hostPage(page, `${BASE}${path}`, body);

test('the element’s lock hides exactly the named choices’ controls; a new lock follows; a bad one is said', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1280, height: 900 });
  await host(
    page,
    '/lock.html',
    '<knot-shift-demo id="a" panels="figure" toolbar="full" lock="mode, curve"></knot-shift-demo>',
  );
  await page.goto(`${BASE}/lock.html`);
  const el = page.locator('#a');
  await expectLocked(el, ['mode', 'curve']);
  await el.evaluate((e) => e.setAttribute('lock', 'end,knots,edit,compare'));
  await expectLocked(el, ['end', 'knots', 'edit', 'compare']);
  await el.evaluate((e) => e.removeAttribute('lock'));
  await expectLocked(el, []);
  await el.evaluate((e) => e.setAttribute('lock', 'mode,colour'));
  await expect(el.getByTestId('alert')).toHaveText(
    'lock takes a comma list of mode, curve, end, knots, edit, compare (got "colour").',
  );
  await expectLocked(el, []);
  // readonly still locks everything: no toolbar at all.
  await el.evaluate((e) => {
    e.setAttribute('lock', 'mode');
    e.setAttribute('readonly', '');
  });
  await expect(el.getByTestId('knot-6')).toBeVisible();
  await expect(el.getByTestId('undo')).toHaveCount(0);
  await expect(el.getByTestId('mode')).toHaveCount(0);
});

test('lock= in the page’s link and in embed.html’s query', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 900 });
  await page.goto(`${BASE}/index.html#preset=fig2&lock=compare,edit`);
  await expectLocked(page, ['compare', 'edit']);
  // The page keeps it in the address it writes.
  await page.getByTestId('knot-6').focus();
  await page.keyboard.press('ArrowUp');
  await expect.poll(() => page.url()).toContain('lock=compare%2Cedit');
  await host(
    page,
    '/lock-frame.html',
    '<iframe id="f" sandbox="allow-scripts" style="width: 1200px; height: 900px" src="/embed.html?preset=fig2&panels=figure&toolbar=full&lock=end"></iframe>',
  );
  await page.goto(`${BASE}/lock-frame.html`);
  const frame = page.frameLocator('#f');
  await expect(frame.getByTestId('knot-6')).toBeVisible();
  await tool(frame, 'mode');
  await expect(frame.getByTestId('end')).toBeHidden();
  await expect(frame.getByTestId('mode')).toBeVisible();
});
