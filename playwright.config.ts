import { existsSync } from 'node:fs';
import { defineConfig, devices } from '@playwright/test';

/** System Chromium where there is one (Debian's `chromium`), else Playwright's own browser. */
export function chromiumPath(): string | undefined {
  if (process.env.CHROMIUM_PATH) return process.env.CHROMIUM_PATH;
  if (existsSync('/usr/bin/chromium')) return '/usr/bin/chromium';
  return undefined;
}

/** Chromium flags for this machine's closed network and headless rendering (also used by bench/drag.ts). */
export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];

const PORT = Number(process.env.E2E_PORT ?? 5174);
/** The built site (dist/, as a teacher would host it), for the embedding tests. */
export const PREVIEW_PORT = Number(process.env.E2E_PREVIEW_PORT ?? 4174);

export default defineConfig({
  testDir: 'e2e',
  timeout: 30_000,
  fullyParallel: true,
  workers: 2,
  retries: 0,
  reporter: process.env.CI ? [['list']] : [['list']],
  use: {
    baseURL: `http://127.0.0.1:${PORT}`,
    trace: 'off',
    // The built teaching page registers a service worker (offline use, scripts/sw.ts); a test's
    // page.route() does not see what a service worker fetches, so only e2e/offline.spec.ts allows one.
    serviceWorkers: 'block',
    launchOptions: {
      executablePath: chromiumPath(),
      args: CHROMIUM_ARGS,
    },
  },
  projects: [
    { name: 'chromium', use: { ...devices['Desktop Chrome'] }, testIgnore: /budget\.spec\.ts/ },
    // The long-task budgets (issue 15) measure the main thread: they run last, alone, so no other
    // test's browser shares this 2-core machine's CPU with them.
    {
      name: 'budget',
      use: { ...devices['Desktop Chrome'] },
      testMatch: /budget\.spec\.ts/,
      dependencies: ['chromium'],
    },
  ],
  webServer: [
    {
      command: `npx vite --host 127.0.0.1 --port ${PORT} --strictPort`,
      url: `http://127.0.0.1:${PORT}/`,
      reuseExistingServer: !process.env.CI,
      timeout: 60_000,
    },
    {
      // npm test builds dist/ before the end-to-end tests; this serves it as it is.
      command: `npx vite preview --host 127.0.0.1 --port ${PREVIEW_PORT} --strictPort`,
      url: `http://127.0.0.1:${PREVIEW_PORT}/course.html`,
      reuseExistingServer: !process.env.CI,
      timeout: 60_000,
    },
  ],
});
