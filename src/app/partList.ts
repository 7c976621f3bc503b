import type { Lang } from '../i18n/index.ts';
import { isBig } from '../model/limits.ts';
import type { Part, PartDef, PartFactory, PartHost, PartParams } from '../parts/part.ts';
import { PARTS } from '../parts/registry.ts';
import type { Layout } from '../view/layout.ts';
import { later } from '../view/steps.ts';

/** The parts of one mounted widget: built from the list, and driven through the one contract. */
export interface PartList {
  /**
   * Every part's render, in the list's order. The first one draws the first screen's parts (the
   * figure, the toolbar) at once and each other part in a task of its own after it; from
   * STEP_KNOTS knots only the `later` parts wait, each in a task of its own, at every render.
   */
  render(): void;
  /** Every part's frame (a drag step's window of control points). */
  frame(from: number, count: number): void;
  /** The host's params changed from outside. */
  follow(params: PartParams): void;
  /** Resolves once every chosen part is built (a part in a chunk, once the chunk came). */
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
 * when it comes (then rendered and drawn into the figure, if the widget has drawn already). A
 * chunk that fails to load is said in the alert line; the other parts work on.
 */
export function buildParts(host: PartHost, lang: Lang, failed: (name: string) => void): PartList {
  const chosen = chosenParts(host.layout);
  const parts: (Part | null)[] = chosen.map(() => null);
  let drawn = false;
  let alive = true;
  let cancel: (() => void) | null = null;
  /** Whether the widget's first render came (the parts off the first screen wait for a later task). */
  let opened = false;
  /** The parts whose render waits for a later task, one to a task. */
  let queue: Part[] = [];
  /** Whether the last render was a big curve's (its later parts keep their tasks during a drag). */
  let big = false;
  /** Draws the opening's waiting parts now: a drag frame must find them drawn. */
  const flush = () => {
    if (big || !queue.length) return;
    cancel?.();
    cancel = null;
    const waiting = queue;
    queue = [];
    for (const p of waiting) p.render?.();
  };
  const drawInFigure = (step: boolean) => {
    const m = host.controller.model;
    for (const p of parts) p?.drawn?.(m, step);
  };
  const build = (i: number, factory: PartFactory) => {
    if (!alive) return;
    const part = factory(host, chosen[i]!.slots);
    parts[i] = part;
    // The figure part (first in the list) hands over the figure the later ones draw in.
    if (host.figure && !host.figure.drawn) host.figure.drawn = (_m, step) => drawInFigure(step);
    if (drawn) {
      part.render?.();
      part.drawn?.(host.controller.model, false);
    }
  };
  const waits: Promise<void>[] = [];
  chosen.forEach(({ def }, i) => {
    let got: PartFactory | Promise<PartFactory>;
    try {
      got = def.load(lang);
    } catch {
      failed(def.id);
      return;
    }
    if (got instanceof Promise)
      waits.push(
        got.then(
          (f) => build(i, f),
          () => {
            if (alive) failed(def.id);
          },
        ),
      );
    else build(i, got);
  });
  return {
    ready: Promise.all(waits).then(() => {}),
    render() {
      drawn = true;
      cancel?.();
      cancel = null;
      big = isBig(host.controller.model.knotsBefore.length / 2);
      const first = !opened;
      opened = true;
      queue = [];
      chosen.forEach(({ def }, i) => {
        const p = parts[i];
        if (!p) return;
        if (big ? def.later : first && !def.firstScreen) queue.push(p);
        else p.render?.();
      });
      // Each waiting part in a task of its own after the one that drew the figure: opening the
      // widget never blocks the page for all of them at once (a big curve's opening waits for
      // its later parts alone, which never add to a task near one second at 100,000 knots). A
      // render before they are all drawn (a move) draws every part and ends the wait; a small
      // curve's drag frame draws the opening's waiting parts first.
      const next = () => {
        cancel = null;
        queue.shift()?.render?.();
        if (queue.length) cancel = later(host.win, next);
      };
      if (queue.length) cancel = later(host.win, next);
    },
    frame(from, count) {
      flush();
      for (const p of parts) p?.frame?.(from, count);
    },
    follow(params) {
      for (const p of parts) p?.follow?.(params);
    },
    destroy() {
      alive = false;
      cancel?.();
      queue = [];
      // Last built first: a part drawn in the figure goes before the figure.
      for (const p of [...parts].reverse()) p?.destroy();
      parts.fill(null);
    },
  };
}
