import { expect, type Page, test } from '@playwright/test';

// Issue 22 §1: the figure stays in view while the parts that talk about it are read — beside
// them from 980 px (sticky in its own column), docked at the top on a phone. Each part is read
// from its top (scrolled to the screen's top) and to its end (its bottom at the screen's bottom).

const SIZES = [
  { name: 'projector', width: 1024, height: 768 },
  { name: 'phone', width: 390, height: 844 },
] as const;

/** A part by test id, or by its slot's name (`part=`) for the tables, which have no test id. */
const part = (page: Page, target: string) =>
  target.startsWith('table') ? page.locator(`[part="${target}"]`) : page.getByTestId(target);

/** How much of the figure's box is on screen: the share of its height, and the pixels. */
async function inView(page: Page) {
  return page.getByTestId('figure').evaluate((svg) => {
    const box = svg.getBoundingClientRect();
    const seen = Math.min(box.bottom, innerHeight) - Math.max(box.top, 0);
    return { share: Math.max(0, seen) / box.height, px: Math.max(0, seen) };
  });
}

/** Scrolls `target` so its top is at the screen's top ('start') or its end at the bottom ('end'). */
async function read(page: Page, target: string, block: 'start' | 'end') {
  await part(page, target).evaluate((el, block) => {
    el.scrollIntoView({ block, behavior: 'instant' as ScrollBehavior });
  }, block);
  // Parts off screen are laid out as they come into view (content-visibility): a reader who
  // jumps there sees them settle, so the scroll is asked again until the target stays put.
  let last = Number.NaN;
  for (let i = 0; i < 10; i++) {
    await page.evaluate(
      () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))),
    );
    const y = await part(page, target).evaluate((el, block) => {
      el.scrollIntoView({ block, behavior: 'instant' as ScrollBehavior });
      return Math.round(el.getBoundingClientRect().top);
    }, block);
    if (y === last) return;
    last = y;
  }
}

const PARTS = [
  { what: 'why step 2', link: '#preset=fig2&step=2', target: 'why-step-2' },
  { what: 'the influence map', link: '#preset=fig2', target: 'influence-map' },
  { what: 'an exercise', link: '#preset=fig2&exercise=basics', target: 'exercise' },
  { what: 'Table 2', link: '#preset=fig2', target: 'table2' },
] as const;

for (const size of SIZES)
  for (const p of PARTS)
    test(`${size.name} ${size.width}×${size.height}: the figure stays in view while ${p.what} is read`, async ({
      page,
    }) => {
      await page.setViewportSize({ width: size.width, height: size.height });
      await page.goto(`/${p.link}`);
      await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
      await expect(part(page, p.target)).toBeAttached();
      for (const block of ['start', 'end'] as const) {
        await read(page, p.target, block);
        const seen = await inView(page);
        const where = `${p.what} read from its ${block}: ${JSON.stringify(seen)}`;
        if (size.name === 'projector') expect(seen.share, where).toBeGreaterThanOrEqual(0.6);
        else expect(seen.px, where).toBeGreaterThanOrEqual(160);
        // …and the part read is on screen too, beside or under the figure, not behind it.
        const [text, tall] = await part(page, p.target).evaluate((el, narrow) => {
          const r = el.getBoundingClientRect();
          const fig = document.querySelector('.ks-figure-box')!.getBoundingClientRect();
          const top = narrow ? Math.max(r.top, fig.bottom) : r.top;
          return [Math.min(r.bottom, innerHeight) - Math.max(top, 0), r.height];
        }, size.width < 640);
        expect(text, `${where}: the part's own visible height`).toBeGreaterThan(
          Math.min(100, tall - 1),
        );
      }
    });

test('the docked figure still takes a drag, and what is read does not move', async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await page.goto('/#preset=fig2&step=2');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  await read(page, 'why-step-2', 'start');
  const onScreen = () =>
    page.evaluate(() => [
      Math.round(document.querySelector('.ks-figure-box')!.getBoundingClientRect().top),
      Math.round(document.querySelector('[data-testid="why-step-2"]')!.getBoundingClientRect().top),
    ]);
  const seen0 = await onScreen();
  const dot = page.getByTestId('knot-4').locator('.ks-knot-dot');
  const box = (await dot.boundingBox())!;
  expect(box.y).toBeLessThan(320); // on the docked figure at the screen's top
  const before = Number(await page.getByTestId('knot-4').getAttribute('data-y'));
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  for (let s = 1; s <= 8; s++) await page.mouse.move(box.x + box.width / 2, box.y + 4 + s * 3);
  await page.mouse.up();
  await expect
    .poll(async () => Number(await page.getByTestId('knot-4').getAttribute('data-y')))
    .not.toBe(before);
  // What the reader sees stays put: the docked figure and the text under it (the sentence
  // above, off screen, may change its height: the page's scroll anchoring keeps the view).
  expect(await onScreen()).toEqual(seen0);
});

test('a course page: the element docks its figure on a phone while its table is read', async ({
  page,
}) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await page.goto('/embed.html?preset=fig2&panels=figure,table1,why');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  for (const target of ['table1', 'why-step-1']) {
    await read(page, target, 'start');
    expect((await inView(page)).px, target).toBeGreaterThanOrEqual(160);
  }
});

test('at a middle width (a tablet) the figure does not dock', async ({ page }) => {
  await page.setViewportSize({ width: 820, height: 1180 });
  await page.goto('/#preset=fig2&step=2');
  await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
  // 641–979 px: one column of parts under a figure as wide as it: the figure scrolls away
  // (docking a figure this tall would leave no room to read).
  await read(page, 'why-step-2', 'start');
  expect((await inView(page)).px).toBe(0);
});

test('the section nav jumps to each part, the figure in view beside it; in both languages', async ({
  page,
}) => {
  for (const [lang, size] of [
    ['en', SIZES[0]],
    ['ja', SIZES[1]],
  ] as const) {
    await page.setViewportSize({ width: size.width, height: size.height });
    await page.goto(`/?lang=${lang}#preset=fig2`);
    await expect(page.getByTestId('curve-after')).toHaveAttribute('d', /^M/);
    const nav = page.locator('nav.page-sections');
    await expect(nav.getByRole('button')).toHaveCount(6);
    for (const [id, target] of [
      ['why', '[part="why"]'],
      ['influence', '[part="influence"]'],
      ['exercise', '[part="exercise"]'],
      ['tables', '.ks-tables'],
      ['paper', '[part="findings"]'],
    ] as const) {
      await page.evaluate(() => scrollTo({ top: 0, behavior: 'instant' as ScrollBehavior }));
      await nav.getByTestId(`section-${id}`).click();
      await expect(page.locator(target)).toBeFocused();
      await expect(page.locator(target), `${lang} ${id}`).toBeInViewport();
      const seen = await inView(page);
      const where = `${lang} ${size.name}: ${id} ${JSON.stringify(seen)}`;
      if (size.name === 'projector') expect(seen.share, where).toBeGreaterThanOrEqual(0.6);
      else expect(seen.px, where).toBeGreaterThanOrEqual(160);
    }
  }
});
