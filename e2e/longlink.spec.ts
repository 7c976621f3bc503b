import { expect, test } from '@playwright/test';
import { tool } from './helpers.ts';

/** A state file of `count` knots on a wave, each coordinate at full precision (≈ 40 characters a knot). */
function bigState(count: number): string {
  const knots: string[] = [];
  for (let i = 0; i < count; i++)
    knots.push(
      `[${(i * 0.7310585786300049).toString()}, ${(Math.sin(i) * 12.345678901234567).toString()}]`,
    );
  return `{"format": "knotshift-state", "version": 1, "curve": "open", "knots": [${knots.join(', ')}], "k": null, "d": null}`;
}

test('a figure too big for a link drops the hash, says so and points to Save state; Copy link refuses it too', async ({
  page,
}) => {
  test.setTimeout(120_000); // 27,000 knots take a while to solve and draw
  // Chromium opens 2 MiB URLs; Firefox throws a SecurityError over 1 MiB. Play Firefox here.
  await page.addInitScript(() => {
    for (const name of ['replaceState', 'pushState'] as const) {
      const real = History.prototype[name];
      History.prototype[name] = function (this: History, data, unused, url) {
        if (String(url ?? '').length > 1_048_576)
          throw new DOMException('The operation is insecure.', 'SecurityError');
        return real.call(this, data, unused, url);
      };
    }
  });
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('knot-6')).toBeVisible();

  await page.getByTestId('import-json-file').setInputFiles({
    name: 'big.json',
    mimeType: 'application/json',
    buffer: Buffer.from(bigState(27_000)),
  });
  const status = page.locator('.ks-status');
  await expect(status).toContainText('too big for a link', { timeout: 20_000 });
  await expect(status).toContainText('Save state');
  // The address bar holds no figure rather than the previous one; a reload continues from storage.
  expect(
    await page.evaluate(() => localStorage.getItem('knotshift:state')?.length),
  ).toBeGreaterThan(1e6);
  expect(new URL(page.url()).hash).toBe('');
  expect(errors).toEqual([]);

  await (await tool(page, 'copy-link')).click();
  await expect(status).toContainText('too big for a link');
  expect(await status.textContent()).not.toContain('#curve=');
});
