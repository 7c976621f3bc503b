// @vitest-environment happy-dom
import { Window } from 'happy-dom';
import { afterEach, beforeAll, describe, expect, it } from 'vitest';
import { startPage } from '../../src/app/page.ts';
import { provideAllLangs } from '../../src/i18n/all.ts';
import { preloadParts } from '../../src/parts/registry.ts';

// Every part's chunk loaded first, so the page builds its parts as it mounts.
beforeAll(async () => {
  provideAllLangs();
  await preloadParts('en');
});

let windows: Window[] = [];
afterEach(async () => {
  for (const w of windows) await w.happyDOM.close();
  windows = [];
});

/** The teaching page opened at `hash` in a window of its own (its own storage: a fresh profile). */
function openPage(hash: string) {
  const win = new Window({ url: `http://127.0.0.1/${hash}`, width: 1280, height: 800 });
  windows.push(win);
  const doc = win.document as unknown as Document;
  doc.body.innerHTML = '<main id="app"></main>';
  startPage(doc);
  const get = (id: string) => doc.querySelector<HTMLElement>(`[data-testid="${id}"]`);
  return { win, get, alert: () => get('alert')?.textContent ?? '' };
}

/** Waits (up to 2 s) until `ok()` holds, then expects it. */
async function until(ok: () => boolean): Promise<void> {
  for (let i = 0; i < 100 && !ok(); i++) await new Promise((r) => setTimeout(r, 20));
  expect(ok()).toBe(true);
}

// Issue 25, item 23: bad teaching keys that said nothing.
describe('the teaching page’s bad teaching keys', { timeout: 30_000 }, () => {
  it('a set given twice starts the first, and the sentence saying so outlives its first question', async () => {
    const p = openPage('#exercise=basics&exercise=closed');
    await until(() => p.get('exercise-reveal') !== null);
    await new Promise((r) => setTimeout(r, 50));
    // The question's load cleared the alert line; the sentence is said again after it.
    expect(p.alert()).toContain('The link gives “exercise” twice.');
    expect(p.get('exercise')?.textContent).toContain('question 1 of');
    expect(p.get('knot-0')).toBeNull(); // basics opens on an open curve, the closed set on P₀…
  });

  it('a hashchange that opens a set says that the figure keys beside it could not be read', async () => {
    const p = openPage('#preset=fig2');
    await until(() => p.get('exercise-start') !== null);
    expect(p.alert()).toBe('');
    p.win.location.hash = 'curve=open&knots=1,1;2,x&exercise=closed';
    // The closed set's first question (a closed curve: it has P₀) is shown, and the broken keys said.
    await until(() => p.get('knot-0') !== null && p.alert() !== '');
    expect(p.alert()).toBe(
      'The link’s figure could not be read: Knot 2 must be two finite numbers "x,y" (got "2,x"). The question’s own figure is shown.',
    );
  });

  it('a hashchange of figure keys alone still says it as before: the figure is unchanged', async () => {
    const p = openPage('#preset=fig2');
    await until(() => p.get('exercise-start') !== null);
    p.win.location.hash = 'curve=open&knots=1,1;2,x';
    await until(() => p.alert() !== '');
    expect(p.alert()).toBe(
      'This link could not be read: Knot 2 must be two finite numbers "x,y" (got "2,x"). The figure is unchanged.',
    );
    expect(p.get('knot-6')).not.toBeNull();
  });
});
