import { degreeOf, isPaperCubic, spacingOf } from '../model/state.ts';
import type { PartHost } from './part.ts';

/**
 * One line before a part's slot saying the part is about the paper's uniform cubic, shown while
 * the state is another degree or spacing (issue 27): its numbers are the cubic's, not those of
 * the curve the figure draws. Before the slot, not in it: a panel may replace its slot's children.
 */
export function cubicOnlyLine(
  host: PartHost,
  slot: HTMLElement,
): { update(): void; hide(): void; remove(): void } {
  const line = slot.ownerDocument.createElement('p');
  line.className = 'ks-cubic-only';
  line.dataset.testid = `cubic-only-${slot.getAttribute('part') ?? 'part'}`;
  line.hidden = true;
  slot.before(line);
  return {
    update() {
      const s = host.controller.state;
      line.hidden = isPaperCubic(s);
      if (!line.hidden) line.textContent = host.strings.app.cubicOnly(degreeOf(s), spacingOf(s));
    },
    /** Hides the line until the next update (the part shows the curve's own numbers after all). */
    hide: () => {
      line.hidden = true;
    },
    remove: () => line.remove(),
  };
}
