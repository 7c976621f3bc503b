// Issue 25, items 22 and 23: what a person enters that cannot be kept is refused or left out
// where it is entered, in one sentence, and what is written from it still opens.
import { readFileSync } from 'node:fs';
import { expect, type Page, test } from '@playwright/test';
import { figureSvg } from '../src/cli/figure.ts';
import { stateToJson } from '../src/formats/stateFile.ts';
import { presetState } from '../src/model/presets.ts';
import { tool } from './helpers.ts';

/** Clicks an export button and returns the downloaded file's bytes. */
async function save(page: Page, testid: string): Promise<Buffer> {
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    tool(page, testid).then((b) => b.click()),
  ]);
  return readFileSync((await download.path())!);
}

/** Chromium's XML parser on `text`: its error, or null when the document is well-formed. */
async function xmlError(page: Page, text: string): Promise<string | null> {
  return page.evaluate((t) => {
    const doc = new DOMParser().parseFromString(t, 'image/svg+xml');
    return doc.querySelector('parsererror')?.textContent ?? null;
  }, text);
}

/** Every class of code point XML 1.0 forbids, each code point of the small ones. */
const FORBIDDEN = [
  ...Array.from({ length: 9 }, (_, i) => String.fromCharCode(i)),
  '\u000b',
  '\u000c',
  ...Array.from({ length: 18 }, (_, i) => String.fromCharCode(0xe + i)),
  '\ufffe',
  '\uffff',
  '\ud800',
  '\udbff',
  '\udc00',
  '\udfff',
];

test.beforeEach(async ({ page }) => {
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
});

test('the caption field refuses a control character with its sentence, and Save SVG opens', async ({
  page,
}) => {
  const field = await tool(page, 'export-caption');
  await field.fill('Figure\u0001 1\u001b');
  await expect(page.getByTestId('alert')).toHaveText(
    'A caption cannot hold the character U+0001 (XML forbids it, so an SVG file with it would not open); it was left out.',
  );
  await expect(field).toHaveValue('Figure 1');
  const svg = (await save(page, 'export-svg')).toString('utf8');
  expect(await xmlError(page, svg)).toBeNull();
  expect(svg).toContain('>Figure 1</text>');
});

test('an SVG holding any code point XML forbids is dropped of it, and Chromium’s parser opens it', async ({
  page,
}) => {
  // The parser is a real one: the same characters written as they were do not open. (A lone
  // surrogate in a string handed to DOMParser becomes U+FFFD on the way in, so it is no test of
  // the parser; a file written as UTF-8 gets the same replacement, and the writer drops it.)
  for (const ch of ['\u0001', '\u001b', '\ufffe', '\uffff']) {
    const raw = `<svg xmlns="http://www.w3.org/2000/svg"><text>a${ch}b</text></svg>`;
    expect(await xmlError(page, raw), `U+${ch.charCodeAt(0).toString(16)}`).not.toBeNull();
  }
  const caption = FORBIDDEN.map((ch, i) => `c${i}${ch}`).join(' ');
  const svg = figureSvg(presetState('fig2')!, 720, { legend: true, caption });
  expect(await xmlError(page, svg)).toBeNull();
});

test('Save PNG draws a caption set with a control character around the field', async ({ page }) => {
  // A host's script that sets the field's value fires no input event: the writer drops it.
  await page.getByTestId('export-caption').evaluate((el) => {
    (el as HTMLTextAreaElement).value = 'Figure\u0001 1\ufffe';
  });
  const png = await save(page, 'export-png');
  expect(png.subarray(1, 4).toString('latin1')).toBe('PNG');
  await expect(page.getByTestId('alert')).toHaveText('');
});

test('a state file of a closed curve with an end condition loads without it, saying so', async ({
  page,
}) => {
  const text = stateToJson(presetState('fig3')!).replace('"end": "paper"', '"end": "natural"');
  await page.getByTestId('import-json-file').setInputFiles({
    name: 'closed-natural.json',
    mimeType: 'application/json',
    buffer: Buffer.from(text),
  });
  // The export code is a chunk fetched on its first use (the dev server transforms it then).
  await expect(page.getByTestId('knot-0')).toBeVisible({ timeout: 20_000 }); // Fig. 3: P₀
  await expect(page.getByTestId('alert')).toHaveText(
    'The file’s end condition "natural" was left out: an end condition applies to open curves only.',
  );
  // Dropped, not kept: the address holds no end, and Save state writes the paper's.
  await expect.poll(() => page.evaluate(() => location.hash)).not.toContain('end=');
  const saved = (await save(page, 'export-json')).toString('utf8');
  expect(saved).toContain('"end": "paper"');
});
