// npm run test:engines: the cross-engine suite (e2e-engines/suite.ts) on the built site in
// Chromium, Firefox ESR (puppeteer-core over WebDriver BiDi) and WebKitGTK (selenium-webdriver and
// WebKitWebDriver under Xvfb). Needs `npm run build` first. ENGINES=firefox,webkit picks engines.
// Prints "<engine>: N passed, N failed" per engine and a last line "N passed, N failed";
// exits 1 when anything failed or an engine was missing and could not be installed. A test marked
// as a known failure for an engine (a filed defect, suite.ts) is reported loudly and not counted
// as failed; if it passes there, that counts as a failure, so the mark cannot outlive the fix.
import {
  type EngineDriver,
  puppeteerDriver,
  seleniumWebKitDriver,
} from '../e2e-engines/drivers.ts';
import {
  chromiumPath,
  type Engine,
  ensureEngine,
  startPreview,
  startWebKitDriver,
  stopAll,
} from '../e2e-engines/setup.ts';
import { TESTS } from '../e2e-engines/suite.ts';

const ALL: Engine[] = ['chromium', 'firefox', 'webkit'];
const wanted = (process.env.ENGINES?.split(',').map((s) => s.trim()) ?? ALL) as Engine[];
const TEST_TIMEOUT = 45_000;

async function launch(engine: Engine): Promise<EngineDriver> {
  if (engine === 'chromium') return puppeteerDriver('chromium', chromiumPath());
  if (engine === 'firefox') return puppeteerDriver('firefox', '/usr/bin/firefox-esr');
  return seleniumWebKitDriver(await startWebKitDriver());
}

function withTimeout<T>(p: Promise<T>, ms: number, what: string): Promise<T> {
  let timer: NodeJS.Timeout | undefined;
  return Promise.race([
    p.finally(() => clearTimeout(timer)),
    new Promise<T>((_, reject) => {
      timer = setTimeout(() => reject(new Error(`${what} timed out after ${ms / 1000} s`)), ms);
    }),
  ]);
}

async function main(): Promise<number> {
  const t0 = Date.now();
  let passed = 0;
  let failed = 0;
  let setupFailed = false;
  let knownTotal = 0;
  const lines: string[] = [];
  const base = await startPreview();
  console.log(`engines: the built site at ${base}`);
  for (const engine of wanted) {
    if (!ALL.includes(engine)) {
      console.error(`engines: unknown engine "${engine}" in ENGINES (known: ${ALL.join(', ')})`);
      setupFailed = true;
      continue;
    }
    const ready = ensureEngine(engine);
    if (!ready.ok) {
      if (ready.skip) {
        const bar = '!'.repeat(78);
        console.error(`${bar}\n!!! SKIPPED ${ready.message}\n${bar}`);
        lines.push(`${engine}: SKIPPED (${ready.message})`);
      } else {
        console.error(`engines: ${ready.message}`);
        lines.push(`${engine}: not run (${ready.message})`);
        setupFailed = true;
      }
      continue;
    }
    let ok = 0;
    let bad = 0;
    const knownFailed: string[] = [];
    const knownReasons = new Set<string>();
    const te = Date.now();
    let driver: EngineDriver | undefined;
    try {
      driver = await withTimeout(launch(engine), 60_000, `starting ${engine}`);
    } catch (e) {
      console.error(`engines: ${engine} did not start: ${(e as Error).message}`);
      bad = TESTS.length;
    }
    if (driver) {
      for (const test of TESTS) {
        const ts = Date.now();
        const known = test.knownFailure?.[engine];
        let error: Error | undefined;
        try {
          await withTimeout(test.run(driver, base), TEST_TIMEOUT, test.name);
        } catch (e) {
          error = e as Error;
        }
        const took = `(${Date.now() - ts} ms)`;
        if (!error && !known) {
          ok++;
          console.log(`  ✓ ${engine} › ${test.name} ${took}`);
        } else if (error && known) {
          knownFailed.push(`${engine} › ${test.name}`);
          knownReasons.add(known);
          console.log(
            `  ! ${engine} › ${test.name} ${took}\n      KNOWN FAILURE (${known}): ${error.message}`,
          );
        } else if (error) {
          bad++;
          console.log(`  ✗ ${engine} › ${test.name} ${took}\n      ${error.message}`);
        } else {
          bad++;
          console.log(
            `  ✗ ${engine} › ${test.name} ${took}\n      passed, but is marked as a known failure (${known}): drop the mark in e2e-engines/suite.ts`,
          );
        }
      }
      await withTimeout(driver.close(), 15_000, `closing ${engine}`).catch(() => {});
    }
    const knownNote = knownFailed.length
      ? `, ${knownFailed.length} known failures (${[...knownReasons].join('; ')})`
      : '';
    const line = `${engine}: ${ok} passed, ${bad} failed${knownNote} (${((Date.now() - te) / 1000).toFixed(1)} s)`;
    console.log(line);
    lines.push(line);
    passed += ok;
    failed += bad;
    knownTotal += knownFailed.length;
  }
  stopAll();
  console.log(`\n${lines.join('\n')}\ntotal ${((Date.now() - t0) / 1000).toFixed(1)} s`);
  if (knownTotal > 0)
    console.log(`${knownTotal} known failures, not counted as failed (see "KNOWN FAILURE" above)`);
  console.log(`${passed} passed, ${failed} failed`);
  return failed > 0 || setupFailed ? 1 : 0;
}

for (const signal of ['SIGINT', 'SIGTERM'] as const)
  process.on(signal, () => {
    stopAll();
    process.exit(130);
  });

main()
  .then((code) => process.exit(code))
  .catch((e) => {
    stopAll();
    console.error(`engines: ${(e as Error).stack ?? e}`);
    console.log('0 passed, 1 failed');
    process.exit(1);
  });
