import { mkdirSync } from 'node:fs';
import { expect, test } from '@playwright/test';

// Screenshots for people to look at (e2e/screenshots/, not committed): desktop and phone.
const sizes = [
  { name: 'desktop', width: 1280, height: 800 },
  { name: 'phone', width: 390, height: 844 },
];

for (const s of sizes) {
  for (const preset of ['fig2', 'fig3']) {
    test(`screenshot ${preset} ${s.name}`, async ({ page }) => {
      mkdirSync('e2e/screenshots', { recursive: true });
      await page.setViewportSize({ width: s.width, height: s.height });
      await page.goto(`/#preset=${preset}`);
      await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
      await page.screenshot({ path: `e2e/screenshots/${preset}-${s.name}.png` });
      await page.screenshot({
        path: `e2e/screenshots/${preset}-${s.name}-full.png`,
        fullPage: true,
      });
    });
  }
}
