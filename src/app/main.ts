import { adoptStyles } from '../view/styles.ts';
import { mountApp } from './app.ts';
import { formatLink, parseLink } from './hash.ts';
import { presetState } from './presets.ts';

// The teaching page: the widget, its state in the URL hash (a link reproduces the figure).
adoptStyles(document);
const root = document.getElementById('app')!;
const fallback = () => presetState('fig2')!;
const first = location.hash.length > 1 ? parseLink(location.hash) : null;
const initial = first?.ok ? first.state : fallback();
const app = mountApp(root, initial, {
  preset: first ? (first.ok ? first.preset : 'fig2') : 'fig2',
  pageShortcuts: true,
  onState: (s) => history.replaceState(null, '', `#${formatLink(s)}`),
});
if (first && !first.ok)
  app.alert(`This link could not be read: ${first.error} Showing Fig. 2 instead.`);

window.addEventListener('hashchange', () => {
  if (location.hash.slice(1) === app.link()) return;
  const parsed = parseLink(location.hash);
  if (parsed.ok) app.controller.setState(parsed.state);
  else app.alert(`This link could not be read: ${parsed.error} The figure is unchanged.`);
});
