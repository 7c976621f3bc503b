// Issue 11, part 2 in the page: the end condition is state (link, menu, undo), the same move
// under another condition, every number from the model against its own oracle.
import { expect, test } from '@playwright/test';
import { knotAt, points, tool } from './helpers.ts';

test('a link with end=natural opens with Q₁ = P₁ and Qₙ₋₁ = Pₙ₋₁; the Ends menu says so', async ({
  page,
}) => {
  await page.goto('/#preset=fig2&end=natural');
  await expect(page.getByTestId('end')).toHaveValue('natural');
  const before = await points(page, 'ctrl-before-');
  const n = Math.max(...before.keys());
  // Natural ends: the second derivative is 0 at the end knots, so Q₁ = P₁ exactly.
  const p1 = [
    Number(await page.getByTestId('knot-1').getAttribute('data-x')),
    Number(await page.getByTestId('knot-1').getAttribute('data-y')),
  ];
  expect(before.get(1)).toEqual(p1);
  // Q₀ = 2Q₁ − Q₂ (the condition's own row).
  const [q0, q1, q2] = [before.get(0)!, before.get(1)!, before.get(2)!];
  expect(q0[0]).toBeCloseTo(2 * q1[0] - q2[0], 9);
  expect(q0[1]).toBeCloseTo(2 * q1[1] - q2[1], 9);
  expect(n).toBe(12);
});

test('switching Ends keeps the knots and the move, changes the control points, and is one undo step', async ({
  page,
}) => {
  await page.goto('/#preset=fig2');
  const paper = await points(page, 'ctrl-after-');
  const knot6 = await knotAt(page, 6);
  await (await tool(page, 'end')).selectOption('not-a-knot');
  await expect(page).toHaveURL(/&end=not-a-knot/);
  await expect(page.getByTestId('status')).toHaveText(/End condition: not-a-knot\./);
  expect(await knotAt(page, 6)).toEqual(knot6); // the same move
  const nak = await points(page, 'ctrl-after-');
  // Not-a-knot: Q₀ − 4Q₁ + 6Q₂ − 4Q₃ + Q₄ = 0.
  const q = (i: number) => nak.get(i)!;
  for (const c of [0, 1])
    expect(q(0)[c] - 4 * q(1)[c] + 6 * q(2)[c] - 4 * q(3)[c] + q(4)[c]).toBeCloseTo(0, 9);
  expect(nak.get(0)).not.toEqual(paper.get(0));
  await page.getByTestId('undo').click();
  await expect(page.getByTestId('end')).toHaveValue('paper');
  expect(await points(page, 'ctrl-after-')).toEqual(paper);
  await expect(page).not.toHaveURL(/end=/);
});

test('the Ends menu is hidden for a closed curve, and a too-short curve refuses not-a-knot', async ({
  page,
}) => {
  await page.goto('/#curve=closed&knots=0,0;10,0;10,10;0,10');
  await expect(page.getByTestId('end')).toBeHidden();
  await page.goto('/#curve=open&knots=0,0;10,5;20,0');
  await (await tool(page, 'end')).selectOption('not-a-knot');
  await expect(page.getByTestId('alert')).toHaveText(
    /not-a-knot end condition needs at least \d+ knots/,
  );
  await expect(page.getByTestId('end')).toHaveValue('paper');
  await expect(page).not.toHaveURL(/end=/);
});
