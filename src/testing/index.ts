// knotshift/testing: a small Playwright helper for end-to-end tests of a page that shows the
// widget (a <knot-shift-demo>, embed.html in a frame, or the teaching page). It drives the widget
// through its documented test hooks (README, "Test hooks"), as a person would: a drag is a real
// pointer gesture. Types only from @playwright/test; nothing of it is imported at run time.
import type { Frame, Locator, Page } from '@playwright/test';
import type { PlainState } from '../formats/plainState.ts';

/** A point in model units (y up) or on screen (CSS px, y down). */
export type Pt = [number, number];

/** One row of Table 1 (`m`) or Table 2 (`D`): its data attributes as numbers, null where empty. */
export interface TableRow {
  exact: number | null;
  paper: number | null;
  printed: number | null;
  measured: number | null;
}

/** The hook each part shows once it is drawn (README's test hooks), by its `panels=` id. */
const PART_HOOKS: Record<string, string> = {
  figure: '[data-testid="figure"]',
  table1: 'tr[data-testid^="m-"]',
  table2: 'tr[data-testid^="D-"]',
  decay: '[data-testid="decay-plot"]',
  differences: '[data-testid="differences-plot"]',
  findings: '[data-testid="findings-panel"]',
  errata: '[data-testid="errata-panel"]',
  exercise: '[data-testid="exercise"]',
  why: '[data-testid="why"]',
  influence: '[data-testid="influence-caption"]',
  magnify: '[data-testid="magnify"]',
};

/** One widget in a page or frame, and what a test does with it. */
export interface KnotShift {
  /** The widget's root: the element, or the teaching page's `#app`. */
  readonly root: Locator;
  /** Knot k's hook (paper index). */
  knot(k: number): Locator;
  /** Knot k's position in model units (its `data-x`, `data-y`). */
  knotAt(k: number): Promise<Pt>;
  /**
   * Drags knot k by (dx, dy) model units with the mouse, in `steps` moves, and releases it. The
   * move is rounded to whole CSS pixels, as a mouse moves (Chromium's mouse events carry whole
   * pixels): the knot lands within half a pixel of (dx, dy) on each axis.
   */
  dragKnot(k: number, dx: number, dy: number, options?: { steps?: number }): Promise<void>;
  /** Every control point Q_0…Q_n before or after the move, in model units (read after a release). */
  controlPoints(which?: 'before' | 'after'): Promise<Pt[]>;
  /** A row of Table 1 (`m`) or Table 2 (`D`), paper index i (only the window around k has hooks). */
  row(table: 'm' | 'D', i: number): Promise<TableRow>;
  /** The element's state (`el.state`); the teaching page's is in its address instead. */
  state(): Promise<PlainState>;
  /** Waits until part `id` (a `panels=` id: `table1`, `decay`, `why`, …) is drawn. */
  waitForPart(id: string, options?: { timeout?: number }): Promise<void>;
}

/**
 * The widget in `where` (a page, a frame, or a locator inside one): the element `selector` picks,
 * else the first `<knot-shift-demo>`, else the teaching page's `#app`.
 */
export function knotshift(where: Page | Frame | Locator, selector?: string): KnotShift {
  const root = where.locator(selector ?? 'knot-shift-demo, #app').first();
  const page = 'mouse' in where ? where : where.page();
  const knot = (k: number) => root.getByTestId(`knot-${k}`);
  const modelOf = async (el: Locator): Promise<Pt> => [
    Number(await el.getAttribute('data-x')),
    Number(await el.getAttribute('data-y')),
  ];
  const centre = async (el: Locator): Promise<Pt> => {
    const box = await el.boundingBox();
    if (!box) throw new Error('knotshift: the knot is not on screen');
    return [box.x + box.width / 2, box.y + box.height / 2];
  };
  const knotAt = (k: number) => modelOf(knot(k));

  /** Screen px per model unit, from the knot farthest from k (the figure keeps one aspect). */
  const scale = async (k: number): Promise<number> => {
    const here = await knotAt(k);
    const hooks = await root.locator('[data-testid^="knot-"]').all();
    let best: { d: number; el: Locator; at: Pt } | null = null;
    for (const el of hooks) {
      if (!/^knot-\d+$/.test((await el.getAttribute('data-testid')) ?? '')) continue;
      const at = await modelOf(el);
      const d = Math.hypot(at[0] - here[0], at[1] - here[1]);
      if (!best || d > best.d) best = { d, el, at };
    }
    if (!best || best.d === 0) throw new Error('knotshift: no second knot to measure the scale by');
    const [a, b] = [await centre(dot(knot(k))), await centre(dot(best.el))];
    return Math.hypot(b[0] - a[0], b[1] - a[1]) / best.d;
  };
  const dot = (el: Locator) => el.locator('.ks-knot-dot');
  /** The centre of `el` once two reads 100 ms apart agree to a tenth of a pixel (3 s at most). */
  const settled = async (el: Locator): Promise<Pt> => {
    let at = await centre(el);
    for (let t = 0; t < 30; t++) {
      await page.waitForTimeout(100);
      const next = await centre(el);
      if (Math.hypot(next[0] - at[0], next[1] - at[1]) < 0.1) return next;
      at = next;
    }
    throw new Error('knotshift: the knot kept moving on screen for 3 s; cannot start a drag');
  };

  return {
    root,
    knot,
    knotAt,
    async dragKnot(k, dx, dy, options = {}) {
      if (![k, dx, dy].every(Number.isFinite))
        throw new RangeError('knotshift: dragKnot needs a knot index and finite dx, dy');
      // On screen first (a frame or an element below the fold): the mouse reaches only the
      // viewport. A frame's own element first: Chromium throttles an off-screen frame's animation
      // frames, which Playwright's scroll waits on.
      if ('frameElement' in where) await (await where.frameElement()).scrollIntoViewIfNeeded();
      await dot(knot(k)).scrollIntoViewIfNeeded();
      // A page still laying out moves the knot under a drag that has begun: a part scrolled into
      // the viewport is laid out for the first time at the next frames (content-visibility), and
      // a lazy part of a widget above grows. Start once two frames have passed and the knot has
      // stayed put.
      await page.evaluate(
        () => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))),
      );
      const [x, y] = await settled(dot(knot(k)));
      const s = await scale(k);
      await page.mouse.move(x, y);
      await page.mouse.down();
      // Model y is up, screen y down.
      const [px, py] = [Math.round(dx * s), Math.round(-dy * s)];
      await page.mouse.move(x + px, y + py, { steps: options.steps ?? 12 });
      await page.mouse.up();
    },
    async controlPoints(which = 'after') {
      return root.evaluate((el, prefix) => {
        const scope = (el as Element).shadowRoot ?? el;
        return [...scope.querySelectorAll(`[data-testid^="${prefix}"]`)]
          .map((e) => [
            Number(e.getAttribute('data-testid')!.slice(prefix.length)),
            Number(e.getAttribute('data-x')),
            Number(e.getAttribute('data-y')),
          ])
          .sort((a, b) => a[0]! - b[0]!)
          .map(([, x, y]) => [x, y] as [number, number]);
      }, `ctrl-${which}-`);
    },
    async row(table, i) {
      const tr = root.locator(`tr[data-testid="${table}-${i}"]`);
      const num = async (name: string) => {
        const v = await tr.getAttribute(`data-${name}`);
        return v === null || v === '' ? null : Number(v);
      };
      return {
        exact: await num('exact'),
        paper: await num('paper'),
        printed: await num('printed'),
        measured: await num('measured'),
      };
    },
    async state() {
      const s = await root.evaluate((el) => (el as Element & { state?: unknown }).state ?? null);
      if (s === null)
        throw new Error(
          'knotshift: state() reads a <knot-shift-demo>; the teaching page keeps its state in its address',
        );
      return s as PlainState;
    },
    async waitForPart(id, options = {}) {
      const hook = PART_HOOKS[id];
      if (!hook)
        throw new Error(
          `knotshift: no part ${JSON.stringify(id)} (one of ${Object.keys(PART_HOOKS).join(', ')})`,
        );
      await root.locator(hook).first().waitFor({ state: 'visible', timeout: options.timeout });
    },
  };
}
