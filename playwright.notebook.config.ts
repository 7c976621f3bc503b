import { defineConfig, devices } from '@playwright/test';
import { CHROMIUM_ARGS, chromiumPath } from './playwright.config.ts';

/**
 * The notebook widget in a real JupyterLab (python/, issue 28): run by scripts/notebook.ts, which
 * starts JupyterLab and passes JUPYTER_URL and JUPYTER_TOKEN. One Chromium, once: the widget's
 * engines are covered by the element's own tests.
 */
export default defineConfig({
  testDir: 'e2e-notebook',
  // Its own folder: a run empties it, and npm test runs this after the other end-to-end tests.
  outputDir: 'test-results/notebook',
  timeout: 180_000,
  expect: { timeout: 60_000 },
  workers: 1,
  retries: 0,
  reporter: [['list']],
  use: {
    ...devices['Desktop Chrome'],
    viewport: { width: 1280, height: 800 },
    trace: 'off',
    launchOptions: { executablePath: chromiumPath(), args: CHROMIUM_ARGS },
  },
});
