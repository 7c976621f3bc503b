import type { PageMessages } from '../i18n/en.ts';
import { jumpTo } from './jumpTo.ts';

/** Each section of the page and the widget's slot it jumps to. */
const SECTIONS = [
  ['figure', '.ks-figure-panel'],
  ['why', '[part="why"]'],
  ['influence', '[part="influence"]'],
  ['exercise', '[part="exercise"]'],
  ['tables', '.ks-tables'],
  ['paper', '[part="findings"], [part="errata"]'],
] as const;

/**
 * The teaching page's section nav under its title (Figure · Why · Influence · Predict · Tables ·
 * The paper): buttons, not links, since the page's hash is its figure. Each scrolls its part into
 * view (beside the figure, or under the docked one on a phone) and moves the focus there.
 */
export function sectionNav(
  doc: Document,
  app: HTMLElement,
  S: PageMessages['sections'],
): HTMLElement {
  const nav = doc.createElement('nav');
  nav.className = 'page-sections';
  nav.setAttribute('aria-label', S.label);
  for (const [id, selector] of SECTIONS) {
    const b = doc.createElement('button');
    b.type = 'button';
    b.className = 'page-section';
    b.dataset.testid = `section-${id}`;
    b.textContent = S[id];
    b.addEventListener('click', () => {
      const target = app.querySelector<HTMLElement>(selector);
      if (!target) return;
      jumpTo(target);
      // The focus goes with the eyes: a keyboard reader continues from there.
      if (!target.hasAttribute('tabindex')) target.tabIndex = -1;
      target.focus({ preventScroll: true });
    });
    nav.append(b);
  }
  return nav;
}
