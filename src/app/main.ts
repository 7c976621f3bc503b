import { Workbox } from 'workbox-window';
import { startPage } from './page.ts';
import { offerUpdate } from './update.ts';

// The teaching page's entry (index.html); page.ts holds the page so tests can import it.
startPage(document);

// The built site works offline after one visit (scripts/sw.ts writes sw.js beside this page);
// a newer build waits until the reader chooses Reload. The dev server has no service worker.
if (import.meta.env.PROD && 'serviceWorker' in navigator) {
  const wb = new Workbox('sw.js');
  wb.addEventListener('waiting', () =>
    offerUpdate(document, () => {
      wb.addEventListener('controlling', () => location.reload());
      wb.messageSkipWaiting();
    }),
  );
  // Where the browser refuses one (a private window, a test's blocked workers) the page works
  // online as ever: the refusal is not an error of the page.
  wb.register().catch(() => undefined);
}
