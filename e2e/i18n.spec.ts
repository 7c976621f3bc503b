import AxeBuilder from '@axe-core/playwright';
import { expect, type Locator, type Page, test } from '@playwright/test';
import { PREVIEW_PORT } from '../playwright.config.ts';
import { en } from '../src/i18n/en.ts';
import { enParts } from '../src/i18n/parts/en.ts';

const { controls: CONTROLS, figure: FIGURE, legend: LEGEND } = en;
const { decayPlot: DECAY, tables: TABLES } = enParts;

import { points, tool } from './helpers.ts';

const JAPANESE = /[\u3000-\u30ff\u3400-\u9fff\uff01-\uff5e]/;

/**
 * English sentences and labels of a few modules that a Japanese page must not show. The findings
 * and errata panels import the build-time MathML table, which Playwright cannot load: their
 * English headings are written out here.
 */
const ENGLISH = [
  // A name (Catmull–Rom) reads the same in both languages.
  ...Object.values(CONTROLS).filter(
    (v): v is string => typeof v === 'string' && v !== CONTROLS.compare,
  ),
  ...Object.values(LEGEND).filter((v): v is string => typeof v === 'string'),
  LEGEND.qLabel([]),
  FIGURE.title,
  TABLES.empty,
  TABLES.noPaper,
  ...TABLES.head1.slice(1),
  DECAY.xTitle,
  DECAY.exact,
  DECAY.empty,
  'What the paper found',
  'See the erratum.',
  'Errata: each printed formula',
  'Each check recomputes',
  'misprint',
  'printed off by',
  'Knot 6 moved',
];

/** What of `ENGLISH` the text shows, and any run of three English words (a sentence left over). */
function englishIn(text: string): string[] {
  const found = ENGLISH.filter((s) => text.includes(s));
  const runs = text.match(/\b[A-Za-z]{2,}[ ,]+[a-z]{2,}[ ,]+[a-z]{2,}\b/g) ?? [];
  return [...found, ...runs];
}

/** Switches the teaching page to Japanese and waits for the re-mounted figure. */
async function toJapanese(page: Page): Promise<void> {
  await page.getByTestId('lang-ja').click();
  await expect(page.locator('html')).toHaveAttribute('lang', 'ja');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
}

test('the teaching page switched to 日本語 speaks Japanese everywhere, the figure unchanged', async ({
  page,
}) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('commit')).toHaveText(CONTROLS.commit);
  const knots = await points(page, 'knot-');
  await toJapanese(page);
  expect(await points(page, 'knot-')).toEqual(knots);
  await expect(page.getByTestId('lang-ja')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.getByTestId('preset')).toHaveValue('fig2'); // the menu keeps its choice

  // Toolbar, table captions, legend, findings.
  await expect(page.getByTestId('commit')).toHaveText('この移動を残す');
  await expect(page.getByTestId('reset')).toHaveText('リセット');
  await expect(page.getByTestId('undo')).toHaveText('元に戻す');
  await expect(page.getByTestId('add-knot')).toHaveText('節点を追加');
  await expect(page.getByTestId('preset').locator('option[value="fig2"]')).toHaveText(/^図2/);
  await expect(page.locator('.ks-table caption').nth(0)).toHaveText(/^表1 — ΔQᵢ = mᵢ ΔPₖ（開曲線/);
  await expect(page.locator('.ks-table caption').nth(1)).toHaveText(
    /^表2 — 曲線セグメントの相違量/,
  );
  await expect(page.getByTestId('legend')).toContainText('移動前の制御点');
  await expect(page.getByTestId('finding-centre')).toContainText('ほぼ √3');
  await expect(page.getByTestId('finding-falloff')).toContainText('三つ目の曲線セグメント');

  // Errata: their texts, and the checks once the panel is in view.
  const errata = page.getByTestId('errata-panel');
  await errata.scrollIntoViewIfNeeded();
  await expect(errata.locator('h2')).toHaveText(/^正誤表/);
  await expect(page.getByTestId('erratum-eq19-factor')).toContainText('式(19)');
  await expect(page.getByTestId('erratum-eq7-exponent').locator('.ks-erratum-check')).toContainText(
    '印刷の誤差',
  );

  // The aria-live announcement after a keyboard move.
  await page.getByTestId('knot-6').focus();
  await page.keyboard.press('ArrowUp');
  await expect(page.getByTestId('announce')).toContainText('節点 6 が 15.00 単位移動し');
  await expect(page.getByTestId('knot-6')).toHaveAttribute('aria-label', /^節点 P6、x /);

  // A message from the controller: the edit keeps the move in progress, and says so.
  await (await tool(page, 'add-knot')).click();
  await expect(page.getByTestId('status')).toHaveText(
    '節点 6 の移動 (0, 15) を確定し、新しい「移動前」にしました。「元に戻す」で戻せます。節点 7 を追加しました。',
  );

  // The rendered text (what a person sees), not textContent, which holds hidden nodes too.
  const text = await page.locator('body').innerText();
  expect(englishIn(text)).toEqual([]);
  expect(text).toMatch(JAPANESE);
  expect(errors).toEqual([]);
});

test('the language is kept in the query: a reload stays Japanese, EN switches back', async ({
  page,
}) => {
  await page.goto('/#preset=fig3');
  await toJapanese(page);
  expect(new URL(page.url()).searchParams.get('lang')).toBe('ja');
  expect(page.url()).toContain('#preset=fig3');
  await page.reload();
  await expect(page.getByTestId('commit')).toHaveText('この移動を残す');
  await expect(page).toHaveTitle(/一様3次Bスプライン/);
  await page.getByTestId('lang-en').click();
  await expect(page.locator('html')).toHaveAttribute('lang', 'en');
  await expect(page.getByTestId('commit')).toHaveText(CONTROLS.commit);
  await expect(page.getByTestId('figure')).toHaveAttribute('aria-label', FIGURE.title);
});

test('the Japanese page has no serious or critical accessibility violation', async ({ page }) => {
  await page.goto('/?lang=ja#preset=fig3');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  // The parts below the figure draw in the tasks after it (issue 23): the whole page.
  await expect(page.locator('.ks-app:not([data-parts-drawn])')).toHaveCount(0);
  const results = await new AxeBuilder({ page }).analyze();
  const bad = results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
  expect(bad.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`)).toEqual(
    [],
  );
});

test('a bad link is explained in Japanese, with the link syntax kept as typed', async ({
  page,
}) => {
  await page.goto('/?lang=ja#curve=open&knots=1,2;3,nope&k=1');
  await expect(page.getByTestId('alert')).toHaveText(
    'このリンクは読み込めませんでした：節点 2 は "x,y" の形の2つの有限な数で指定してください（指定値は "3,nope"）。代わりに図2を表示します。',
  );
  await expect(page.locator('g.ks-knot')).toHaveCount(11);
});

/** The visible text of one element on the course page (inside its shadow root). */
const textOf = (widget: Locator) => widget.locator('.ks-app').innerText();

test('course.html: the lang="ja" element is Japanese, the lang="en" one English', async ({
  page,
}) => {
  await page.goto(`http://127.0.0.1:${PREVIEW_PORT}/course.html`);
  const ja = page.locator('#demo-ja');
  const en = page.locator('#demo-en');
  await expect(ja.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(en.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await expect(ja.getByTestId('commit')).toHaveText('この移動を残す');
  await expect(ja.locator('.ks-table caption')).toHaveText(/^表1 — ΔQᵢ = mᵢ ΔPₖ（閉曲線/);
  await expect(ja.getByTestId('findings-panel').locator('h2')).toHaveText(/^論文の結論/);
  await expect(ja.locator('.ks-app')).toHaveAttribute('lang', 'ja');
  await expect(en.getByTestId('commit')).toHaveText(CONTROLS.commit);
  await expect(en.locator('.ks-table caption').first()).toHaveText(/^Table 1/);
  await expect(en.locator('.ks-app')).toHaveAttribute('lang', 'en');
  await ja.getByTestId('knot-6').focus();
  await page.keyboard.press('ArrowLeft');
  await expect(ja.getByTestId('announce')).toContainText('節点 6 が');
  expect(englishIn(await textOf(ja))).toEqual([]);
  expect(await textOf(en)).not.toMatch(JAPANESE);
  // Changing lang re-mounts the element in the other language with the same figure.
  await page.evaluate(() => document.getElementById('demo-en')!.setAttribute('lang', 'ja'));
  await expect(en.getByTestId('commit')).toHaveText('この移動を残す');
});
