/** How many jumps were asked for: the last one is the one that scrolls. */
let jumps = 0;

/**
 * Scrolls `target` to the top of the screen (as its scroll-margin allows), at once, then again
 * whenever it has moved, for a few frames: the parts on the way are laid out only as they come
 * near the screen (content-visibility, app.css), so a jump lands short or long until they have
 * their sizes (JA at 390×844: 340 px short of the why section).
 */
export function jumpTo(target: Element, frames = 20): void {
  const win = target.ownerDocument.defaultView;
  // A later jump wins: this one's frames stop re-scrolling to its target.
  const id = ++jumps;
  let top = Number.NaN;
  const step = (left: number) => {
    if (id !== jumps) return;
    const now = target.getBoundingClientRect().top;
    if (Number.isNaN(top) || Math.abs(now - top) > 1) {
      target.scrollIntoView({ block: 'start' });
      top = target.getBoundingClientRect().top;
    }
    if (left > 0) win?.requestAnimationFrame(() => step(left - 1));
  };
  step(frames);
}
