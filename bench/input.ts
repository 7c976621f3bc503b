import type { Page } from '@playwright/test';

/**
 * A mouse that sends the browser's own input (CDP `Input.dispatchMouseEvent`) with the left
 * button, for the drag benchmarks. Not `page.mouse`: with a button held, Playwright wraps each
 * move in two script evaluations with a user gesture (its HTML drag-and-drop interception,
 * `setupDragListeners` / `__cleanupDrag`), work no person's drag does; each is a user activation,
 * which made the browser process copy the page's address: with a 100,000-knot link there (1.7 MB)
 * that cost 4.3 ms of the browser's CPU per evaluation, two a move, on a 2-core machine where the
 * page's own frames wait for that CPU.
 */
export async function cdpMouse(page: Page) {
  const cdp = await page.context().newCDPSession(page);
  const send = (type: 'mouseMoved' | 'mousePressed' | 'mouseReleased', x: number, y: number) =>
    cdp.send('Input.dispatchMouseEvent', {
      type,
      x,
      y,
      button: 'left',
      buttons: type === 'mouseReleased' ? 0 : 1,
      clickCount: type === 'mouseMoved' ? 0 : 1,
    });
  return {
    /** Moves to (x, y) with no button, then presses there. */
    async down(x: number, y: number) {
      await cdp.send('Input.dispatchMouseEvent', { type: 'mouseMoved', x, y, button: 'none' });
      await send('mousePressed', x, y);
    },
    move: (x: number, y: number) => send('mouseMoved', x, y),
    up: (x: number, y: number) => send('mouseReleased', x, y),
    detach: () => cdp.detach(),
  };
}
