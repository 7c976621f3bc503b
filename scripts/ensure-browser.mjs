// Makes sure the Playwright tests have a Chromium: CHROMIUM_PATH, Debian's /usr/bin/chromium,
// or Playwright's own download. Installs Debian's package when it can (root with apt-get);
// otherwise fails with a message saying how to get one.
import { execSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { chromium } from '@playwright/test';

function have() {
  if (process.env.CHROMIUM_PATH) return existsSync(process.env.CHROMIUM_PATH);
  if (existsSync('/usr/bin/chromium')) return true;
  try {
    return existsSync(chromium.executablePath());
  } catch {
    return false;
  }
}

if (!have()) {
  const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
  const hasApt = existsSync('/usr/bin/apt-get');
  if (isRoot && hasApt) {
    console.log("ensure-browser: no Chromium found; installing Debian's chromium with apt-get …");
    try {
      execSync(
        'apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium',
        {
          stdio: 'inherit',
        },
      );
    } catch {
      // fall through to the message below
    }
  } else {
    console.log('ensure-browser: no Chromium found; trying `npx playwright install chromium` …');
    try {
      execSync('npx playwright install chromium', { stdio: 'inherit' });
    } catch {
      // fall through to the message below
    }
  }
  if (!have()) {
    console.error(
      'ensure-browser: the end-to-end tests need Chromium and none could be installed.\n' +
        '  Debian/Ubuntu: sudo apt-get install chromium   (gives /usr/bin/chromium)\n' +
        '  elsewhere:     npx playwright install chromium\n' +
        '  or point CHROMIUM_PATH at a Chromium or Chrome binary.',
    );
    process.exit(1);
  }
}
