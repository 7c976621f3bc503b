import { LOCKS, parseLock } from '../../formats/lock.ts';
import type { PartMessages } from '../../i18n/index.ts';

/**
 * Each lockable choice's controls: a `data-testid` inside each and the box hidden around it (its
 * label, fieldset or group). The Example menu goes with `curve` and `knots` (a preset changes both).
 */
const CONTROLS: Record<(typeof LOCKS)[number], [string, string][]> = {
  mode: [['mode', 'fieldset']],
  curve: [
    ['curve-open', 'fieldset'],
    ['preset', 'label'],
  ],
  end: [['end', 'label']],
  knots: [
    ['count-knots', 'label'],
    ['preset', 'label'],
  ],
  edit: [['add-knot', '.ks-group']],
  compare: [['compare', 'label']],
};

/**
 * `lock=` on a full toolbar (in a chunk of its own: only a lesson that locks fetches it): the
 * locked choices' controls hidden, the others shown; a bad list is said and hides nothing. An
 * inline display, not `hidden`, which the toolbar's update sets on some of them (the Ends menu).
 */
export function applyLock(
  bar: HTMLElement,
  text: string,
  sentence: PartMessages['lock'],
  alert: (text: string) => void,
): void {
  const r = parseLock(text, sentence);
  if (!r.ok) alert(r.error);
  const locked = r.ok ? r.panels : new Set<string>();
  const hide = new Set(
    LOCKS.filter((n) => locked.has(n)).flatMap((n) => CONTROLS[n].map(([id]) => id)),
  );
  for (const list of Object.values(CONTROLS))
    for (const [id, around] of list)
      for (const e of bar.querySelectorAll<HTMLElement>(`[data-testid="${id}"]`)) {
        const box = e.closest<HTMLElement>(around) ?? e;
        box.style.display = hide.has(id) ? 'none' : '';
      }
}
