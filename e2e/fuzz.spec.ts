import { expect, type Page, test } from '@playwright/test';
import { type Curve, controlFromKnots, knotsFromControl } from '../src/spline/index.ts';
import { points, settle } from './helpers.ts';

// A seeded random walk of pointer, keyboard, history, preset and viewport actions. After every
// step the page must be consistent. FUZZ_SEED=… reproduces a run; FUZZ_STEPS=… changes its length.
// A fixed default keeps CI reproducible; set FUZZ_SEED to explore other walks.
const SEED = Number(process.env.FUZZ_SEED ?? 20261214);
const STEPS = Number(process.env.FUZZ_STEPS ?? 350);

function rng(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = Math.imul(s ^ (s >>> 15), s | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const flat = (m: Map<number, [number, number]>) =>
  Float64Array.from([...m.keys()].sort((a, b) => a - b).flatMap((k) => m.get(k)!));

/** The drawn figure is what a fresh solve of the drawn knots gives, and before/after differ by one knot. */
async function expectConsistent(page: Page, step: string): Promise<void> {
  const curve = (await page.getByTestId('curve-closed').isChecked()) ? 'closed' : ('open' as Curve);
  const knots = flat(await points(page, 'knot-'));
  const after = flat(await points(page, 'ctrl-after-'));
  const before = flat(await points(page, 'ctrl-before-'));
  const scale = Math.max(1, ...Array.from(knots, Math.abs));
  const fresh = controlFromKnots(knots, curve);
  const moving = await page.getByTestId('curve-after').isVisible();
  const drawnAfter = moving ? after : before;
  expect(drawnAfter.length, `${step}: control point count`).toBe(fresh.length);
  for (let i = 0; i < fresh.length; i++) {
    expect(Math.abs(fresh[i]! - drawnAfter[i]!), `${step}: Q'${i >> 1}`).toBeLessThan(1e-9 * scale);
  }
  const knotsBefore = knotsFromControl(before, curve);
  let differ = 0;
  for (let j = 0; j < knots.length; j += 2) {
    if (Math.hypot(knots[j]! - knotsBefore[j]!, knots[j + 1]! - knotsBefore[j + 1]!) > 1e-7 * scale)
      differ++;
  }
  expect(differ, `${step}: knots that differ between before and after`).toBeLessThanOrEqual(1);
}

test(`a seeded random walk of ${STEPS} steps keeps the page consistent (FUZZ_SEED=${SEED})`, async ({
  page,
}) => {
  test.setTimeout(600_000);
  console.log(`fuzz: FUZZ_SEED=${SEED} FUZZ_STEPS=${STEPS}`);
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  const random = rng(SEED);
  let inputs = 0; // pointer and keyboard actions sent, to show the walk is long enough
  const mouse = {
    move: (x: number, y: number, o?: { steps?: number }) => {
      inputs++;
      return page.mouse.move(x, y, o);
    },
    down: () => {
      inputs++;
      return page.mouse.down();
    },
    up: () => {
      inputs++;
      return page.mouse.up();
    },
  };
  const press = (key: string) => {
    inputs++;
    return page.keyboard.press(key);
  };
  const pick = <T>(a: readonly T[]): T => a[Math.floor(random() * a.length)]!;
  await page.goto('/#preset=fig2');
  const knotIds = async () => [...(await points(page, 'knot-')).keys()].filter(Number.isInteger);
  const dotOf = async (k: number) => {
    const box = await page.getByTestId(`knot-${k}`).locator('.ks-knot-dot').boundingBox();
    return box ? [box.x + box.width / 2, box.y + box.height / 2] : null;
  };
  const actions = [
    'drag',
    'drag',
    'drag',
    'empty',
    'cancel',
    'blur',
    'outside',
    'key',
    'key',
    'undo',
    'resize',
    'preset',
    'enter-escape',
  ] as const;
  for (let s = 0; s < STEPS; s++) {
    const action = pick(actions);
    const step = `step ${s} (${action}, FUZZ_SEED=${SEED})`;
    const ids = await knotIds();
    const k = pick(ids);
    const at = await dotOf(k);
    if (at && ['drag', 'cancel', 'blur', 'outside'].includes(action)) {
      const [x, y] = at as [number, number];
      await mouse.move(x, y);
      await mouse.down();
      await mouse.move(x + (random() - 0.5) * 60, y + (random() - 0.5) * 60, { steps: 3 });
      if (action === 'cancel')
        await page.getByTestId(`knot-${k}`).dispatchEvent('pointercancel', { bubbles: true });
      if (action === 'blur') await page.evaluate(() => window.dispatchEvent(new Event('blur')));
      if (action === 'outside') await mouse.move(-20, -20, { steps: 2 });
      if (random() < 0.1)
        await page.setViewportSize(
          pick([
            { width: 1280, height: 800 },
            { width: 390, height: 844 },
            { width: 844, height: 390 },
          ]),
        );
      await mouse.move(x + (random() - 0.5) * 80, y + (random() - 0.5) * 80, { steps: 2 });
      await mouse.up();
    } else if (action === 'empty') {
      const box = (await page.getByTestId('figure').boundingBox())!;
      await mouse.move(box.x + 3, box.y + 3);
      await mouse.down();
      await mouse.move(box.x + 40, box.y + 20, { steps: 2 });
      await mouse.up();
    } else if (action === 'key') {
      await page.getByTestId(`knot-${k}`).focus();
      await press(
        `${random() < 0.3 ? 'Shift+' : ''}${pick(['ArrowUp', 'ArrowDown', 'ArrowLeft', 'ArrowRight'])}`,
      );
    } else if (action === 'enter-escape') {
      await page.getByTestId(`knot-${k}`).focus();
      await press(pick(['Enter', 'Escape']));
    } else if (action === 'undo') {
      const before = [flat(await points(page, 'knot-')), flat(await points(page, 'ctrl-before-'))];
      await page.getByTestId(`knot-${k}`).focus();
      await press('Control+z');
      await press('Control+Shift+z');
      await settle(page);
      // Undo then redo returns the same figure (when there was something to undo).
      const again = [flat(await points(page, 'knot-')), flat(await points(page, 'ctrl-before-'))];
      expect(Array.from(again[0]!), `${step}: knots after undo+redo`).toEqual(
        Array.from(before[0]!),
      );
      expect(Array.from(again[1]!), `${step}: before-curve after undo+redo`).toEqual(
        Array.from(before[1]!),
      );
    } else if (action === 'resize') {
      await page.setViewportSize(
        pick([
          { width: 1280, height: 800 },
          { width: 390, height: 844 },
          { width: 844, height: 390 },
        ]),
      );
    } else if (action === 'preset') {
      await page
        .getByTestId('preset')
        .selectOption(pick(['fig2', 'fig3', 'circle', 'zigzag', 'letter-s', 'letter-d']));
    }
    await settle(page);
    await expectConsistent(page, step);
    expect(errors, step).toEqual([]);
  }
  console.log(`fuzz: ${inputs} pointer and keyboard actions in ${STEPS} steps`);
  expect(inputs).toBeGreaterThanOrEqual(1000);
});
