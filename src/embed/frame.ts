import { STATE_KEYS } from '../formats/link.ts';
import type { KnotShiftExerciseDetail } from '../model/exerciseEvent.ts';
import type { KnotShiftChangeDetail } from './KnotShiftDemo.ts';
import './index.ts';
import { readMessage, shouldPostHeight } from './messages.ts';

/**
 * embed.html: the widget alone for an <iframe>, configured by its query string (the same keys as
 * the page's hash, plus lang, panels, toolbar, readonly, present, step, exercise, exercise-set, lock, lesson and lesson-steps). It posts its height, every change and every
 * revealed exercise (knotshift:exercise) to the parent and accepts {type: "knotshift:set", state}. It works in <iframe sandbox="allow-scripts">
 * without same-origin: it touches no storage and no cookies.
 */
const query = new URLSearchParams(location.search);
const el = document.createElement('knot-shift-demo') as HTMLElement & { state: unknown };
for (const name of [
  ...STATE_KEYS,
  'lang',
  'panels',
  'toolbar',
  'readonly',
  'present',
  'step',
  'exercise',
  'exercise-set',
  'lock',
  'lesson',
  'lesson-steps',
]) {
  const v = query.get(name);
  if (v !== null) el.setAttribute(name, v);
}
document.body.append(el);

const parentWindow = window.parent !== window ? window.parent : null;
const post = (message: unknown) => parentWindow?.postMessage(message, '*');

let lastHeight = -1;
function postHeight(): void {
  const height = Math.ceil(document.documentElement.getBoundingClientRect().height);
  if (shouldPostHeight(height, lastHeight)) {
    lastHeight = height;
    post({ type: 'knotshift:resize', height });
  }
}
new ResizeObserver(postHeight).observe(document.documentElement);
postHeight();

el.addEventListener('knotshift-change', (e) => {
  post({ type: 'knotshift:change', state: (e as CustomEvent<KnotShiftChangeDetail>).detail.state });
});

// A revealed question or the end of a set, for the parent's gradebook (the element's event).
el.addEventListener('knotshift-exercise', (e) => {
  post({ type: 'knotshift:exercise', ...(e as CustomEvent<KnotShiftExerciseDetail>).detail });
});

window.addEventListener('message', (event: MessageEvent) => {
  // Only the embedding page may drive the widget, and only with a message of the known shape.
  if (parentWindow === null || event.source !== parentWindow) return;
  const request = readMessage(event.data);
  if (request === null) return; // another protocol's message
  if ('error' in request) {
    post({ type: 'knotshift:error', error: request.error });
    return;
  }
  try {
    el.state = request.set;
    post({ type: 'knotshift:changed', ok: true });
  } catch (e) {
    post({ type: 'knotshift:error', error: (e as Error).message });
  }
});
