import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { expect, type Page, test } from '@playwright/test';
import { csvParse } from 'd3-dsv';
import { mouseDrag, settle, tool } from './helpers.ts';

/** Clicks an export button and returns the downloaded file's name and bytes. */
async function save(page: Page, testid: string): Promise<{ name: string; bytes: Buffer }> {
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    tool(page, testid).then((b) => b.click()),
  ]);
  return { name: download.suggestedFilename(), bytes: readFileSync((await download.path())!) };
}

/** Every element of an SVG document as "tag attr=value …", parsed by the browser's DOMParser. */
async function elements(page: Page, svg: string): Promise<string[]> {
  return page.evaluate((text) => {
    const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
    if (doc.querySelector('parsererror')) return ['parsererror'];
    return [...doc.querySelectorAll('*')].map((el) =>
      [el.localName, ...[...el.attributes].map((a) => `${a.name}=${a.value}`)].join(' '),
    );
  }, svg);
}

/** What the figure shows, in model units: every knot and control point, before and after. */
async function figureState(page: Page): Promise<string[]> {
  return page.evaluate(() =>
    [...document.querySelectorAll('[data-testid^="knot-"], [data-testid^="ctrl-"]')].map((el) =>
      ['data-testid', 'data-x', 'data-y'].map((a) => el.getAttribute(a)).join(' '),
    ),
  );
}

test.beforeEach(async ({ page }) => {
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
});

test('the export buttons are at least 44 px tall', async ({ page }) => {
  for (const id of ['export-svg', 'export-png', 'export-csv', 'export-json', 'import-json']) {
    const box = await (await tool(page, id)).boundingBox();
    expect(box!.height, id).toBeGreaterThanOrEqual(44);
  }
});

test('Save SVG downloads a standalone SVG with the live curves and its markers', async ({
  page,
}) => {
  await page.getByTestId('show-arrows').check(); // the ΔQ arrows use the arrowhead marker too
  const { name, bytes } = await save(page, 'export-svg');
  expect(name).toBe('knotshift-figure.svg');
  const svg = bytes.toString('utf8');
  const list = await elements(page, svg);
  expect(list).not.toContain('parsererror');
  const before = await page.getByTestId('curve-before').getAttribute('d');
  const after = await page.getByTestId('curve-after').getAttribute('d');
  expect(list.some((e) => e.startsWith('path ') && e.includes(`d=${before} `))).toBe(true);
  expect(list.some((e) => e.startsWith('path ') && e.includes(`d=${after} `))).toBe(true);
  expect(svg).not.toMatch(/data-|var\(|class=|tabindex|role=|aria-|<style/);
  const ids = new Set([...svg.matchAll(/\bid="([^"]+)"/g)].map((m) => m[1]));
  const refs = [...svg.matchAll(/url\(#([^)]+)\)/g)].map((m) => m[1]);
  expect(refs.length).toBeGreaterThan(1);
  for (const r of refs) expect(ids.has(r), `marker #${r}`).toBe(true);
  expect(svg).toContain('#curve=open&amp;knots=');
});

for (const preset of ['fig2', 'fig3']) {
  test(`the page exports the same SVG as \`knotshift figure --preset ${preset}\``, async ({
    page,
  }) => {
    await page.goto(`/#preset=${preset}`);
    // The CLI draws 720 px wide: give the page's figure the same width (CSSOM, allowed by a CSP).
    await page.evaluate(() => {
      document.querySelector<HTMLElement>('.ks-figure-box')!.style.width = '720px';
    });
    await expect(page.getByTestId('figure')).toHaveAttribute('width', '720');
    // The teaching page's segment labels (issue 12, its own layer; Save SVG draws what is shown)
    // are not the widget's figure, which is what the CLI draws: out of sight here, so out of it.
    await page.evaluate(() => {
      const sheet = new CSSStyleSheet();
      sheet.replaceSync('.ks-seg-labels { visibility: hidden; }');
      document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];
    });
    const browser = (await save(page, 'export-svg')).bytes.toString('utf8');
    const cli = spawnSync(
      'npm',
      [
        'run',
        '--silent',
        'knotshift',
        '--',
        'figure',
        '--preset',
        preset,
        '--format',
        'svg',
        '--legend',
      ],
      { encoding: 'utf8' },
    );
    expect(cli.status, cli.stderr).toBe(0);
    // Same elements, coordinates and inlined styles: FIGURE_STYLE agrees with the live CSS (the
    // key's swatches included).
    expect(await elements(page, browser)).toEqual(await elements(page, cli.stdout));
  });
}

test('Save PNG downloads a PNG twice the SVG size (the figure and its key), with the figure drawn', async ({
  page,
}) => {
  const width = Number(await page.getByTestId('figure').getAttribute('width'));
  const height = Number(await page.getByTestId('figure').getAttribute('height'));
  const svgHeight = Number(
    /<svg [^>]*height="(\d+)"/.exec((await save(page, 'export-svg')).bytes.toString('utf8'))![1],
  );
  const key = svgHeight - height; // the key drawn under the figure
  expect(key).toBeGreaterThan(60);
  const { name, bytes } = await save(page, 'export-png');
  expect(name).toBe('knotshift-figure.png');
  expect([...bytes.subarray(0, 8)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  expect(bytes.subarray(12, 16).toString('latin1')).toBe('IHDR');
  expect([bytes.readUInt32BE(16), bytes.readUInt32BE(20)]).toEqual([2 * width, 2 * (height + key)]);
  // A caption of two lines makes it taller still, by the caption's lines.
  await (await tool(page, 'export-caption')).fill('Figure 1.\nThe second line.');
  const captioned = await save(page, 'export-png');
  expect(captioned.bytes.readUInt32BE(20)).toBe(2 * (height + key + 8 + 2 * 19));
  // Not a blank canvas: a fair share of the pixels is ink.
  const inked = await page.evaluate(async (b64) => {
    const blob = await (await fetch(`data:image/png;base64,${b64}`)).blob();
    const bitmap = await createImageBitmap(blob);
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const ctx = canvas.getContext('2d')!;
    ctx.drawImage(bitmap, 0, 0);
    const px = ctx.getImageData(0, 0, bitmap.width, bitmap.height).data;
    let dark = 0;
    for (let i = 0; i < px.length; i += 4) if (px[i]! + px[i + 1]! + px[i + 2]! < 384) dark++;
    return dark / (px.length / 4);
  }, bytes.toString('base64'));
  expect(inked).toBeGreaterThan(0.005);
});

test('Save SVG carries the legend’s entries and colours and the caption typed, escaped', async ({
  page,
}) => {
  const caption = 'Figure 1: "moving P6" <b>&</b> its control point\n図１、節点 P6 の移動。';
  await (await tool(page, 'export-caption')).fill(caption);
  const svg = (await save(page, 'export-svg')).bytes.toString('utf8');
  const parsed = await page.evaluate((text) => {
    const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
    const words = (sel: string) =>
      [...doc.querySelectorAll(`${sel} text`)].map((t) => t.textContent ?? '');
    return {
      error: !!doc.querySelector('parsererror'),
      key: words('#ks-export-legend'),
      caption: words('#ks-export-caption'),
      // The classes' bands (the cores are paper).
      fills: [...doc.querySelectorAll('#ks-export-legend rect')]
        .map((r) => r.getAttribute('fill'))
        .filter((f) => f !== '#ffffff'),
      elements: doc.querySelectorAll('b, script').length,
    };
  }, svg);
  expect(parsed.error).toBe(false);
  expect(parsed.elements).toBe(0);
  expect(svg).toContain('&lt;b&gt;&amp;&lt;/b&gt;');
  expect(parsed.caption).toEqual(caption.split('\n'));
  // The legend panel's own entries and band colours, whatever they are.
  const panel = await page.evaluate(() => ({
    words: [...document.querySelectorAll('[data-testid="legend"] li > span')].map(
      (s) => s.textContent ?? '',
    ),
    fills: [...document.querySelectorAll('[data-testid^="legend-band-"]')].map((r) => {
      const [red, green, blue] = getComputedStyle(r).fill.match(/\d+/g)!.map(Number);
      return `#${[red, green, blue].map((v) => v!.toString(16).padStart(2, '0')).join('')}`;
    }),
  }));
  expect(panel.words.length).toBeGreaterThan(5);
  for (const w of panel.words.slice(0, -1)) expect(parsed.key).toContain(w);
  expect(parsed.key.join(' ')).toContain(panel.words.at(-1)!.split(' ').slice(0, 3).join(' '));
  expect(parsed.fills).toEqual(panel.fills);
});

test('Save tables downloads CSV with the tables’ numbers in full precision', async ({ page }) => {
  const { name, bytes } = await save(page, 'export-csv');
  expect(name).toBe('knotshift-tables.csv');
  const rows = csvParse(bytes.toString('utf8'));
  expect(rows.columns).toEqual([
    'table',
    'i',
    'exact',
    'printed',
    'paper',
    'measured',
    'from_printed',
    'catmull_rom',
  ]);
  const shown = await page.evaluate(() =>
    [...document.querySelectorAll('tr[data-testid^="m-"], tr[data-testid^="D-"]')].map((r) => ({
      id: r.getAttribute('data-testid')!,
      exact: r.getAttribute('data-exact')!,
      printed: r.getAttribute('data-printed')!,
      paper: r.getAttribute('data-paper')!,
      fromPrinted: r.getAttribute('data-from-printed'),
    })),
  );
  expect(shown.length).toBe(13 + 10);
  for (const s of shown) {
    const row = rows.find((r) => `${r.table}-${r.i}` === s.id);
    expect(row, s.id).toBeDefined();
    expect([row!.exact, row!.printed, row!.paper], s.id).toEqual([s.exact, s.printed, s.paper]);
    if (s.id.startsWith('D-')) expect(row!.from_printed, s.id).toBe(s.fromPrinted);
  }
});

test('Save state and Load state restore the figure; a broken file changes nothing', async ({
  page,
}) => {
  await mouseDrag(page, 4, 30, -40);
  await settle(page);
  const saved = await figureState(page);
  const link = new URL(page.url()).hash;
  const { name, bytes } = await save(page, 'export-json');
  expect(name).toBe('knotshift-state.json');
  expect(JSON.parse(bytes.toString('utf8'))).toMatchObject({ format: 'knotshift-state', k: 4 });

  await page.getByTestId('preset').selectOption('fig3');
  await expect(page.locator('[data-testid^="knot-"]')).toHaveCount(12);
  const [chooser] = await Promise.all([
    page.waitForEvent('filechooser'),
    (await tool(page, 'import-json')).click(),
  ]);
  await chooser.setFiles({
    name: 'knotshift-state.json',
    mimeType: 'application/json',
    buffer: bytes,
  });
  await expect(page.locator('[data-testid^="knot-"]')).toHaveCount(11);
  expect(await figureState(page)).toEqual(saved);
  expect(new URL(page.url()).hash).toBe(link);

  const broken =
    '{"format": "knotshift-state", "version": 1, "curve": "open", "knots": [[0, 0], [10, "NaN"]]}';
  await page.getByTestId('import-json-file').setInputFiles({
    name: 'broken.json',
    mimeType: 'application/json',
    buffer: Buffer.from(broken),
  });
  await expect(page.getByTestId('alert')).toContainText('NaN');
  expect(await figureState(page)).toEqual(saved);
  expect(new URL(page.url()).hash).toBe(link);
});

test('print: no toolbar, black and white, figure and tables on the first A4 page', async ({
  page,
}) => {
  await page.setViewportSize({ width: 703, height: 1032 }); // A4 less 12 mm margins, at 96 dpi
  await page.emulateMedia({ media: 'print' });
  await expect(page.getByTestId('export-svg')).toBeHidden();
  await expect(page.getByTestId('preset')).toBeHidden();
  const look = await page.evaluate(() => {
    const cs = (sel: string) => getComputedStyle(document.querySelector(sel)!);
    const main = document.querySelector('.ks-main')!.getBoundingClientRect();
    return {
      before: [cs('.ks-curve-before').stroke, cs('.ks-curve-before').strokeDasharray],
      after: [cs('.ks-curve-after').stroke, cs('.ks-curve-after').strokeDasharray],
      mark: cs('.ks-marks-after').filter,
      bands: cs('.ks-bands').filter,
      lower: cs('.ks-lower').breakBefore,
      bottom: main.bottom + window.scrollY,
    };
  });
  expect(look.before).toEqual(['rgb(0, 0, 0)', 'none']);
  expect(look.after[0]).toBe('rgb(0, 0, 0)');
  expect(look.after[1]).not.toBe('none');
  // The + marks keep their encoding class, in greys (cividis's lightness falls monotonically).
  expect(look.mark).toBe('grayscale(1)');
  expect(look.bands).toBe('grayscale(1)');
  expect(look.lower).toBe('page');
  expect(look.bottom).toBeLessThanOrEqual(1032);
});
