/** Room (CSS px) kept above and below what is brought into view. */
const MARGIN = 8;

/**
 * Scrolls the page the least that shows `figure` and `question` together (a phone's column has
 * the question under the figure); when both do not fit, the figure's top goes to the top of the
 * window, the question right under it. A figure docked at the top (a phone's, position: sticky)
 * stays put as the page scrolls, so the question is brought right under it instead: after a long
 * reveal read further down, the next, shorter question would otherwise sit behind the figure.
 * Smooth, unless the person asked for reduced motion.
 */
export function bringIntoView(win: Window, figure: Element, question: Element): void {
  const a = figure.getBoundingClientRect();
  const b = question.getBoundingClientRect();
  const top = Math.min(a.top, b.top) - MARGIN;
  const bottom = Math.max(a.bottom, b.bottom) + MARGIN;
  const height = win.innerHeight;
  const docked = win.getComputedStyle?.(figure).position === 'sticky';
  let by = 0;
  if (docked) {
    if (b.top < a.bottom + MARGIN || b.bottom + MARGIN > height) by = b.top - a.bottom - MARGIN;
  } else if (bottom - top > height) by = a.top - MARGIN;
  else if (top < 0) by = top;
  else if (bottom > height) by = bottom - height;
  if (Math.abs(by) < 1) return;
  const reduce = win.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;
  win.scrollBy({ top: by, behavior: reduce ? 'auto' : 'smooth' });
}
