import type { Lang } from '../i18n/index.ts';
import { isBig } from '../model/limits.ts';
import type { Part, PartDef, PartFactory, PartHost, PartParams } from '../parts/part.ts';
import { PARTS } from '../parts/registry.ts';
import type { Layout } from '../view/layout.ts';
import { later } from '../view/steps.ts';

/** The parts of one mounted widget: built from the list, and driven through the one contract. */
export interface PartList {
  /** Every part's render, in the list's order (from STEP_KNOTS knots a `later` part in a task of its own). */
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
      const big = isBig(host.controller.model.knotsBefore.length / 2);
      const queue: Part[] = [];
      chosen.forEach(({ def }, i) => {
        const p = parts[i];
        if (!p) return;
        if (big && def.later) queue.push(p);
        else p.render?.();
      });
      // A big curve: each later part in a task of its own after the widget's, so none adds to
      // the task that drew the figure (no task of a 100,000-knot load near one second).
      const next = () => {
        cancel = null;
        queue.shift()?.render?.();
        if (queue.length) cancel = later(host.win, next);
      };
      if (queue.length) cancel = later(host.win, next);
    },
    frame(from, count) {
      for (const p of parts) p?.frame?.(from, count);
    },
    follow(params) {
      for (const p of parts) p?.follow?.(params);
    },
    destroy() {
      alive = false;
      cancel?.();
      // Last built first: a part drawn in the figure goes before the figure.
      for (const p of [...parts].reverse()) p?.destroy();
      parts.fill(null);
    },
  };
}
