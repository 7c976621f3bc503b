import type { Lang } from '../i18n/index.ts';
import { isBig } from '../model/limits.ts';
import type { Part, PartDef, PartFactory, PartHost, PartParams } from '../parts/part.ts';
import { PARTS } from '../parts/registry.ts';
import type { Layout } from '../view/layout.ts';
import { later } from '../view/steps.ts';

/** The parts of one mounted widget: built from the list, and driven through the one contract. */
export interface PartList {
  /**
   * Every part's render, in the list's order. The first draws the first screen's parts at once
   * and each other part in a task of its own after it, top to bottom; from STEP_KNOTS knots a
   * `later` part waits for a task of its own at every render.
   */
  render(): void;
  /** Every part's frame (a drag step's window of control points). */
  frame(from: number, count: number): void;
  /** The host's params changed from outside. */
  follow(params: PartParams): void;
  /** Resolves once every chosen part is built and drawn (a part in a chunk, once the chunk came). */
  readonly ready: Promise<void>;
  destroy(): void;
}

/** The list's parts that `layout` has slots for, each with its slots. */
export function chosenParts(layout: Layout): { def: PartDef; slots: Map<string, HTMLElement> }[] {
  const out: { def: PartDef; slots: Map<string, HTMLElement> }[] = [];
  for (const def of PARTS) {
    if (def.needsFigure && !layout.figure) continue;
    const names = def.panels.length ? def.panels : [def.id];
    const slots = new Map<string, HTMLElement>();
    for (const name of names) {
      const slot = layout.slots.get(name);
      if (slot) slots.set(name, slot);
    }
    // A part drawn in the figure has no slot of its own: it is chosen by its panel id.
    const chosen =
      slots.size > 0 || (def.needsFigure && def.panels.some((p) => layout.chosen.has(p)));
    if (chosen) out.push({ def, slots });
  }
  return out;
}

/**
 * Builds the chosen parts of the list into `host`: a part already loaded at once, one in a chunk
 * when it comes. A chunk that fails to load is said in the alert line; the other parts work on.
 *
 * The widget's first render draws the first screen's parts (the figure, its toolbar) in the task
 * that opens the widget; every other part's first render comes after it, one part to a task, in
 * the list's order, which is the page's order top to bottom (issue 23: no task of Fig. 2's
 * opening over 200 ms). A part never draws before one above it, so a drawn part is not pushed
 * down by another arriving above it (a pointer resting on the influence map stays on its cell).
 * A part in a chunk that came takes its place in that order; one whose chunk failed is passed
 * over. Later renders draw every drawn part at once, as before; from STEP_KNOTS knots a `later`
 * part waits for a task of its own at every render.
 */
export function buildParts(host: PartHost, lang: Lang, failed: (name: string) => void): PartList {
  const chosen = chosenParts(host.layout);
  const parts: (Part | null)[] = chosen.map(() => null);
  /**
   * What each part still needs, by index (the list's order): 0 nothing (or its chunk failed), 1
   * its render in a task of its own, 2 that and its drawing in the figure (it was built after the
   * figure drew), −1 its chunk first. A part with something due gets no drag frame.
   */
  const due = chosen.map(() => -1);
  /** Whether the widget's first render came. */
  let opened = false;
  /** Whether the last render was a big curve's (its later parts keep their tasks during a drag). */
  let big = false;
  let alive = true;
  let cancel: (() => void) | null = null;
  let settle = () => {};
  const ready = new Promise<void>((resolve) => {
    settle = resolve;
  });
  const drawInFigure = (step: boolean) => {
    const m = host.controller.model;
    for (const p of parts) p?.drawn?.(m, step);
  };
  const draw = (i: number) => {
    const p = parts[i];
    const d = due[i];
    due[i] = 0;
    p?.render?.();
    if (d === 2) p?.drawn?.(host.controller.model, false);
  };
  /** The next part to draw in a task of its own: the first not done, if its chunk came. */
  const pump = () => {
    cancel = null;
    const i = due.findIndex((d) => d !== 0);
    if (due[i]! > 0) draw(i);
    schedule();
  };
  const schedule = () => {
    if (!alive || cancel) return;
    const i = due.findIndex((d) => d !== 0);
    if (i < 0) {
      if (opened) settle();
    } else if (due[i]! > 0) cancel = later(host.win, pump);
  };
  const build = (i: number, factory: PartFactory) => {
    if (!alive) return;
    parts[i] = factory(host, chosen[i]!.slots);
    // The figure part (first in the list) hands over the figure the later ones draw in.
    if (host.figure && !host.figure.drawn) host.figure.drawn = (_m, step) => drawInFigure(step);
    due[i] = opened ? 2 : 0;
    schedule();
  };
  const load = (i: number) => {
    const fail = () => {
      if (!alive) return;
      due[i] = 0;
      failed(chosen[i]!.def.id);
      schedule(); // the parts below it need not wait for it
    };
    try {
      const got = chosen[i]!.def.load(lang);
      if (got instanceof Promise) got.then((f) => build(i, f), fail);
      else build(i, got);
    } catch {
      fail();
    }
  };
  // A part here (in the core bundle, or its chunk came for an earlier widget) is built now; every
  // other part's chunk is asked for once the browser could paint the figure (starting nine
  // dynamic imports, each with its preloads, took about a quarter of Fig. 2's opening task), and
  // the part is built when its chunk comes.
  const rest = chosen.flatMap(({ def }, i) => {
    if (!def.firstScreen && !(def.here?.(lang) ?? true)) return [i];
    load(i);
    return [];
  });
  const cancelLoads = rest.length ? later(host.win, () => rest.forEach(load)) : null;
  return {
    ready,
    render() {
      const first = !opened;
      opened = true;
      big = isBig(host.controller.model.knotsBefore.length / 2);
      chosen.forEach(({ def }, i) => {
        if (!parts[i]) return;
        if (first ? !def.firstScreen : big && def.later) due[i] = Math.max(due[i]!, 1);
        else draw(i);
      });
      schedule();
    },
    frame(from, count) {
      // A small curve's drag frame finds every part drawn.
      due.forEach((d, i) => {
        if (d > 0 && !big) draw(i);
      });
      parts.forEach((p, i) => {
        if (!due[i]) p?.frame?.(from, count);
      });
    },
    follow(params) {
      for (const p of parts) p?.follow?.(params);
    },
    destroy() {
      alive = false;
      cancelLoads?.();
      cancel?.();
      // Last built first: a part drawn in the figure goes before the figure.
      for (const p of [...parts].reverse()) p?.destroy();
      parts.fill(null);
    },
  };
}
