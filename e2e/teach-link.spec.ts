import { expect, test } from '@playwright/test';
import { mouseDrag, settle } from './helpers.ts';

// The page's teaching keys (issue 12: step=, exercise=) beside the figure's in the address: the
// page rewrites the hash on every change, and must keep them; a bad one is said, nothing lost.

test('step= survives the page rewriting its address after a drag, and goes into the Share link', async ({
  page,
}) => {
  await page.goto('/#preset=fig2&step=2');
  await expect(page.getByTestId('knot-4')).toBeVisible();
  await expect(page.getByTestId('alert')).toHaveText('');
  const before = await page.getByTestId('knot-4').getAttribute('data-x');
  await mouseDrag(page, 4, 30, -20);
  await settle(page);
  await expect(page.getByTestId('knot-4')).not.toHaveAttribute('data-x', before!);
  // The figure's new state is in the hash, with the step after it.
  await expect
    .poll(() => page.evaluate(() => location.hash))
    .toMatch(/^#curve=open&knots=.*&k=4&d=[^&]+&step=2$/);
  await page.getByTestId('share').click();
  await expect(page.getByTestId('share-link')).toHaveValue(/#curve=open&knots=.*&step=2$/);
});

test('a link of teaching keys only opens the last figure or Fig. 2 with no complaint', async ({
  page,
}) => {
  await page.goto('/#step=1');
  await expect(page.getByTestId('knot-4')).toBeVisible();
  await expect(page.getByTestId('alert')).toHaveText('');
  // Nothing changed, so the address is left as the teacher wrote it; the first move writes the
  // figure in front of the step.
  expect(await page.evaluate(() => location.hash)).toBe('#step=1');
  await mouseDrag(page, 4, 20, 0);
  await expect.poll(() => page.evaluate(() => location.hash)).toMatch(/^#curve=.*&step=1$/);
});

test('a bad step is said in one sentence, the figure still opens, and the address drops it', async ({
  page,
}) => {
  await page.goto('/#preset=fig3&step=99');
  await expect(page.getByTestId('alert')).toContainText('“step=99” is not a step');
  await expect(page.getByTestId('knot-0')).toBeVisible(); // Fig. 3 is closed: P_0 exists
  await expect.poll(() => page.evaluate(() => location.hash)).not.toContain('step=');
  // In Japanese too.
  await page.goto('/?lang=ja#preset=fig3&exercise=nope');
  await expect(page.getByTestId('alert')).toContainText('演習セット「nope」はありません');
});

test('a hashchange of the teaching keys alone leaves the figure and its move as they are', async ({
  page,
}) => {
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('knot-4')).toBeVisible();
  await mouseDrag(page, 4, 25, 10);
  await settle(page);
  const moved = await page.getByTestId('knot-4').getAttribute('data-x');
  await page.evaluate(() => {
    location.hash = `${location.hash}&step=3`;
  });
  await settle(page);
  await expect(page.getByTestId('knot-4')).toHaveAttribute('data-x', moved!);
  await expect(page.getByTestId('alert')).toHaveText('');
  await page.evaluate(() => {
    location.hash = `${location.hash.replace(/&step=\d+/, '')}&step=x`;
  });
  await expect(page.getByTestId('alert')).toContainText('“step=x” is not a step');
  await expect(page.getByTestId('knot-4')).toHaveAttribute('data-x', moved!);
});

test('a hashchange to another exercise set shows that set’s first question, not the old figure', async ({
  page,
}) => {
  // From another figure, so the first question's load writes its own figure into the address.
  await page.goto('/#preset=fig3&exercise=basics');
  await expect(page.getByTestId('exercise-reveal')).toBeVisible();
  await expect(page.getByTestId('knot-0')).toHaveCount(0); // basics opens on open Fig. 2
  // The address holds the question's figure and the set; a teacher edits only the set.
  await expect
    .poll(() => page.evaluate(() => location.hash))
    .toMatch(/^#curve=open&knots=.*&exercise=basics$/);
  await page.evaluate(() => {
    location.hash = location.hash.replace('exercise=basics', 'exercise=closed');
  });
  // The closed set's first question is on a closed curve (it has P₀), and stays so.
  await expect(page.getByTestId('knot-0')).toBeVisible();
  await settle(page);
  await page.waitForTimeout(300);
  await expect(page.getByTestId('knot-0')).toBeVisible();
  await expect(page.getByTestId('alert')).toHaveText('');
});

test('a bad teaching key in a hashchange is said, and the figure keys beside it are still read', async ({
  page,
}) => {
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('knot-4')).toBeVisible();
  await page.evaluate(() => {
    location.hash = 'preset=fig3&step=0';
  });
  await expect(page.getByTestId('alert')).toContainText('“step=0” is not a step');
  await expect(page.getByTestId('knot-0')).toBeVisible(); // Fig. 3 (closed) was read
});

// Issue 25, item 23: bad teaching keys that said nothing.
test('a set given twice in a fresh profile starts the first and says so, after its question loads', async ({
  page,
}) => {
  await page.goto('/#exercise=basics&exercise=closed');
  await expect(page.getByTestId('exercise-reveal')).toBeVisible();
  await settle(page);
  await page.waitForTimeout(300);
  await expect(page.getByTestId('alert')).toContainText('The link gives “exercise” twice.');
  await expect(page.getByTestId('exercise')).toContainText('question 1 of');
  await expect(page.getByTestId('knot-0')).toHaveCount(0); // basics: an open curve
  // In Japanese too.
  await page.goto('/?lang=ja#exercise=basics&exercise=closed');
  await expect(page.getByTestId('exercise-reveal')).toBeVisible();
  await page.waitForTimeout(300);
  await expect(page.getByTestId('alert')).toContainText('リンクに「exercise」が2回あります。');
});

test('a hashchange that opens a set says that the broken figure keys beside it were not read', async ({
  page,
}) => {
  await page.goto('/#preset=fig2');
  await expect(page.getByTestId('exercise-start')).toBeVisible();
  await page.evaluate(() => {
    location.hash = 'curve=open&knots=1,1;2,x&exercise=closed';
  });
  // The closed set's first question: a closed curve, with P₀.
  await expect(page.getByTestId('knot-0')).toBeVisible();
  await expect(page.getByTestId('exercise-reveal')).toBeVisible();
  await expect(page.getByTestId('alert')).toHaveText(
    'The link’s figure could not be read: Knot 2 must be two finite numbers "x,y" (got "2,x"). The question’s own figure is shown.',
  );
});
