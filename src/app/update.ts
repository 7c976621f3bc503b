import { langOf, PAGE_CATALOGUES } from '../i18n/all.ts';

/**
 * The teaching page's update prompt: a new build has been downloaded (the service worker of
 * vite-plugin-pwa, which keeps the site working offline) and waits; the bar under the header says
 * so in the page's language (it follows `<html lang>`), and its button reloads into the new build
 * (`reload`). Nothing reloads unasked: a figure being worked on stays until the reader chooses.
 */
export function offerUpdate(doc: Document, reload: () => void): HTMLElement {
  const old = doc.querySelector<HTMLElement>('[data-testid="update"]');
  if (old) return old;
  const bar = doc.createElement('div');
  bar.className = 'page-update';
  bar.setAttribute('role', 'status');
  bar.setAttribute('data-testid', 'update');
  const text = doc.createElement('span');
  const button = doc.createElement('button');
  button.type = 'button';
  button.className = 'page-update-reload';
  button.setAttribute('data-testid', 'update-reload');
  button.addEventListener('click', reload);
  bar.append(text, ' ', button);
  const label = () => {
    const S = PAGE_CATALOGUES[langOf(doc.documentElement.lang) ?? 'en'];
    text.textContent = S.updateReady;
    button.textContent = S.updateReload;
  };
  label();
  // The language switch sets <html lang>: the bar follows it.
  new doc.defaultView!.MutationObserver(label).observe(doc.documentElement, {
    attributeFilter: ['lang'],
  });
  const header = doc.querySelector('.page-header');
  if (header) header.after(bar);
  else doc.body.prepend(bar);
  return bar;
}
