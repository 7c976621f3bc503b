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

// Issue 10: the classroom sizes (projector, laptop, tablet, phone) in both languages, as the page
// opens and in presentation mode. Japanese needs a CJK font on the machine (fonts-noto-cjk) for
// the pictures only: nothing here asserts on how the glyphs look.
const classroom = [
  { width: 1440, height: 900 },
  { width: 1024, height: 768 },
  { width: 820, height: 1180 },
  { width: 390, height: 844 },
];

for (const s of classroom) {
  for (const lang of ['en', 'ja']) {
    for (const present of [false, true]) {
      const name = `${s.width}x${s.height}-${lang}${present ? '-present' : ''}`;
      test(`screenshot ${name}`, async ({ page }) => {
        mkdirSync('e2e/screenshots', { recursive: true });
        await page.setViewportSize({ width: s.width, height: s.height });
        const query = `?lang=${lang}${present ? '&present' : ''}`;
        await page.goto(`/${query}#preset=fig2`);
        await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
        await page.evaluate(() => document.fonts.ready);
        await page.screenshot({ path: `e2e/screenshots/${name}.png` });
        await page.screenshot({ path: `e2e/screenshots/${name}-full.png`, fullPage: true });
      });
    }
  }
}
