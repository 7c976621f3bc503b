// The web app manifest's PNG icons (public/icon-192.png, public/icon-512.png), drawn from
// public/favicon.svg on the page's paper colour with the maskable safe zone's margin (the mark
// inside the middle 80 %), by Chromium. Run by hand after changing the favicon:
// `npx tsx scripts/icons.ts`; the PNGs are committed (the build copies public/ as it is).
import { readFileSync } from 'node:fs';
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS, chromiumPath } from '../playwright.config.ts';

const svg = readFileSync('public/favicon.svg', 'utf8');
const browser = await chromium.launch({ executablePath: chromiumPath(), args: CHROMIUM_ARGS });
for (const size of [192, 512]) {
  const page = await browser.newPage({ viewport: { width: size, height: size } });
  const inner = Math.round(size * 0.7);
  await page.setContent(
    `<body style="margin:0;display:grid;place-items:center;width:${size}px;height:${size}px;background:#ffffff">` +
      `<img src="data:image/svg+xml;base64,${Buffer.from(svg).toString('base64')}" width="${inner}" height="${inner}"></body>`,
  );
  await page.screenshot({ path: `public/icon-${size}.png`, omitBackground: false });
  await page.close();
}
await browser.close();
console.log('icons: public/icon-192.png, public/icon-512.png');
