// What npm run bench:load runs inside the page. Playwright serialises each function on its own, so
// every one is self-contained: no imports, no helpers shared between them.

/** What the init script records, on `window.__bench`. */
export interface Probe {
  /** performance.now() of the first frame with the curve (knotshift) or the board (JSXGraph). */
  drawn?: number;
  /**
   * knotshift: performance.now() of the first frame in which every widget has drawn all its parts
   * (each root `.ks-app` has `data-parts-drawn`: the parts below the figure draw after it).
   */
  whole?: number;
  /** Every long task: [startTime, duration] in ms. */
  tasks: [number, number][];
  /** performance.now() of the last pointerdown, and of the last pointerup. */
  down?: number;
  up?: number;
}

/**
 * The init script (runs before the page's own scripts): records long tasks, the pointer's down and
 * up, and polls each animation frame for the first drawn curve — knotshift's `curve-before` (or its first piece) with a
 * non-empty `d` (in the document or an open shadow root of `<knot-shift-demo>`), or JSXGraph's
 * board built (`window.benchTarget`, set after its last element).
 */
export function installProbe(kind: 'knotshift' | 'jsxgraph'): void {
  if (window !== window.top) return;
  const b: Probe = { tasks: [] };
  (window as unknown as { __bench: Probe }).__bench = b;
  try {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) b.tasks.push([e.startTime, e.duration]);
    }).observe({ type: 'longtask', buffered: true });
  } catch {
    // No long-task timing in this browser: the longest task stays unknown (reported as 0 tasks).
  }
  addEventListener('pointerdown', () => (b.down = performance.now()), { capture: true });
  addEventListener('pointerup', () => (b.up = performance.now()), { capture: true });
  const sel = '[data-testid="curve-before"]';
  const ready =
    kind === 'jsxgraph'
      ? () => 'benchTarget' in window
      : () => {
          const el =
            document.querySelector(sel) ??
            document.querySelector('knot-shift-demo')?.shadowRoot?.querySelector(sel);
          // A path, or (above 100 knots: DENSE) a <g> of pieces.
          return Boolean(el?.getAttribute('d') || el?.querySelector('path')?.getAttribute('d'));
        };
  const whole = () => {
    const apps = [
      ...document.querySelectorAll('.ks-app'),
      ...[...document.querySelectorAll('knot-shift-demo')].flatMap((e) => [
        ...(e.shadowRoot?.querySelectorAll('.ks-app') ?? []),
      ]),
    ];
    return apps.length > 0 && apps.every((a) => a.hasAttribute('data-parts-drawn'));
  };
  // rAF runs in the frame that paints: its time is when the curve first reaches the screen.
  const poll = () => {
    const now = performance.now();
    if (b.drawn === undefined && ready()) b.drawn = now;
    if (kind === 'knotshift' && b.whole === undefined && b.drawn !== undefined && whole())
      b.whole = now;
    if (b.drawn === undefined || (kind === 'knotshift' && b.whole === undefined && now < 60_000))
      requestAnimationFrame(poll);
  };
  requestAnimationFrame(poll);
}

/**
 * Resolves with performance.now() once `quietMs` have passed with no long task running or
 * reported (after `since`, a performance.now() time).
 */
export function whenQuiet([quietMs, since]: [number, number]): Promise<number> {
  const b = (window as unknown as { __bench: Probe }).__bench;
  return new Promise((resolve) => {
    const check = () => {
      let last = since;
      for (const [s, d] of b.tasks) last = Math.max(last, s + d);
      const now = performance.now();
      if (now - last >= quietMs) resolve(now);
      else setTimeout(check, 100);
    };
    setTimeout(check, 100);
  });
}

/**
 * Elements in the document, including those inside open shadow roots; those of the figure (the
 * `svg[data-testid="figure"]`s, themselves included); and the phase measures.
 */
export function pageFigures(): {
  elements: number;
  figure: number;
  measures: Record<string, number>;
  probe: Probe;
} {
  const count = (root: Document | ShadowRoot): number => {
    let n = 0;
    for (const el of root.querySelectorAll('*')) {
      n++;
      if (el.shadowRoot) n += count(el.shadowRoot);
    }
    return n;
  };
  const measures: Record<string, number> = {};
  for (const e of performance.getEntriesByType('measure')) {
    if (e.name.startsWith('knotshift:')) measures[e.name] = (measures[e.name] ?? 0) + e.duration;
  }
  const probe = (window as unknown as { __bench: Probe }).__bench;
  const roots: (Document | ShadowRoot)[] = [document];
  for (const host of document.querySelectorAll('knot-shift-demo'))
    if (host.shadowRoot) roots.push(host.shadowRoot);
  let figure = 0;
  for (const r of roots)
    for (const svg of r.querySelectorAll('svg[data-testid="figure"]'))
      figure += 1 + svg.querySelectorAll('*').length;
  return { elements: count(document), figure, measures, probe };
}

/** A knot's place on screen and its data-x/data-y, or why there is none. */
export interface Handle {
  x: number;
  y: number;
  /** Where the screen place came from: the knot's dot, its hooked element, or the figure's map. */
  how: 'dot' | 'hook' | 'mapped';
  /** The hook's data-x/data-y, if the knot has a hooked element. */
  data: [number, number] | null;
}

/**
 * Finds knot k on screen: the centre of `knot-{k}`'s `.ks-knot-dot`, else of the hooked element,
 * else its model place `at` mapped through the figure (equal-unit scales, y up, fitted to every
 * other hooked knot and control point with data-x/data-y and a box). Null when none works.
 */
export function findKnot([k, at]: [number, [number, number]]): Handle | null {
  const roots: (Document | ShadowRoot)[] = [document];
  for (const host of document.querySelectorAll('knot-shift-demo'))
    if (host.shadowRoot) roots.push(host.shadowRoot);
  const all = (sel: string) => roots.flatMap((r) => [...r.querySelectorAll(sel)]);
  const centre = (el: Element | null | undefined) => {
    const r = el?.getBoundingClientRect();
    return r && r.width > 0 && r.height > 0 ? [r.x + r.width / 2, r.y + r.height / 2] : null;
  };
  const knot = all(`[data-testid="knot-${k}"]`)[0];
  const dx = knot?.getAttribute('data-x');
  const dy = knot?.getAttribute('data-y');
  const data: [number, number] | null = dx != null && dy != null ? [Number(dx), Number(dy)] : null;
  const dot = centre(knot?.querySelector('.ks-knot-dot'));
  if (dot) return { x: dot[0]!, y: dot[1]!, how: 'dot', data };
  const hook = centre(knot);
  if (hook) return { x: hook[0]!, y: hook[1]!, how: 'hook', data };
  const figure = all('[data-testid="figure"]')[0];
  if (!figure) return null;
  const marks: [number, number, number, number][] = [];
  for (const el of figure.querySelectorAll(
    '[data-testid^="knot-"][data-x], [data-testid^="ctrl-before-"][data-x]',
  )) {
    const c = centre(el.querySelector('.ks-knot-dot') ?? el);
    if (c)
      marks.push([Number(el.getAttribute('data-x')), Number(el.getAttribute('data-y')), ...c] as [
        number,
        number,
        number,
        number,
      ]);
  }
  if (marks.length < 2) return null;
  const byX = [...marks].sort((a, b) => a[0] - b[0]);
  const byY = [...marks].sort((a, b) => a[1] - b[1]);
  const [x0, x1, y0, y1] = [byX[0]!, byX.at(-1)!, byY[0]!, byY.at(-1)!];
  // Equal units: one scale from the wider of the two spreads.
  const s =
    x1[0] - x0[0] >= y1[1] - y0[1]
      ? (x1[2] - x0[2]) / (x1[0] - x0[0])
      : (y0[3] - y1[3]) / (y1[1] - y0[1]);
  if (!Number.isFinite(s) || s === 0) return null;
  return { x: x0[2] + s * (at[0] - x0[0]), y: x0[3] - s * (at[1] - x0[1]), how: 'mapped', data };
}

/** Every hooked control point before and after the move: [i, x, y] from their data-x/data-y. */
export function controlHooks(): { before: number[][]; after: number[][] } {
  const roots: (Document | ShadowRoot)[] = [document];
  for (const host of document.querySelectorAll('knot-shift-demo'))
    if (host.shadowRoot) roots.push(host.shadowRoot);
  const read = (which: string) =>
    roots.flatMap((r) =>
      [...r.querySelectorAll(`[data-testid^="ctrl-${which}-"][data-x]`)].map((el) => [
        Number(el.getAttribute('data-testid')!.slice(`ctrl-${which}-`.length)),
        Number(el.getAttribute('data-x')),
        Number(el.getAttribute('data-y')),
      ]),
    );
  return { before: read('before'), after: read('after') };
}
