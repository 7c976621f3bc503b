import type { TeachMessages } from '../../i18n/index.ts';
import type { Part, PartHost } from '../part.ts';
import { DecayLayer } from './decayLayer.ts';
import { magnifySwitch } from './magnifySwitch.ts';

/** The width (CSS px) from which the decay plot sits beside the figure (magnify.css, the same). */
export const BESIDE_QUERY = '(min-width: 1400px)';

/**
 * The decay in the figure itself: the segments' Dᵢ labels and the magnifier drawn
 * in the figure (DecayLayer, through the figure's drawn callback), the ×1 / ×10 / ×100 switch
 * under the figure, and on a wide screen the decay plot moved beside the figure, above the
 * tables (so it is in the first screen); back in its place when the window narrows.
 */
export function createMagnifyPart(host: PartHost, strings: TeachMessages['decay']): Part {
  const { figure, layout } = host;
  const box = layout.figure;
  if (!figure || !box) return { destroy() {} };
  const layer = new DecayLayer(figure, strings);
  const start = host.params.magnify ?? 1;
  // On the figure's bar, with Reset and Fit view, where the toolbar drew it (issue 22); its
  // sentence under the figure. Without a toolbar, both under the figure.
  const drawn = host.layout.figureBar?.querySelector<HTMLFieldSetElement>('.ks-magnify-switch');
  const sw = magnifySwitch(
    box.ownerDocument,
    strings,
    start,
    (m) => layer.setFactor(m),
    drawn ?? null,
  );
  if (sw.factor !== 1) layer.setFactor(sw.factor);
  box.after(sw.element);
  // Only the teaching page is arranged around the figure; a course page's column stays its own.
  const beside = host.page ? decayBeside(host) : () => {};
  return {
    drawn: (model, step) => layer.draw(model, step),
    // A lesson step sets the factor (presentation mode's clicker): as the person's choice would.
    follow(params) {
      const m = params.magnify;
      if (m == null) return;
      sw.show(m);
      layer.setFactor(m);
    },
    destroy() {
      layer.destroy();
      sw.element.remove();
      beside();
    },
  };
}

/**
 * While `BESIDE_QUERY` matches, moves the decay plot's slot into the figure's row, beside the
 * figure and above the tables, and the differences plot under the figure (so the row below is
 * not left half empty); the class ks-decay-beside lays them out (magnify.css). Otherwise, and on
 * destroy, both go back where they were. Returns the undo.
 */
function decayBeside(host: PartHost): () => void {
  const main = host.layout.figure?.closest<HTMLElement>('.ks-main');
  const query = host.win.matchMedia?.(BESIDE_QUERY);
  const decay = host.layout.decay;
  if (!decay || !main || !query) return () => {};
  // Where each slot was (its parent and next sibling), in document order.
  const slots = [decay, host.layout.differences]
    .filter((s): s is HTMLElement => s !== null)
    .map((slot) => ({ slot, home: slot.parentElement, next: slot.nextSibling }));
  const home = decay.parentElement;
  const back = () => {
    // Last first, so each one's next sibling is back in place before it.
    for (const { slot, home, next } of [...slots].reverse())
      if (home && slot.parentElement !== home) home.insertBefore(slot, next);
  };
  const place = () => {
    const wide = query.matches;
    main.classList.toggle('ks-decay-beside', wide);
    home?.classList.toggle('ks-decay-away', wide);
    if (wide) for (const { slot } of slots) main.append(slot);
    else back();
  };
  place();
  query.addEventListener('change', place);
  return () => {
    query.removeEventListener('change', place);
    main.classList.remove('ks-decay-beside');
    home?.classList.remove('ks-decay-away');
    back();
  };
}
