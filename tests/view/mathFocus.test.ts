// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { focusOverflowingMath } from '../../src/view/mathFocus.ts';

/** Formulas with the given scroll and client widths; `log` records each read and each write. */
function formulas(widths: [number, number][], log: string[]) {
  const root = document.createElement('div');
  widths.forEach(([scroll, client], i) => {
    const el = document.createElement('span');
    el.className = 'ks-math';
    Object.defineProperty(el, 'scrollWidth', {
      get: () => (log.push(`read ${i}`), scroll),
    });
    Object.defineProperty(el, 'clientWidth', { get: () => client });
    for (const name of ['setAttribute', 'removeAttribute'] as const) {
      const own = el[name].bind(el) as (...a: string[]) => void;
      el[name] = ((...a: string[]) => {
        log.push(`${name} ${i}`);
        own(...a);
      }) as never;
    }
    root.append(el);
  });
  return root;
}

describe('focusOverflowingMath', () => {
  it('gives a tab stop to the formulas that overflow, and only to them', () => {
    const root = formulas(
      [
        [300, 200],
        [200, 200],
        [201, 200],
        [202, 200],
      ],
      [],
    );
    focusOverflowingMath(root);
    const stops = [...root.children].map((el) => el.getAttribute('tabindex'));
    // Within a pixel of the column is not an overflow (rounding).
    expect(stops).toEqual(['0', null, null, '0']);
  });

  it('reads every width before it writes, and writes only what changed', () => {
    const log: string[] = [];
    const root = formulas(
      [
        [300, 200],
        [200, 200],
        [400, 200],
      ],
      log,
    );
    (root.children[2] as HTMLElement).setAttribute('tabindex', '0');
    log.length = 0;
    focusOverflowingMath(root);
    // A write between two reads would make the browser lay the page out again for the next read.
    const firstWrite = log.findIndex((e) => !e.startsWith('read'));
    const lastRead = log.findLastIndex((e) => e.startsWith('read'));
    expect(lastRead).toBeLessThan(firstWrite);
    // Formula 2 already had its tab stop, formula 1 had none: only formula 0 is written.
    expect(log.filter((e) => !e.startsWith('read'))).toEqual(['setAttribute 0']);
    log.length = 0;
    focusOverflowingMath(root);
    expect(log.filter((e) => !e.startsWith('read'))).toEqual([]);
  });
});
