// One small interface over the two automation stacks the cross-engine suite uses: puppeteer-core
// (Chromium over CDP, Firefox over WebDriver BiDi) and selenium-webdriver (WebKitGTK's
// WebKitWebDriver, classic WebDriver). The tests in suite.ts only see EngineDriver.

import type { Browser, Page } from 'puppeteer-core';
import { Builder, type WebDriver } from 'selenium-webdriver';

export interface EngineDriver {
  readonly engine: string;
  /** Sets the viewport to width × height CSS px, then loads url and waits for its load event. */
  goto(url: string, width: number, height: number): Promise<void>;
  /** Runs `body` (a function body; may await, must return JSON) in the page, or in the frame
   * that `frame` (a CSS selector of an <iframe> in the page) selects. */
  run<T>(body: string, frame?: string): Promise<T>;
  /** Real pointer input: press at (x, y) viewport px, move by (dx, dy) in steps, release. */
  drag(x: number, y: number, dx: number, dy: number, steps: number): Promise<void>;
  /** Real key input to the focused element. */
  press(key: 'ArrowUp'): Promise<void>;
  /** Console errors and uncaught errors the engine reported since the last goto (where the
   * stack can see them; see `seesLoadTime`). */
  problems(): string[];
  /** Whether the recorder (window.__ks) runs before the page's own scripts. Classic WebDriver
   * has no preload script, so on WebKit it is installed after load and load-time problems are
   * checked by their effects instead (resources present, elements drawn). */
  readonly seesLoadTime: boolean;
  close(): Promise<void>;
}

/** Installed in every document (before its scripts where the stack allows): CSP violations,
 * uncaught errors and console.error calls, in window.__ks. */
export const RECORDER = `(() => {
  if (window.__ks) return;
  const ks = (window.__ks = { csp: [], errors: [] });
  document.addEventListener('securitypolicyviolation', (e) =>
    ks.csp.push(e.violatedDirective + ' ' + e.blockedURI));
  window.addEventListener('error', (e) => ks.errors.push('error: ' + e.message));
  window.addEventListener('unhandledrejection', (e) => ks.errors.push('rejection: ' + e.reason));
  const orig = console.error.bind(console);
  console.error = (...a) => { ks.errors.push('console: ' + a.map(String).join(' ')); orig(...a); };
})();`;

const wrap = (body: string) => `(async () => { ${body} })()`;

export async function puppeteerDriver(
  engine: 'chromium' | 'firefox',
  executablePath: string,
): Promise<EngineDriver> {
  const { launch } = await import('puppeteer-core');
  const browser: Browser = await launch({
    browser: engine === 'firefox' ? 'firefox' : 'chrome',
    executablePath,
    headless: true,
    args:
      engine === 'chromium'
        ? ['--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking']
        : [],
  });
  const page: Page = await browser.newPage();
  let problems: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`error: ${(e as Error).message ?? e}`));
  await page.evaluateOnNewDocument(RECORDER);
  const frameOf = async (selector: string) => {
    const handle = await page.$(selector);
    const frame = handle && (await handle.contentFrame());
    if (!frame) throw new Error(`no frame ${selector}`);
    return frame;
  };
  return {
    engine,
    seesLoadTime: true,
    async goto(url, width, height) {
      problems = [];
      await page.setViewport({ width, height });
      await page.goto(url, { waitUntil: 'load' });
    },
    async run<T>(body: string, frame?: string) {
      const target = frame ? await frameOf(frame) : page;
      return (await target.evaluate(wrap(body))) as T;
    },
    async drag(x, y, dx, dy, steps) {
      await page.mouse.move(x, y);
      await page.mouse.down();
      await page.mouse.move(x + dx, y + dy, { steps });
      await page.mouse.up();
    },
    async press(key) {
      await page.keyboard.press(key);
    },
    problems: () => problems,
    async close() {
      await browser.close();
    },
  };
}

export const MINIBROWSER = '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';

export async function seleniumWebKitDriver(serverUrl: string): Promise<EngineDriver> {
  const driver: WebDriver = await new Builder()
    .usingServer(serverUrl)
    .withCapabilities({
      browserName: 'MiniBrowser',
      'webkitgtk:browserOptions': { binary: MINIBROWSER, args: ['--automation'] },
    })
    .build();
  const { Key, Origin } = await import('selenium-webdriver/lib/input.js');
  const inFrame = async <T>(frame: string | undefined, fn: () => Promise<T>): Promise<T> => {
    if (!frame) return fn();
    const { By } = await import('selenium-webdriver');
    await driver.switchTo().frame(await driver.findElement(By.css(frame)));
    try {
      return await fn();
    } finally {
      await driver.switchTo().defaultContent();
    }
  };
  return {
    engine: 'webkit',
    seesLoadTime: false,
    async goto(url, width, height) {
      // The window's outer size includes any chrome: set it, measure the viewport, correct.
      await driver.manage().window().setRect({ width, height });
      await driver.get(url);
      for (let i = 0; i < 3; i++) {
        const [w, h] = (await driver.executeScript(
          'return [window.innerWidth, window.innerHeight]',
        )) as [number, number];
        if (w === width && h === height) break;
        const rect = await driver.manage().window().getRect();
        await driver
          .manage()
          .window()
          .setRect({ width: rect.width + width - w, height: rect.height + height - h });
      }
      await driver.executeScript(RECORDER);
    },
    async run<T>(body: string, frame?: string) {
      return inFrame(frame, async () => {
        await driver.executeScript(RECORDER);
        return (await driver.executeScript(`return ${wrap(body)};`)) as T;
      });
    },
    async drag(x, y, dx, dy, steps) {
      let a = driver
        .actions({ async: true })
        .move({ origin: Origin.VIEWPORT, x: Math.round(x), y: Math.round(y) })
        .press();
      for (let i = 1; i <= steps; i++)
        a = a.move({
          origin: Origin.VIEWPORT,
          x: Math.round(x + (dx * i) / steps),
          y: Math.round(y + (dy * i) / steps),
          duration: 16,
        });
      await a.release().perform();
    },
    async press(key) {
      const k = { ArrowUp: Key.ARROW_UP }[key];
      await driver.actions({ async: true }).keyDown(k).keyUp(k).perform();
    },
    problems: () => [],
    async close() {
      await driver.quit();
    },
  };
}
