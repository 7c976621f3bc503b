/** How many jumps were asked for: the last one is the one that scrolls. */
let jumps = 0;

/** A person's own scroll, press or key: the jump's re-scrolls end, they would pull the page back. */
const INPUT = ['wheel', 'touchstart', 'pointerdown', 'keydown'] as const;

/**
 * Scrolls `target` to the top of the screen (as its scroll-margin allows), at once, then again
 * whenever it has moved, for a few frames: the parts on the way are laid out only as they come
 * near the screen (content-visibility, app.css), so a jump lands short or long until they have
 * their sizes (JA at 390×844: 340 px short of the why section). The person's next wheel, touch,
 * press or key ends the re-scrolls: a jump to the exercise followed by a scroll back up and a
 * press on the Tables button pulled the page back to the exercise between that press and its
 * release, so the click went to the figure and the Tables jump was lost.
 */
export function jumpTo(target: Element, frames = 20): void {
  const win = target.ownerDocument.defaultView;
  // A later jump wins: this one's frames stop re-scrolling to its target.
  const id = ++jumps;
  let top = Number.NaN;
  const stop = () => {
    if (id === jumps) jumps++;
  };
  const done = () => {
    for (const type of INPUT) win?.removeEventListener(type, stop, true);
  };
  for (const type of INPUT) win?.addEventListener(type, stop, { capture: true, passive: true });
  const step = (left: number) => {
    if (id !== jumps) return done();
    const now = target.getBoundingClientRect().top;
    if (Number.isNaN(top) || Math.abs(now - top) > 1) {
      target.scrollIntoView({ block: 'start' });
      top = target.getBoundingClientRect().top;
    }
    if (left > 0) win?.requestAnimationFrame(() => step(left - 1));
    else done();
  };
  step(frames);
}
