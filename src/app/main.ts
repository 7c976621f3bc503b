import { startPage } from './page.ts';

// The teaching page's entry (index.html); page.ts holds the page so tests can import it.
startPage(document);
