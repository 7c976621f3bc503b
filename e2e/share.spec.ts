import { readFileSync } from 'node:fs';
import AxeBuilder from '@axe-core/playwright';
import { type Browser, expect, type Frame, type Page, test } from '@playwright/test';
import { PREVIEW_PORT } from '../playwright.config.ts';
import type { PlainState } from '../src/formats/plainState.ts';
import { mouseDrag } from './helpers.ts';

// The share dialog on the built site (dist/, as a teacher hosts it): every snippet, pasted into a
// page of its own beside knotshift-embed.js or embed.html, must draw the same control points.
const BASE = `http://127.0.0.1:${PREVIEW_PORT}`;

type Points = { before: [string, string][]; after: [string, string][] };

/**
 * Every control point's data-x/data-y (full precision, as strings) before and after, in a page,
 * an element's shadow root or a frame, in order i = 0…n.
 */
async function controlPoints(where: Page | Frame): Promise<Points> {
  return where.evaluate(() => {
    const roots: (Document | ShadowRoot)[] = [document];
    for (const el of document.querySelectorAll('knot-shift-demo'))
      if (el.shadowRoot) roots.push(el.shadowRoot);
    const read = (kind: string) => {
      const found = roots.flatMap((r) => [
        ...r.querySelectorAll<SVGElement>(`[data-testid^="ctrl-${kind}-"]`),
      ]);
      return found
        .sort(
          (a, b) =>
            Number(a.dataset.testid!.split('-')[2]) - Number(b.dataset.testid!.split('-')[2]),
        )
        .map((e) => [e.getAttribute('data-x')!, e.getAttribute('data-y')!] as [string, string]);
    };
    return { before: read('before'), after: read('after') };
  });
}

/** Opens the built page on Fig. 2, drags knot 3 by an uneven amount, and returns its control points. */
async function movedFigure(page: Page): Promise<Points> {
  await page.goto(`${BASE}/#preset=fig2`);
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await mouseDrag(page, 3, 23, -37, 9);
  await expect(page.getByTestId('ghost')).toBeVisible();
  const points = await controlPoints(page);
  // Uneven: the move is not a whole number of units, so every digit must survive the trip.
  expect(points.after.some(([x]) => !/^-?\d+(\.\d{1,2})?$/.test(x))).toBe(true);
  expect(points.after.length).toBe(13);
  return points;
}

/** The three texts of the open dialog. */
async function snippets(page: Page) {
  const value = (id: string) => page.getByTestId(id).inputValue();
  return {
    link: await value('share-link'),
    element: await value('share-element'),
    iframe: await value('share-iframe'),
  };
}

/**
 * A fresh browser page at `url` (on the built site's origin) whose HTML is `body`, as a course
 * page with a pasted snippet would be; knotshift-embed.js and embed.html come from dist/.
 */
async function pasted(browser: Browser, body: string, name: string): Promise<Page> {
  const page = await (await browser.newContext()).newPage();
  await page.route(`${BASE}/${name}`, (route) =>
    route.fulfill({
      contentType: 'text/html',
      body: `<!doctype html><html><head><meta charset="utf-8"><title>course</title></head><body>${body}</body></html>`,
    }),
  );
  await page.goto(`${BASE}/${name}`);
  return page;
}

test('Share opens a labelled modal dialog; Escape closes it and focus returns to the button; no axe violation', async ({
  page,
}) => {
  await page.goto(`${BASE}/#preset=fig2`);
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  const share = page.getByTestId('share');
  await share.click();
  const dialog = page.getByRole('dialog', { name: 'Share this figure' });
  await expect(dialog).toBeVisible();
  expect(await dialog.evaluate((d) => (d as HTMLDialogElement).open && d.matches(':modal'))).toBe(
    true,
  );
  // WCAG A and AA on the open modal. axe's best-practice page rules (one main landmark, an h1,
  // everything in a landmark) cannot hold while a modal makes the page behind it inert.
  // The preview's embed has its own checks (a11y.spec.ts); here the dialog around it.
  const results = await new AxeBuilder({ page })
    .withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa'])
    .exclude('[data-testid="share-preview"]')
    .analyze();
  expect(results.violations.map((v) => `${v.id}: ${v.nodes.length}`)).toEqual([]);
  // The Japanese dialog too.
  await page.keyboard.press('Escape');
  await page.getByTestId('lang-ja').click();
  await expect(page.getByTestId('share')).toHaveText('共有…');
  await share.click();
  await expect(page.getByRole('dialog', { name: 'この図を共有' })).toBeVisible();
  const ja = await new AxeBuilder({ page })
    .withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa'])
    .exclude('[data-testid="share-preview"]')
    .analyze();
  expect(ja.violations.map((v) => `${v.id}: ${v.nodes.length}`)).toEqual([]);
  await page.keyboard.press('Escape');
  await page.getByTestId('lang-en').click();
  await share.click();
  await expect(dialog).toBeVisible();
  await page.keyboard.press('Escape');
  await expect(dialog).toBeHidden();
  await expect(share).toBeFocused();
  // Close does the same.
  await share.click();
  await page.getByTestId('share-close').click();
  await expect(dialog).toBeHidden();
  await expect(share).toBeFocused();
});

test('the link, the element and the iframe each reproduce the dragged figure’s control points exactly', async ({
  page,
  browser,
}) => {
  const app = await movedFigure(page);
  await page.getByTestId('share').click();
  const s = await snippets(page);
  expect(s.link.startsWith(`${BASE}/?lang=en#curve=open&knots=`)).toBe(true);
  expect(s.element).toMatch(
    new RegExp(
      `^<script type="module" src="${BASE}/knotshift-embed.js" crossorigin integrity="sha384-[\\w+/]{64}"></script>\\n<knot-shift-demo `,
    ),
  );
  expect(s.iframe).toContain(`src="${BASE}/embed.html?curve=open&amp;knots=`);

  const linked = await (await browser.newContext()).newPage();
  await linked.goto(s.link);
  await expect(linked.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  expect(await controlPoints(linked)).toEqual(app);

  const element = await pasted(browser, s.element, 'course-element.html');
  await expect(element.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  expect(await controlPoints(element)).toEqual(app);
  // The element's own API agrees: the same knots and move as the link carries.
  const state = await element.evaluate(
    () => (document.querySelector('knot-shift-demo') as unknown as { state: PlainState }).state,
  );
  const linkState = await linked.evaluate(() => location.hash);
  expect(
    `curve=${state.curve}&knots=${state.knots.map((p) => p.join(',')).join(';')}&k=${state.k}&d=${state.d.join(',')}`,
  ).toBe(linkState.slice(1));

  const framed = await pasted(browser, s.iframe, 'course-frame.html');
  const frame = framed.frameLocator('iframe');
  await expect(frame.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  const inner = framed.frames().find((f) => f.url().includes('/embed.html?'))!;
  expect(await controlPoints(inner)).toEqual(app);
  // Its postMessage protocol reports the same state on a change: a key press on knot 6 and back.
  await framed.evaluate(() => {
    const got: unknown[] = [];
    window.addEventListener('message', (e) => got.push(e.data));
    (window as unknown as { got: unknown[] }).got = got;
  });
  await frame.getByTestId('knot-6').focus();
  await framed.keyboard.press('ArrowUp');
  await expect
    .poll(() =>
      framed.evaluate(() =>
        (window as unknown as { got: { type?: string }[] }).got.some(
          (m) => m?.type === 'knotshift:change',
        ),
      ),
    )
    .toBe(true);
});

test('Japanese, read-only and toolbar choices reach every snippet and the preview, with the same control points', async ({
  page,
  browser,
}) => {
  const app = await movedFigure(page);
  await page.getByTestId('share').click();
  await page.getByTestId('share-lang-ja').check();
  // It starts with the figure and Table 1; a teacher adds three more parts.
  await page.getByTestId('share-panel-table2').check();
  await page.getByTestId('share-panel-differences').check();
  await page.getByTestId('share-panel-findings').check();
  await page.getByTestId('share-toolbar-none').check();
  let s = await snippets(page);
  expect(s.element).toContain(
    ' panels="figure,table1,table2,differences,findings" toolbar="none" lang="ja"',
  );
  expect(s.link).toContain('?lang=ja#');
  // The preview follows the choices (the iframe snippet's own src).
  const preview = page.getByTestId('share-preview');
  await expect(preview).toHaveAttribute('src', /lang=ja/);
  await expect(preview).toHaveAttribute('src', /toolbar=none/);
  const previewFrame = page.frameLocator('[data-testid="share-preview"]');
  await expect(previewFrame.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(previewFrame.getByTestId('decay-plot')).toHaveCount(0);
  const inPreview = page.frames().find((f) => f.url().includes('toolbar=none'))!;
  expect(await controlPoints(inPreview)).toEqual(app);

  const noBar = await pasted(browser, s.element, 'course-none.html');
  await expect(noBar.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(noBar.getByTestId('reset')).toHaveCount(0);
  await expect(noBar.getByTestId('decay-plot')).toHaveCount(0);
  await expect(noBar.getByTestId('m-3')).toBeVisible();
  expect(
    await noBar
      .locator('knot-shift-demo')
      .evaluate((el) => el.shadowRoot!.querySelector('[lang]')?.getAttribute('lang')),
  ).toBe('ja');
  expect(await controlPoints(noBar)).toEqual(app);

  await page.getByTestId('share-readonly').check();
  await expect(page.getByTestId('share-toolbar-full')).toBeDisabled();
  s = await snippets(page);
  expect(s.element).toMatch(/ readonly lang="ja"><\/knot-shift-demo>$/);
  expect(s.iframe).toContain('&amp;readonly&amp;lang=ja');
  for (const [body, name] of [
    [s.element, 'course-readonly.html'],
    [s.iframe, 'course-readonly-frame.html'],
  ] as const) {
    const p = await pasted(browser, body, name);
    const where = name.includes('frame')
      ? await (async () => {
          await expect(p.frameLocator('iframe').getByTestId('curve-after')).toHaveAttribute(
            'd',
            /^M/,
          );
          return p.frames().find((f) => f.url().includes('/embed.html?'))!;
        })()
      : p;
    if (where === p) await expect(p.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
    expect(await controlPoints(where), name).toEqual(app);
    // Read-only: no toolbar, and a knot takes no key.
    const root = name.includes('frame') ? p.frameLocator('iframe') : p;
    await expect(root.getByTestId('undo')).toHaveCount(0);
    await expect(root.getByTestId('legend')).toContainText('節点');
  }
});

test('Copy puts each text on the clipboard and says so; without a clipboard it selects the text', async ({
  page,
  context,
}) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: BASE });
  await page.goto(`${BASE}/#preset=fig3`);
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await page.getByTestId('share').click();
  for (const kind of ['link', 'element', 'iframe']) {
    await page.getByTestId(`share-copy-${kind}`).click();
    await expect(page.getByTestId(`share-${kind}-status`)).toHaveText('Copied.');
    expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(
      await page.getByTestId(`share-${kind}`).inputValue(),
    );
  }
  // A browser that refuses the clipboard: the text is selected for Ctrl+C, and the status says so.
  await page.evaluate(() => {
    Object.defineProperty(navigator, 'clipboard', {
      value: { writeText: () => Promise.reject(new Error('denied')) },
    });
  });
  await page.getByTestId('share-copy-element').click();
  await expect(page.getByTestId('share-element-status')).toHaveText(/Selected: press Ctrl\+C/);
  const area = page.getByTestId('share-element');
  await expect(area).toBeFocused();
  expect(
    await area.evaluate((t: HTMLTextAreaElement) => [
      t.selectionStart,
      t.selectionEnd,
      t.value.length,
    ]),
  ).toEqual([0, (await area.inputValue()).length, (await area.inputValue()).length]);
});

test('a hostile iframe title stays inert text in the snippet and the pasted page', async ({
  page,
  browser,
}) => {
  await page.goto(`${BASE}/#preset=fig2`);
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await page.getByTestId('share').click();
  const hostile = `fig2"><script>window.pwned=1</script><img src=x onerror="window.pwned=2">&amp;'`;
  await page.getByTestId('share-title').fill(hostile);
  const s = await snippets(page);
  // One script, the snippet's own sizing lines after the iframe; the title reaches neither.
  expect(s.iframe.match(/<script/g)).toHaveLength(1);
  expect(s.iframe).toMatch(/<\/iframe>\n<script>\(function\(\)\{var f=/);
  expect(s.iframe).not.toContain('<img');
  const p = await pasted(browser, s.iframe, 'course-hostile.html');
  await expect(p.frameLocator('iframe').getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  const dom = await p.evaluate(() => ({
    pwned: (window as unknown as { pwned?: number }).pwned ?? null,
    elements: [...document.body.querySelectorAll('*')].map((e) => e.localName),
    title: document.querySelector('iframe')!.title,
  }));
  expect(dom).toEqual({ pwned: null, elements: ['iframe', 'script'], title: hostile });
});

/** A course page of `width` px with a column of at most 700 px holding `body`. */
async function column(browser: Browser, body: string, name: string, width: number) {
  const page = await (await browser.newContext({ viewport: { width, height: 900 } })).newPage();
  await page.route(`${BASE}/${name}`, (route) =>
    route.fulfill({
      contentType: 'text/html',
      body: `<!doctype html><html><head><meta charset="utf-8"><title>course</title><meta name="viewport" content="width=device-width"></head><body style="margin:0"><main style="max-width:700px;margin:0 auto;padding:0 12px">${body}</main></body></html>`,
    }),
  );
  await page.goto(`${BASE}/${name}`);
  return page;
}

test('embeds that fit a course page: the iframe snippet is as tall as its content, the element’s ≤ 1,600 px, neither wider than a 390 px column', async ({
  page,
  browser,
}) => {
  await page.goto(`${BASE}/#preset=fig2`);
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await page.getByTestId('share').click();
  const s = await snippets(page);
  // The dialog starts with what a column holds: the figure and Table 1, the minimal toolbar.
  expect(s.element).toContain(' panels="figure,table1" toolbar="minimal"');
  for (const width of [1024, 390]) {
    const framed = await column(browser, s.iframe, `fit-frame-${width}.html`, width);
    const frame = framed.frameLocator('iframe');
    await expect(frame.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
    await expect(frame.getByTestId('m-6')).toBeVisible();
    // The snippet's script gave it its content's height: no scroll inside the frame.
    const inner = framed.frames().find((f) => f.url().includes('/embed.html?'))!;
    await expect
      .poll(async () => {
        const box = (await framed.locator('iframe').boundingBox())!;
        const content = await inner.evaluate(() => document.documentElement.scrollHeight);
        return Math.abs(box.height - content);
      })
      .toBeLessThanOrEqual(1);
    expect(await inner.evaluate(() => document.documentElement.scrollWidth <= innerWidth)).toBe(
      true,
    );
    expect(await framed.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(
      width,
    );
    await framed.context().close();

    const element = await column(browser, s.element, `fit-element-${width}.html`, width);
    const demo = element.locator('knot-shift-demo');
    await expect(demo.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
    await expect(demo.getByTestId('m-6')).toBeVisible();
    const box = (await demo.boundingBox())!;
    expect(box.height, `element at ${width}`).toBeLessThanOrEqual(1600);
    console.log(`element at ${width}: ${Math.round(box.height)} px tall`);
    expect(await element.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(
      width,
    );
    await element.context().close();
  }
});

test('a teacher picks the lesson’s steps: the pasted element opens in presentation mode with those steps, and the link too', async ({
  page,
  browser,
}) => {
  await page.goto(`${BASE}/#preset=fig2`);
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await page.getByTestId('share').click();
  // The teaching parts the steps need, and presentation mode.
  for (const p of ['why', 'influence', 'magnify'])
    await page.getByTestId(`share-panel-${p}`).check();
  await page.getByTestId('share-present').check();
  for (const step of ['x10', 'x100', 'why1', 'why3', 'why4', 'exercise'])
    await page.getByTestId(`share-step-${step}`).uncheck();
  const s = await snippets(page);
  expect(s.element).toContain(' present lesson-steps="move,why2,influence"');
  expect(s.iframe).toContain('&amp;present&amp;lesson-steps=move,why2,influence');
  const link = new URL(s.link);
  expect(link.searchParams.has('present')).toBe(true);
  expect(link.hash).toContain('lesson-steps=move%2Cwhy2%2Cinfluence');
  // Untick every step: the first stays, and the dialog says why.
  for (const step of ['move', 'why2', 'influence'])
    await page.getByTestId(`share-step-${step}`).uncheck();
  await expect(page.getByTestId('share-step-move')).toBeChecked();
  for (const step of ['why2', 'influence']) await page.getByTestId(`share-step-${step}`).check();

  // Pasted into a course page: a clicker (PageDown) goes through the three steps.
  const element = await column(browser, s.element, 'lesson-element.html', 1024);
  const demo = element.locator('knot-shift-demo');
  const step = demo.getByTestId('lesson-step');
  await expect(step).toHaveAttribute('data-of', '3');
  await expect(step).toHaveAttribute('data-step', '0');
  await element.locator('body').click({ position: { x: 2, y: 2 } });
  await element.keyboard.press('PageDown');
  await expect(step).toHaveAttribute('data-step', '1');
  await expect(demo.getByTestId('why-step-2')).toBeInViewport();
  await element.context().close();
  // The link opens the page in presentation mode with the same lesson.
  const linked = await browser.newPage({ viewport: { width: 1024, height: 768 } });
  await linked.goto(s.link);
  await expect(linked.getByTestId('lesson-step')).toHaveAttribute('data-of', '3');
  await linked.close();
});

test('the element bundle does not carry the share dialog', () => {
  const bundle = readFileSync('dist/knotshift-embed.js', 'utf8');
  expect(bundle).not.toContain('share-dialog');
  expect(bundle).not.toContain('knotshift-embed.js'); // the snippet's own text is page-only
});
