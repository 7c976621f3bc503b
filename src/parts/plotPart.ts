import type { Model } from '../model/model.ts';
import { adoptPartStyles } from '../view/styles/index.ts';
import css from '../view/styles/plots.css?inline';
import type { PartFactory } from './part.ts';

/** A plot's drawing: `update` with its data, or null for no move. */
interface Plot<D> {
  update(data: D | null): void;
  destroy(): void;
}

/**
 * A plot part (the decay plot, the difference plot): drawn into its slot when the move settles,
 * with `data` of the model when a knot is moved, else empty. A drag frame leaves it: its measured
 * points would cost a pass per frame.
 */
export function plotPart<D>(
  id: string,
  create: (box: HTMLElement) => Plot<D>,
  data: (m: Model & { k: number; exact: NonNullable<Model['exact']> }) => D,
): PartFactory {
  return (host, slots) => {
    const box = slots.get(id);
    if (!box) return { destroy() {} };
    adoptPartStyles(box, css, 0);
    const plot = create(box);
    return {
      render() {
        const m = host.controller.model;
        if (m.k === null || !m.exact) plot.update(null);
        else plot.update(data(m as Parameters<typeof data>[0]));
      },
      destroy: () => plot.destroy(),
    };
  };
}
