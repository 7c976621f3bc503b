import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { unzipSync } from 'fflate';
import { PREVIEW_PORT } from '../playwright.config.ts';

// An LMS stand-in for the SCORM tests (scorm.spec.ts, authoring.spec.ts): scorm-again's Scorm12API
// in a host page on the built site's origin that launches a package's SCO in a frame.

const BASE = `http://127.0.0.1:${PREVIEW_PORT}`;
const SCORM12 = readFileSync('node_modules/scorm-again/dist/scorm12.js', 'utf8');

/** Serves a package's files under /lms/sco/ and an LMS page at /lms/host.html that launches it. */
export async function lms(
  page: Page,
  zip: Uint8Array,
  withApi = true,
  mastery: number | null = null,
) {
  const files = unzipSync(zip);
  await page.route(`${BASE}/lms/sco/**`, (route) => {
    const name = new URL(route.request().url()).pathname.replace('/lms/sco/', '');
    const body = files[name];
    if (!body) return route.fulfill({ status: 404, body: '' });
    return route.fulfill({
      status: 200,
      contentType: name.endsWith('.xml') ? 'application/xml' : 'text/html; charset=utf-8',
      body: Buffer.from(body),
    });
  });
  await page.route(`${BASE}/lms/scorm12.js`, (route) =>
    route.fulfill({ status: 200, contentType: 'text/javascript', body: SCORM12 }),
  );
  const api = withApi
    ? `<script src="/lms/scorm12.js"></script>
<script>
  window.API = new Scorm12API({ logLevel: 5, autocommit: false });
  ${mastery === null ? '' : `window.API.loadFromJSON({ student_data: { mastery_score: '${mastery}' } });`}
  window.calls = [];
  for (const name of ['LMSInitialize', 'LMSSetValue', 'LMSCommit', 'LMSFinish'])
    window.API.on(name, (key, value) => window.calls.push([name, key ?? null, value ?? null]));
</script>`
    : '';
  await page.route(`${BASE}/lms/host.html`, (route) =>
    route.fulfill({
      status: 200,
      contentType: 'text/html; charset=utf-8',
      body: `<!doctype html><html lang="en"><head><meta charset="utf-8" /><title>LMS</title>${api}</head>
<body><iframe id="sco" style="width: 1280px; height: 1000px" src="/lms/sco/index.html"></iframe></body></html>`,
    }),
  );
  await page.setViewportSize({ width: 1300, height: 1000 });
  await page.goto(`${BASE}/lms/host.html`);
  return { files };
}

type Call = [string, string | null, string | null];
/** Every SCORM call the SCO made, in order: [name, key, value]. */
export const calls = (page: Page) =>
  page.evaluate(() => (window as unknown as { calls: Call[] }).calls);
/** A value the LMS holds now (LMSGetValue). */
export const cmi = (page: Page, key: string) =>
  page.evaluate(
    (k) => (window as unknown as { API: { LMSGetValue(k: string): string } }).API.LMSGetValue(k),
    key,
  );
