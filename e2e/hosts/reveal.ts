// The reveal.js test deck (reveal.html): a 1200 × 900 slide, scaled to the window by reveal.js,
// opened on the element's slide. window.deck is the Reveal instance, for the test's checks.
import Reveal from 'reveal.js';
import 'reveal.js/reveal.css';
import 'reveal.js/theme/white.css';
import '../../src/embed/index.ts';

const deck = new Reveal({ hash: false, transition: 'none', width: 1200, height: 900 });
await deck.initialize();
deck.slide(1);
(window as unknown as { deck: typeof deck }).deck = deck;
document.body.dataset.ready = 'true';
