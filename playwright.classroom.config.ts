import { defineConfig } from '@playwright/test';
import { CHROMIUM_ARGS, chromiumPath } from './playwright.config.ts';

/**
 * The live classroom (issue 24, docs/classroom.md): run by `npm run test:classroom`, after the
 * build (the server serves dist/). Each spec starts its own server on a free port with a store of
 * its own (e2e-classroom/server.ts), so no fixed port is taken; one worker, since one spec has a
 * teacher and twelve phones in one browser.
 */
export default defineConfig({
  testDir: 'e2e-classroom',
  outputDir: 'test-results/classroom',
  timeout: 120_000,
  expect: { timeout: 15_000 },
  workers: 1,
  retries: 0,
  reporter: [['list']],
  use: {
    trace: 'off',
    serviceWorkers: 'block',
    launchOptions: { executablePath: chromiumPath(), args: CHROMIUM_ARGS },
  },
});
